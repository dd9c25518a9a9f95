#include "src/plant/paper_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace auvdive {
namespace {

TEST(PaperModel, MatricesAsPrinted) {
  const DiveModel m = paper_model();
  EXPECT_DOUBLE_EQ(m.Ts, 0.1);
  EXPECT_DOUBLE_EQ(m.A(0, 0), 0.9600);
  EXPECT_DOUBLE_EQ(m.A(0, 1), 0.0526);
  EXPECT_DOUBLE_EQ(m.A(1, 3), -0.0127);
  EXPECT_DOUBLE_EQ(m.A(2, 3), -0.1852);
  EXPECT_DOUBLE_EQ(m.A(3, 1), 0.1);
  EXPECT_DOUBLE_EQ(m.D(2, 0), 1e-4);
  EXPECT_DOUBLE_EQ(m.g_coef(0, 0), -0.0621);
  EXPECT_DOUBLE_EQ(m.g_coef(1, 1), -0.0003);
}

// The B-column table: bow = printed column 2, stern = printed column 1.
TEST(PaperModel, ElevatorColumnsFollowTheLeverArms) {
  const DiveModel m = paper_model();
  const Matrix42 Bp = paper_B_printed();
  EXPECT_EQ(m.B.col(kBow), Bp.col(1));
  EXPECT_EQ(m.B.col(kStern), Bp.col(0));
  // lever arm x = -M_delta / Z_delta with the pitch inertia and heave mass
  // of the reference (8.9 t m^2, 5.4 t): positive = forward of the CG
  const double k2 = 8900.0 / 5400.0;
  const double bow_lever = -m.B(kPitchRate, kBow) * k2 / m.B(kHeaveVel, kBow);
  const double stern_lever = -m.B(kPitchRate, kStern) * k2 / m.B(kHeaveVel, kStern);
  EXPECT_NEAR(bow_lever, 0.77, 0.05);
  EXPECT_NEAR(stern_lever, -1.39, 0.05);
}

TEST(PaperModel, ContinuousEigenvaluesMatchTheDigest) {
  const Matrix4 Ac = continuous_A(paper_model());
  Eigen::EigenSolver<Matrix4> es(Ac);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + 4);
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) {
    return a.real() > b.real() || (a.real() == b.real() && a.imag() > b.imag());
  });
  EXPECT_NEAR(ev[0].real(), 0.0, 1e-9);
  EXPECT_NEAR(ev[1].real(), -0.189, 2e-3);
  EXPECT_NEAR(std::abs(ev[1].imag()), 0.289, 2e-3);
  EXPECT_NEAR(ev[3].real(), -0.426, 2e-3);
  // the depth row is z' = w - U theta with U = 1.852 m/s
  EXPECT_NEAR(Ac(kDepth, kHeaveVel), 1.0, 1e-12);
  EXPECT_NEAR(-Ac(kDepth, kPitch), kPaperSpeedInA, 1e-12);
}

TEST(PaperModel, StructuralFacts) {
  const DiveModel m = paper_model();
  // CB = 0: the elevators reach the outputs through w and q only
  EXPECT_TRUE((m.C * m.B).isZero(0.0));
  // rank(CD) = rank(D) = 2
  Eigen::FullPivLU<Eigen::Matrix2d> lu(m.C * m.D);
  EXPECT_EQ(lu.rank(), 2);
  // (A, C) observable
  Eigen::Matrix<double, 8, 4> O;
  Matrix4 Ak = Matrix4::Identity();
  for (int i = 0; i < 4; ++i) {
    O.block<2, 4>(2 * i, 0) = m.C * Ak;
    Ak = Ak * m.A;
  }
  using Lu84 = Eigen::FullPivLU<Eigen::Matrix<double, 8, 4>>;
  EXPECT_EQ(Lu84(O).rank(), 4);
}

}  // namespace
}  // namespace auvdive
