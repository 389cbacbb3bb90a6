// A validated spec with its parameter values substituted: the numeric chain used by the
// runtime's independent algorithms (recursive Newton–Euler, simulation set-up, tests).
#pragma once

#include "furuta/modeler/spec.hpp"
#include "furuta/runtime/model/dh_table.hpp"

namespace furuta {

/// Evaluates every expression of `spec` with its parameter values (after overrides) to
/// double. Rows keep their order; a revolute row's theta is its offset, a fixed row's its
/// angle; body inertia is row-major. Throws SpecError if an expression has no real value.
DhTable to_dh_table(const ModelSpec& spec);

}  // namespace furuta
