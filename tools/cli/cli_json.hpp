// JSON spellings shared by the commands: matrices as lists of rows, vectors as lists,
// complex numbers as [re, im].
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

namespace furuta::cli {

nlohmann::json to_json(const Eigen::MatrixXd& M);
nlohmann::json to_json(const Eigen::VectorXd& v);
nlohmann::json to_json(const Eigen::VectorXcd& v);

/// Matrix as aligned text rows, for human-readable output.
std::string to_text(const Eigen::MatrixXd& M, int precision = 6);

}  // namespace furuta::cli
