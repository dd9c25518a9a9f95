// A QP that owns its data (QpProblem only refers to it): what tests and
// benchmarks keep of the QPs a controller built.
#pragma once

#include <Eigen/Dense>

#include "controllers/mpc/qp.h"

namespace auvdive::testing {

struct OwnedQp {
  Eigen::MatrixXd E;
  Eigen::VectorXd F;
  Eigen::MatrixXd M;
  Eigen::VectorXd gamma;
  int soft_begin = 0, soft_end = 0;
  double soft_penalty = 0.0;
  QpProblem view() const {
    QpProblem p{E, F, M, gamma};
    p.soft_begin = soft_begin;
    p.soft_end = soft_end;
    p.soft_penalty = soft_penalty;
    return p;
  }
  static OwnedQp copy_of(const QpProblem& p) {
    return {p.E, p.F, p.M, p.gamma, p.soft_begin, p.soft_end, p.soft_penalty};
  }
};

}  // namespace auvdive::testing
