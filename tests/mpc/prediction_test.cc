#include "controllers/mpc/prediction.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "src/plant/paper_model.h"

namespace auvdive {
namespace {

// Simulates x(k+1) = Ab x + B u + c, y = C x for Np steps with the inputs
// u(k+i) = u_prev + sum_{j <= min(i, Nu-1)} dU_j and returns the stacked y.
Eigen::VectorXd simulate(const AffineStep& step, const Matrix42& B, const Matrix24& C,
                         const Vector4& x0, const Vector2& u_prev, const Eigen::VectorXd& dU,
                         int Np) {
  const int Nu = static_cast<int>(dU.size()) / 2;
  Eigen::VectorXd Y(2 * Np);
  Vector4 x = x0;
  Vector2 u = u_prev;
  for (int i = 0; i < Np; ++i) {
    if (i < Nu) u += dU.segment<2>(2 * i);
    x = step.A * x + B * u + step.c;
    Y.segment<2>(2 * i) = C * x;
  }
  return Y;
}

struct Case {
  AffineStep step;
  Matrix42 B;
  Matrix24 C;
};

Case random_case(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Case c;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) c.step.A(i, j) = (i == j ? 0.9 : 0.0) + 0.1 * normal(rng);
    c.step.c[i] = 0.01 * normal(rng);
    for (int j = 0; j < 2; ++j) {
      c.B(i, j) = normal(rng);
      c.C(j, i) = normal(rng);
    }
  }
  return c;
}

TEST(CondensedPrediction, MatchesADirectSimulationOfTheAffineModel) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  for (auto [Np, Nu] : {std::pair{1, 1}, std::pair{5, 2}, std::pair{12, 4}, std::pair{30, 2}}) {
    const Case c = random_case(rng);
    CondensedPrediction pred;
    pred.resize(Np, Nu);
    condense_prediction(c.step, c.B, c.C, &pred);
    for (int trial = 0; trial < 5; ++trial) {
      Vector4 x0;
      Vector2 u_prev;
      Eigen::VectorXd dU(2 * Nu);
      for (int i = 0; i < 4; ++i) x0[i] = normal(rng);
      for (int i = 0; i < 2; ++i) u_prev[i] = normal(rng);
      for (int i = 0; i < 2 * Nu; ++i) dU[i] = normal(rng);
      const Eigen::VectorXd direct = simulate(c.step, c.B, c.C, x0, u_prev, dU, Np);
      Eigen::VectorXd Y(2 * Np);
      free_response(pred, x0, u_prev, Y);
      Y += pred.Theta * dU;
      EXPECT_LE((Y - direct).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + direct.cwiseAbs().maxCoeff()))
          << "Np " << Np << " Nu " << Nu;
    }
  }
}

// Each matrix on its own, from responses of the simulation to one input at
// a time: Psi from x0 alone, Gamma from u_prev alone, Theta column by
// column from unit moves, the offset from c alone.
TEST(CondensedPrediction, EachMatrixIsTheResponseToItsOwnInput) {
  std::mt19937 rng(2);
  const int Np = 9, Nu = 3;
  const Case c = random_case(rng);
  CondensedPrediction pred;
  pred.resize(Np, Nu);
  condense_prediction(c.step, c.B, c.C, &pred);
  AffineStep no_offset = c.step;
  no_offset.c.setZero();
  const Eigen::VectorXd no_moves = Eigen::VectorXd::Zero(2 * Nu);
  for (int i = 0; i < 4; ++i) {
    const Eigen::VectorXd y =
        simulate(no_offset, c.B, c.C, Vector4::Unit(i), Vector2::Zero(), no_moves, Np);
    EXPECT_LE((pred.Psi.col(i) - y).cwiseAbs().maxCoeff(), 1e-12 * (1 + y.norm()));
  }
  for (int i = 0; i < 2; ++i) {
    const Eigen::VectorXd y =
        simulate(no_offset, c.B, c.C, Vector4::Zero(), Vector2::Unit(i), no_moves, Np);
    EXPECT_LE((pred.Gamma.col(i) - y).cwiseAbs().maxCoeff(), 1e-12 * (1 + y.norm()));
  }
  for (int j = 0; j < 2 * Nu; ++j) {
    const Eigen::VectorXd unit = Eigen::VectorXd::Unit(2 * Nu, j);
    const Eigen::VectorXd y =
        simulate(no_offset, c.B, c.C, Vector4::Zero(), Vector2::Zero(), unit, Np);
    EXPECT_LE((pred.Theta.col(j) - y).cwiseAbs().maxCoeff(), 1e-12 * (1 + y.norm()));
  }
  const Eigen::VectorXd y_offset =
      simulate(c.step, c.B, c.C, Vector4::Zero(), Vector2::Zero(), no_moves, Np);
  EXPECT_LE((pred.offset - y_offset).cwiseAbs().maxCoeff(), 1e-12 * (1 + y_offset.norm()));
}

// The paper's printed form: Psi_i = C Ab^i, Gamma_i = sum_{l<i} C Ab^l B,
// Theta lower block-triangular with block (i, j) = Gamma_{i-j+1}.
TEST(CondensedPrediction, PaperModelHasThePrintedStructureAndCBZero) {
  const DiveModel m = paper_model();
  const AffineStep step = m.linearize(Vector4(0.3, -0.05, 2.0, 0.02), Linearization::kPaper);
  const int Np = 30, Nu = 2;
  CondensedPrediction pred;
  pred.resize(Np, Nu);
  condense_prediction(step, m.B, m.C, &pred);
  Matrix4 power = Matrix4::Identity();
  Eigen::Matrix<double, 2, 2> sum = Eigen::Matrix<double, 2, 2>::Zero();
  for (int i = 0; i < Np; ++i) {
    sum += m.C * power * m.B;
    power = power * step.A;
    EXPECT_LE((pred.Psi.block<2, 4>(2 * i, 0) - m.C * power).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((pred.Gamma.block<2, 2>(2 * i, 0) - sum).cwiseAbs().maxCoeff(), 1e-12);
    for (int j = 0; j < Nu; ++j) {
      const Eigen::Matrix2d expected = i >= j
                                           ? Eigen::Matrix2d(pred.Gamma.block<2, 2>(2 * (i - j), 0))
                                           : Eigen::Matrix2d::Zero();
      EXPECT_EQ(Eigen::Matrix2d(pred.Theta.block<2, 2>(2 * i, 2 * j)), expected);
    }
  }
  // CB = 0: the first predicted output does not depend on any move.
  EXPECT_EQ(pred.Theta.row(0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(pred.Theta.row(1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(pred.Theta.row(2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(pred.offset.cwiseAbs().maxCoeff(), 0.0);  // the paper's form has no offset
}

TEST(CondensedPrediction, RejectsBadHorizons) {
  CondensedPrediction pred;
  EXPECT_THROW(pred.resize(0, 1), std::invalid_argument);
  EXPECT_THROW(pred.resize(5, 0), std::invalid_argument);
  EXPECT_THROW(pred.resize(5, 6), std::invalid_argument);
  EXPECT_NO_THROW(pred.resize(5, 5));
}

}  // namespace
}  // namespace auvdive
