#include "cli_json.hpp"

#include <sstream>

namespace furuta::cli {

nlohmann::json to_json(const Eigen::MatrixXd& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < M.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json to_json(const Eigen::VectorXcd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back({v[i].real(), v[i].imag()});
  return a;
}

std::string to_text(const Eigen::MatrixXd& M, int precision) {
  const Eigen::IOFormat fmt(precision, 0, "  ", "\n", "    [", "]");
  std::ostringstream os;
  os << M.format(fmt);
  return os.str();
}

}  // namespace furuta::cli
