// A spec with identified parameters: the geometry of the original, and bodies and friction
// rewritten as numbers whose base parameters equal the identified ones.
//
// Standard parameters (regressor.hpp's π, p entries): with K the nb × p matrix of the base
// combinations (row j holds the β of base parameter j, BaseParameters::base[j].terms), the
// new π is the minimum-norm (Euclidean, in the units of π) change of the spec's π that
// reaches the identified θ:
//   π = π_spec + Kᵀ (K Kᵀ)⁻¹ (θ − K π_spec),
// so every direction the dynamics do not see (the null space of K, the absent parameters)
// keeps the spec's value. Per body, c = (m c) / m and the inertia about the centre of mass
// by Steiner's theorem, I_C = I_O − m (|c|² E − c cᵀ); per joint b, f_c and τ0 as they are
// (the smoothing velocity v is the spec's). This is not a constrained (physically
// consistent) estimate: the result is checked instead, and refused when a mass is not
// positive, an I_C is not positive semi-definite or breaks the triangle inequality
// (principal moments I_a + I_b ≥ I_c), or a b or f_c is negative — each to 1e-9 of the
// body's largest entry.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "furuta/modeler/base_parameters.hpp"
#include "furuta/modeler/regressor.hpp"

namespace furuta {

struct IdentifiedStandardParameters {
  Eigen::VectorXd pi;                 ///< the new π (p)
  std::vector<std::string> problems;  ///< why the result is not physically consistent
};

/// The minimum-norm π for θ and its consistency check (above).
IdentifiedStandardParameters identified_standard_parameters(const Regressor& r,
                                                            const BaseParameters& b,
                                                            const Eigen::VectorXd& theta);

/// The spec file text with the identified π: the spec's name, parameters, DH geometry,
/// sensors and actuator as written; every body's mass, centre of mass and inertia (3 × 3,
/// about the centre of mass) and every joint's viscous, Coulomb and offset friction as
/// numbers (17 significant digits). `header` is written as comment lines at the top.
std::string identified_spec_yaml(const Regressor& r, const Eigen::VectorXd& pi,
                                 const std::string& header);

}  // namespace furuta
