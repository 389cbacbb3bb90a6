// gnuplot plots: the script names every series and file, and rendering makes a real SVG.
#include "furuta/tools/studies/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace furuta {
namespace {

PlotSpec spec() {
  PlotSpec p;
  p.title = "test";
  p.columns = 2;
  p.panels.push_back({"angles", "t [s]", "rad", "t", {{"theta2", "run a", "lines", 0}, {"theta2", "run b", "lines", 1}}});
  p.panels.push_back({"phase", "theta2", "theta2_dot", "theta2", {{"theta2_dot", "a", "lines", 0}}, true});
  return p;
}

TEST(Plot, ScriptNamesFilesAndColumns) {
  const std::string gp = gnuplot_script({"a.csv", "b.csv"}, spec(), "out.svg");
  EXPECT_NE(gp.find("set terminal svg"), std::string::npos);
  EXPECT_NE(gp.find("'a.csv' using \"t\":\"theta2\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("'b.csv' using \"t\":\"theta2\""), std::string::npos) << gp;
  EXPECT_NE(gp.find("set size ratio -1"), std::string::npos);
  EXPECT_NE(gnuplot_script({"a.csv", "b.csv"}, spec(), "out.png").find("pngcairo"), std::string::npos);
  EXPECT_THROW(gnuplot_script({"a.csv", "b.csv"}, spec(), "out.jpg"), std::invalid_argument);
  EXPECT_THROW(gnuplot_script({"a.csv"}, spec(), "out.svg"), std::invalid_argument);  // file 1 missing
}

TEST(Plot, RendersAnSvg) {
  const auto dir = std::filesystem::temp_directory_path() / "furuta_plot_test";
  std::filesystem::create_directories(dir);
  for (const char* f : {"a.csv", "b.csv"}) {
    std::ofstream csv(dir / f);
    csv << "t,theta2,theta2_dot\n";
    for (int i = 0; i < 50; ++i) csv << i * 0.1 << "," << std::sin(i * 0.1) << "," << std::cos(i * 0.1) << "\n";
  }
  const std::string out = (dir / "p.svg").string();
  render_plot({(dir / "a.csv").string(), (dir / "b.csv").string()}, spec(), out);
  std::ifstream in(out);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("<svg"), std::string::npos);
  EXPECT_NE(s.str().find("run b"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + ".gp"));
  std::filesystem::remove_all(dir);
}

TEST(Plot, MissingGnuplotIsAClearError) {
  setenv("FURUTA_GNUPLOT", "/nonexistent/gnuplot", 1);
  const auto dir = std::filesystem::temp_directory_path();
  try {
    render_plot({"a.csv", "b.csv"}, spec(), (dir / "never.svg").string());
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos);
  }
  unsetenv("FURUTA_GNUPLOT");
}

}  // namespace
}  // namespace furuta
