// A measured run for identification: the columns `furuta identify` reads from a CSV log.
//
// The log is the project's CSV format (simulation_log.hpp): a header row, then one row per
// sample. Identification reads only
//   t                    time, s, strictly increasing and uniform (|Δt_k − T| ≤ 1e-6 T,
//                        T the mean step)
//   y_<joint>            the encoder reading of every joint, rad (angles, not wrapped)
//   u (u0, u1, …)        the commanded torque of each input, N·m, held over [t_k, t_{k+1});
//                        `u_applied` (`u0_applied`, …) when the log has no `u`
//   <joint>_dot          optional: the joint rates, rad/s (a simulation's true rates), read
//                        only when `rates` is asked for
// Other columns are ignored. Every value read must be a finite number.
#pragma once

#include <Eigen/Dense>

#include <stdexcept>
#include <string>
#include <vector>

namespace furuta {

/// Bad identification input (a log, an option): the message names the file, the line and
/// the column where it can. `furuta identify` exits with 2 on it.
class IdentificationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IdentificationLog {
  std::string path;
  std::vector<double> t;   ///< N sample times, s
  double period = 0;       ///< T, the mean step, s
  Eigen::MatrixXd q;       ///< N × n angles (the y_<joint> columns)
  Eigen::MatrixXd qd;      ///< N × n logged rates (only when asked for), else empty
  Eigen::MatrixXd u;       ///< N × nu torques
  std::string input_column;  ///< "u" or "u_applied" (the first input's name)
};

/// Reads `path` for the joints `joints` (names, q order) and `num_inputs` inputs; with
/// `rates`, the <joint>_dot columns too. Throws IdentificationError naming the file and the
/// line (and column name) for: an unreadable file, a missing column, a row with too few
/// fields, a value that is not a finite number, a non-increasing or non-uniform time, fewer
/// than 3 rows.
IdentificationLog read_identification_log(const std::string& path,
                                          const std::vector<std::string>& joints,
                                          int num_inputs, bool rates);

}  // namespace furuta
