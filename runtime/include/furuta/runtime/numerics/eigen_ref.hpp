// Read-only matrix and vector arguments: Eigen::Ref binds a plain MatrixXd / VectorXd, a
// block, a column or a Map without copying it (an expression is evaluated into a temporary).
#pragma once

#include <Eigen/Core>

namespace furuta {

using ConstMatrixRef = Eigen::Ref<const Eigen::MatrixXd>;
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;

}  // namespace furuta
