// Spec files for n-link rotary pendulums, in the style of examples/furuta_*.yaml: the motor
// arm (theta1), the fixed pivot row, then n slender-bar pendulum links (theta2 ...).
#pragma once

#include <string>

namespace furuta {

/// The YAML text of the spec `furuta_chain<n>`: an arm plus `pendulum_links` pendulum links
/// (1 ≤ n ≤ 12; std::invalid_argument otherwise). Deterministic; parse with parse_spec.
std::string make_n_link_spec(int pendulum_links);

}  // namespace furuta
