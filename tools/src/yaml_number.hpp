// A number written in a YAML file of the tools (controller configs, study files): a spec
// expression without parameters (1e-3, 90deg, pi/4), evaluated to a finite real double.
// Private to the tools library.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "furuta/modeler/spec_yaml.hpp"

namespace furuta::detail {

/// The node's value; SpecError at the node (or at the offending character) for anything else
/// than a scalar expression of a finite real number. `key` names it in the message.
double yaml_number(const YamlContext& ctx, const YAML::Node& node, const std::string& key);

}  // namespace furuta::detail
