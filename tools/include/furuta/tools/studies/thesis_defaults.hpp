// The thesis's design choices as defaults (ch. 2), shared by the scenarios and the
// exported controller.
#pragma once

#include <Eigen/Dense>

namespace furuta {

/// LQR state weights Q (2 nq × 2 nq, diagonal, on the angles only): diag(1, 0, 1, 0) for the
/// single pendulum (nq = 2); for the double (nq = 3) diag(200, 0, 500, 0, 500, 0) in the
/// linear studies and diag(500, 0, 1000, 0, 1000, 0) in the nonlinear ones; 1 on every angle
/// for more links.
Eigen::MatrixXd thesis_state_weights(int nq, bool linear_study);

}  // namespace furuta
