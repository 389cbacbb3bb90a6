#include "furuta/tools/studies/thesis_defaults.hpp"

namespace furuta {

Eigen::MatrixXd thesis_state_weights(int nq, bool linear_study) {
  Eigen::VectorXd w = Eigen::VectorXd::Zero(2 * nq);
  if (nq == 2) {
    w << 1, 0, 1, 0;
  } else if (nq == 3) {
    if (linear_study)
      w << 200, 0, 500, 0, 500, 0;
    else
      w << 500, 0, 1000, 0, 1000, 0;
  } else {
    for (int k = 0; k < nq; ++k) w[2 * k] = 1;
  }
  return w.asDiagonal();
}

}  // namespace furuta
