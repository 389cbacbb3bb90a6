// The template engine of templates/: values, sections, standalone section lines, errors.
#include "furuta/modeler/template_engine.hpp"

#include <gtest/gtest.h>

namespace furuta {
namespace {

TEST(TemplateEngine, ValuesAndSections) {
  TemplateValues v;
  v.text["NAME"] = "furuta_single";
  v.flags["ON"] = true;
  v.flags["OFF"] = false;
  EXPECT_EQ(render_template("t", "a {{NAME}} b", v), "a furuta_single b");
  EXPECT_EQ(render_template("t", "x{{#ON}}yes{{/ON}}{{^ON}}no{{/ON}}", v), "xyes");
  EXPECT_EQ(render_template("t", "x{{#OFF}}yes{{/OFF}}{{^OFF}}no{{/OFF}}", v), "xno");
  // A section tag alone on its line takes the line with it.
  EXPECT_EQ(render_template("t", "a\n{{#ON}}\nb\n{{/ON}}\nc\n", v), "a\nb\nc\n");
  EXPECT_EQ(render_template("t", "a\n  {{#OFF}}\nb\n  {{/OFF}}\nc\n", v), "a\nc\n");
}

TEST(TemplateEngine, ErrorsNameTheTemplate) {
  TemplateValues v;
  EXPECT_THROW(render_template("t", "{{MISSING}}", v), std::runtime_error);
  v.flags["F"] = true;
  EXPECT_THROW(render_template("t", "{{#F}} never closed", v), std::runtime_error);
  EXPECT_THROW(render_template("t", "{{/F}}", v), std::runtime_error);
  try {
    render_template("model.in.hpp", "{{NOPE}}", v);
    ADD_FAILURE() << "an unknown key must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("model.in.hpp"), std::string::npos);
  }
}

TEST(TemplateEngine, ShippedTemplatesAreEmbedded) {
  EXPECT_NE(embedded_template("model.in.hpp").find("{{NAMESPACE}}"), std::string::npos);
  EXPECT_NE(embedded_template("model.in.cpp").find("{{KERNEL_DEFINITIONS}}"), std::string::npos);
  EXPECT_THROW(embedded_template("nope.in.hpp"), std::out_of_range);
}

}  // namespace
}  // namespace furuta
