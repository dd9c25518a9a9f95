// Theorem 1's LMI designs: the returned solutions satisfy the LMIs when
// assembled here (independently of the library and of CSDP), the gains are
// P^-1 Y, the error dynamics are stable, the bound dominates the linear
// H-infinity norm, and bad or infeasible problems come back as statuses.
#include "controllers/observer/lmi.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "controllers/observer/hinf_norm.h"
#include "src/plant/paper_model.h"

namespace auvdive {
namespace {

using Eigen::MatrixXd;

// The largest eigenvalue of S M S with S = diag(1/sqrt|M_ii|). A congruence
// keeps the signs of the eigenvalues (Sylvester's law of inertia); it makes
// the test meaningful when P is 1e6 and gamma 1e-6 in one matrix.
double equilibrated_max_eig(const MatrixXd& M) {
  Eigen::VectorXd s = M.diagonal().cwiseAbs().cwiseSqrt().cwiseInverse();
  const MatrixXd E = s.asDiagonal() * M * s.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(E).eigenvalues().maxCoeff();
}

// Eq. 5 written out block by block from the paper, T = I (paper's C).
MatrixXd paper_eq5(const DiveModel& m, const Matrix2& P, const Matrix2& Y, double eps, double gamma,
                   double Lg) {
  const Matrix2 A1 = m.A.topLeftCorner<2, 2>();     // A11
  const Matrix2 A2 = m.A.bottomLeftCorner<2, 2>();  // A21
  Matrix24 Cperp = Matrix24::Zero();
  Cperp(0, 0) = Cperp(1, 1) = 1.0;
  const Matrix24 C1 = -Cperp, C2 = -m.C;
  const Matrix2 D1 = m.D.topRows<2>(), D2 = m.D.bottomRows<2>();
  MatrixXd M = MatrixXd::Zero(12, 12);
  const int o[] = {0, 2, 4, 8, 10};
  M.block(o[0], o[0], 2, 2) = -P;
  M.block(o[0], o[1], 2, 2) = P * A1 - Y * A2;
  M.block(o[0], o[2], 2, 4) = Y * C2 - P * C1;
  M.block(o[0], o[3], 2, 2) = Y * D2 - P * D1;
  M.block(o[1], o[1], 2, 2) = -P + eps * Lg * Lg * Matrix2::Identity();
  M.block(o[1], o[4], 2, 2) = Matrix2::Identity();
  M.block(o[2], o[2], 4, 4) = -eps * 1.0 * Matrix4::Identity();  // lambda_min(T'T) = 1
  M.block(o[3], o[3], 2, 2) = -gamma * Matrix2::Identity();
  M.block(o[4], o[4], 2, 2) = -gamma * Matrix2::Identity();
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j < i; ++j) M(i, j) = M(j, i);
  }
  return M;
}

// The full-order analogue, written out likewise.
MatrixXd full_order_lmi(const DiveModel& m, const Matrix4& P, const Matrix42& Y, double eps,
                        double gamma, double Lg) {
  MatrixXd M = MatrixXd::Zero(18, 18);
  const int o[] = {0, 4, 8, 12, 14};
  M.block(o[0], o[0], 4, 4) = -P;
  M.block(o[0], o[1], 4, 4) = P * m.A - Y * m.C;
  M.block(o[0], o[2], 4, 4) = P;
  M.block(o[0], o[3], 4, 2) = -P * m.D;
  M.block(o[1], o[1], 4, 4) = -P + eps * Lg * Lg * Matrix4::Identity();
  M.block(o[1], o[4], 4, 4) = Matrix4::Identity();
  M.block(o[2], o[2], 4, 4) = -eps * Matrix4::Identity();
  M.block(o[3], o[3], 2, 2) = -gamma * Matrix2::Identity();
  M.block(o[4], o[4], 4, 4) = -gamma * Matrix4::Identity();
  for (int i = 0; i < 18; ++i) {
    for (int j = 0; j < i; ++j) M(i, j) = M(j, i);
  }
  return M;
}

// The paper's model with the disturbance entering only the dynamic rows
// (the paper plant's physical mapping, Ts/m and Ts/I).
DiveModel physical_disturbance_model() {
  DiveModel m = paper_model();
  m.D.setZero();
  m.D(0, 0) = 0.1 / 5400.0;
  m.D(1, 1) = 0.1 / 8900.0;
  return m;
}

void expect_valid_roso(const DiveModel& m, const RosoDesign& d) {
  ASSERT_TRUE(d.ok()) << d.message;
  // LMI (5), assembled here
  const double lmax = equilibrated_max_eig(paper_eq5(m, d.P, d.Y, d.epsilon, d.gamma, d.lipschitz));
  EXPECT_LT(lmax, 0.0);
  EXPECT_NEAR(lmax, d.lmi_max_eigenvalue, 1e-9);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix2>(d.P).eigenvalues().minCoeff(), 0.0);
  EXPECT_GT(d.epsilon, 0.0);
  EXPECT_GT(d.gamma, 0.0);
  // G = P^-1 Y
  EXPECT_LT((d.P * d.G - d.Y).norm(), 1e-9 * d.Y.norm());
  // stable error dynamics, A11 - G A21
  const Matrix2 Acl = m.A.topLeftCorner<2, 2>() - d.G * m.A.bottomLeftCorner<2, 2>();
  const double rho = Eigen::EigenSolver<Matrix2>(Acl).eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_NEAR(d.spectral_radius, rho, 1e-12);
  EXPECT_LT(rho, 1.0);
  // the LMI bounds the linear system too (dg = 0 is allowed)
  const Matrix2 Dg = d.G * m.D.bottomRows<2>() - m.D.topRows<2>();
  EXPECT_NEAR(d.hinf_norm, discrete_hinf_norm(Acl, Dg).norm, 1e-12 + 1e-9 * d.hinf_norm);
  EXPECT_LE(d.hinf_norm, d.gamma);
}

void expect_valid_foso(const DiveModel& m, const FosoDesign& d) {
  ASSERT_TRUE(d.ok()) << d.message;
  const double lmax =
      equilibrated_max_eig(full_order_lmi(m, d.P, d.Y, d.epsilon, d.gamma, d.lipschitz));
  EXPECT_LT(lmax, 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix4>(d.P).eigenvalues().minCoeff(), 0.0);
  EXPECT_LT((d.P * d.L - d.Y).norm(), 1e-9 * d.Y.norm());
  const Matrix4 Acl = m.A - d.L * m.C;
  EXPECT_LT(spectral_radius(Acl), 1.0);
  EXPECT_NEAR(d.spectral_radius, spectral_radius(Acl), 1e-12);
  EXPECT_NEAR(d.hinf_norm, discrete_hinf_norm(Acl, m.D).norm, 1e-9 * d.hinf_norm);
  EXPECT_LE(d.hinf_norm, d.gamma);
}

TEST(LmiTest, DefaultTransformOfThePaperModelIsTheIdentity) {
  EXPECT_EQ(default_transform(paper_model()), Matrix4::Identity());
  const RosoPartition p = partition_model(paper_model(), Matrix4::Identity());
  EXPECT_EQ(p.A21, 0.1 * Matrix2::Identity());  // z' = w - U theta, theta' = q
  EXPECT_DOUBLE_EQ(p.lambda_min_TtT, 1.0);
}

TEST(LmiTest, RosoDesignOnThePaperModelSatisfiesLmi5) {
  const DiveModel m = paper_model();
  const RosoDesign d = design_roso(m);
  EXPECT_EQ(d.status, LmiDesignStatus::kOptimal);
  EXPECT_DOUBLE_EQ(d.lipschitz, 0.01);
  expect_valid_roso(m, d);
  // with the paper's D (D1 = D2) G = I cancels the disturbance: the
  // minimization runs into the normalization bound and G tends to I
  EXPECT_TRUE(d.p_bound_active);
  EXPECT_LT((d.G - Matrix2::Identity()).norm(), 1e-4);
  EXPECT_FALSE(d.message.empty());
}

TEST(LmiTest, RosoDesignWithPhysicalDisturbanceIsWellPosed) {
  const DiveModel m = physical_disturbance_model();
  const RosoDesign d = design_roso(m);
  EXPECT_EQ(d.status, LmiDesignStatus::kOptimal);
  expect_valid_roso(m, d);
  EXPECT_FALSE(d.p_bound_active);
  // the minimum is attained: a tighter bound than gamma* is infeasible,
  // a looser one feasible (the two forms of the design agree)
  LmiDesignOptions o;
  o.fixed_gamma = 0.9 * d.gamma;
  EXPECT_EQ(design_roso(m, o).status, LmiDesignStatus::kInfeasible);
  o.fixed_gamma = 1.1 * d.gamma;
  const RosoDesign f = design_roso(m, o);
  EXPECT_EQ(f.status, LmiDesignStatus::kFeasible);
  expect_valid_roso(m, f);
}

TEST(LmiTest, FixedGammaFeasibilityForm) {
  const DiveModel m = paper_model();
  LmiDesignOptions o;
  o.fixed_gamma = 65.8062;  // the paper's gamma1
  const RosoDesign d = design_roso(m, o);
  EXPECT_EQ(d.status, LmiDesignStatus::kFeasible);
  EXPECT_DOUBLE_EQ(d.gamma, 65.8062);
  expect_valid_roso(m, d);
}

TEST(LmiTest, FosoDesignSatisfiesTheFullOrderLmi) {
  const DiveModel m = paper_model();
  const FosoDesign d = design_foso(m);
  EXPECT_EQ(d.status, LmiDesignStatus::kOptimal);
  expect_valid_foso(m, d);
  EXPECT_FALSE(d.p_bound_active);
  LmiDesignOptions o;
  o.fixed_gamma = 0.9 * d.gamma;
  EXPECT_EQ(design_foso(m, o).status, LmiDesignStatus::kInfeasible);
  o.fixed_gamma = 1.1 * d.gamma;
  const FosoDesign f = design_foso(m, o);
  EXPECT_EQ(f.status, LmiDesignStatus::kFeasible);
  expect_valid_foso(m, f);
}

TEST(LmiTest, PaperPrintedNumbers) {
  const DiveModel m = paper_model();
  const RosoPartition part = partition_model(m, Matrix4::Identity());
  // the printed P, Y, eps1, gamma1 do satisfy LMI (5)
  const PaperRosoCertificate c = paper_roso_certificate();
  EXPECT_LT(equilibrated_max_eig(paper_eq5(m, c.P, c.Y, c.epsilon, c.gamma, c.lipschitz)), 0.0);
  // but their P^-1 Y is not the printed gain (digest Sec. 3)
  Matrix2 expected;
  expected << 0.9272, 0.1733, 0.1266, 0.8849;
  EXPECT_LT((c.P.inverse() * c.Y - expected).cwiseAbs().maxCoeff(), 1e-4);
  // the printed gain is stable, eigenvalues 0.913 and 0.605
  const Eigen::Vector2cd ev =
      Eigen::EigenSolver<Matrix2>(roso_error_matrix(part, paper_roso_gain())).eigenvalues();
  const double hi = std::max(std::abs(ev[0]), std::abs(ev[1]));
  const double lo = std::min(std::abs(ev[0]), std::abs(ev[1]));
  EXPECT_NEAR(hi, 0.913, 5e-4);
  EXPECT_NEAR(lo, 0.605, 5e-4);
  const ErrorFigures f = roso_error_figures(part, paper_roso_gain());
  EXPECT_NEAR(f.spectral_radius, hi, 1e-12);
  EXPECT_GT(f.hinf_norm, 0.0);
}

TEST(LmiTest, TooLargeLipschitzConstantIsInfeasible) {
  // With Lg = 1 no gain can work: dg = Delta e with Delta = +-Lg I (first
  // two rows; |dg| <= Lg |e|) puts an eigenvalue of A_err + Delta outside
  // the unit disc for any A_err, and the LMI covers every such dg.
  LmiDesignOptions o;
  o.lipschitz = 1.0;
  const RosoDesign r = design_roso(paper_model(), o);
  EXPECT_EQ(r.status, LmiDesignStatus::kInfeasible);
  EXPECT_NE(r.message.find("infeasible"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("Lipschitz"), std::string::npos) << r.message;
  EXPECT_EQ(r.G, Matrix2::Zero());  // never numbers
  const FosoDesign f = design_foso(paper_model(), o);
  EXPECT_EQ(f.status, LmiDesignStatus::kInfeasible);
  EXPECT_NE(f.message.find("Lipschitz"), std::string::npos) << f.message;
}

TEST(LmiTest, MalformedInputIsRejected) {
  DiveModel m = paper_model();
  m.A(0, 1) = std::nan("");
  EXPECT_EQ(design_roso(m).status, LmiDesignStatus::kInvalidInput);
  EXPECT_EQ(design_foso(m).status, LmiDesignStatus::kInvalidInput);
  m = paper_model();
  m.C.setZero();  // rank-deficient C
  EXPECT_EQ(design_roso(m).status, LmiDesignStatus::kInvalidInput);
  Matrix4 T = Matrix4::Identity();
  T(0, 0) = 0.0;  // singular
  EXPECT_EQ(design_roso(paper_model(), T, {}).status, LmiDesignStatus::kInvalidInput);
  T = Matrix4::Identity();
  T(3, 0) = 1.0;  // last rows are not C
  EXPECT_EQ(design_roso(paper_model(), T, {}).status, LmiDesignStatus::kInvalidInput);
  for (auto bad :
       {std::function<void(LmiDesignOptions&)>([](auto& o) { o.lipschitz = -1.0; }),
        std::function<void(LmiDesignOptions&)>([](auto& o) { o.margin = 0.0; }),
        std::function<void(LmiDesignOptions&)>([](auto& o) { o.p_bound = -1.0; }),
        std::function<void(LmiDesignOptions&)>([](auto& o) { o.fixed_gamma = std::nan(""); })}) {
    LmiDesignOptions o;
    bad(o);
    const RosoDesign r = design_roso(paper_model(), o);
    EXPECT_EQ(r.status, LmiDesignStatus::kInvalidInput);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(design_foso(paper_model(), o).status, LmiDesignStatus::kInvalidInput);
  }
}

TEST(LmiTest, HostileParamFileAndStdoutDoNotChangeTheDesign) {
  const RosoDesign ref = design_roso(physical_disturbance_model());
  ASSERT_TRUE(ref.ok());
  const std::filesystem::path old_cwd = std::filesystem::current_path();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("auvdive_lmi_csdp_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "param.csdp");
    f << "axtol=1.0e-1\natytol=1.0e-1\nobjtol=1.0e-1\npinftol=1.0e0\ndinftol=1.0e0\n"
         "maxiter=2\nminstepfrac=0.10\nmaxstepfrac=0.20\nminstepp=1.0e-1\nminstepd=1.0e-1\n"
         "usexzgap=0\ntweakgap=1\naffine=1\nprintlevel=5\nperturbobj=0\nfastmode=1\n";
  }
  std::filesystem::current_path(dir);
  testing::internal::CaptureStdout();
  const RosoDesign d = design_roso(physical_disturbance_model());
  std::fflush(stdout);
  const std::string printed = testing::internal::GetCapturedStdout();
  std::filesystem::current_path(old_cwd);
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(d.ok()) << d.message;
  EXPECT_EQ(d.G, ref.G);
  EXPECT_EQ(d.gamma, ref.gamma);
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace auvdive
