// The CSDP wrapper: known answers, infeasibility, malformed programs
// rejected without exiting, silence, and param.csdp ignored.
#include "controllers/observer/sdp.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

extern "C" {
#include <declarations.h>
}

namespace auvdive {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd scalar(double v) {
  return MatrixXd::Constant(1, 1, v);
}

// min g s.t. A - g I <= 0: the answer is the largest eigenvalue of A.
LmiProgram max_eigenvalue_program(const MatrixXd& A) {
  LmiProgram p;
  p.num_variables = 1;
  p.objective = VectorXd::Ones(1);
  p.blocks = {{A, {{0, -MatrixXd::Identity(A.rows(), A.rows())}}}};
  return p;
}

MatrixXd fixed_symmetric(int n) {
  MatrixXd A(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = std::sin(1.0 + i + 2.0 * j) + std::sin(1.0 + j + 2.0 * i);
  }
  return A;
}

TEST(SdpTest, LargestEigenvalueAsAnSdp) {
  const MatrixXd A = fixed_symmetric(6);
  const SdpSolution s = solve_lmi_program(max_eigenvalue_program(A));
  ASSERT_EQ(s.status, SdpStatus::kSolved) << s.message;
  const double expected = Eigen::SelfAdjointEigenSolver<MatrixXd>(A).eigenvalues().maxCoeff();
  EXPECT_NEAR(s.y[0], expected, 1e-6 * std::max(1.0, std::abs(expected)));
}

TEST(SdpTest, SchurComplementKnownAnswer) {
  // [[-g, x], [x, -1]] <= 0 with x fixed to 2 by x <= 2 and x >= 2: g >= x^2 = 4.
  LmiProgram p;
  p.num_variables = 2;
  p.objective = VectorXd::Zero(2);
  p.objective[0] = 1.0;
  MatrixXd F0 = MatrixXd::Zero(2, 2), Fg = MatrixXd::Zero(2, 2), Fx(2, 2);
  F0(1, 1) = -1.0;
  Fg(0, 0) = -1.0;
  Fx << 0, 1, 1, 0;
  p.blocks = {{F0, {{0, Fg}, {1, Fx}}},
              {scalar(-2.0), {{1, scalar(1.0)}}},
              {scalar(2.0), {{1, scalar(-1.0)}}}};
  const SdpSolution s = solve_lmi_program(p);
  ASSERT_EQ(s.status, SdpStatus::kSolved) << s.message;
  EXPECT_NEAR(s.y[0], 4.0, 1e-6);
  EXPECT_NEAR(s.y[1], 2.0, 1e-6);
}

TEST(SdpTest, ContradictoryBoundsAreInfeasible) {
  // x <= -1 and x >= 1
  LmiProgram p;
  p.num_variables = 1;
  p.objective = VectorXd::Ones(1);
  p.blocks = {{scalar(1.0), {{0, scalar(1.0)}}}, {scalar(1.0), {{0, scalar(-1.0)}}}};
  const SdpSolution s = solve_lmi_program(p);
  EXPECT_EQ(s.status, SdpStatus::kInfeasible);
  EXPECT_FALSE(s.message.empty());
  EXPECT_EQ(s.y.size(), 0);  // never numbers
}

TEST(SdpTest, MalformedProgramsAreRejectedWithoutExiting) {
  // each of these would make CSDP exit() or misbehave; reaching the end of
  // the test proves the process survived
  const LmiProgram good = max_eigenvalue_program(fixed_symmetric(3));
  ASSERT_EQ(validate_lmi_program(good), "");

  auto expect_rejected = [](const char* what, const LmiProgram& prog) {
    const SdpSolution s = solve_lmi_program(prog);
    EXPECT_EQ(s.status, SdpStatus::kInvalidInput) << what;
    EXPECT_FALSE(s.message.empty()) << what;
    EXPECT_EQ(s.csdp_code, -1) << what;  // CSDP was never called
  };
  LmiProgram p = good;
  p.blocks[0].constant(0, 1) += 1.0;
  expect_rejected("asymmetric constant", p);
  p = good;
  p.blocks[0].terms[0].second(2, 2) = std::nan("");
  expect_rejected("NaN coefficient", p);
  p = good;
  p.blocks[0].terms[0].second = MatrixXd::Identity(2, 2);
  expect_rejected("wrong coefficient size", p);
  p = good;
  p.blocks[0].terms[0].first = 3;
  expect_rejected("variable out of range", p);
  p = good;
  p.num_variables = 2;
  p.objective = VectorXd::Ones(2);
  expect_rejected("unused variable (an empty CSDP constraint)", p);
  p = good;
  p.objective = VectorXd::Ones(2);
  expect_rejected("objective size", p);
  p = good;
  p.objective[0] = std::numeric_limits<double>::infinity();
  expect_rejected("infinite objective", p);
  p = good;
  p.blocks.clear();
  expect_rejected("no blocks", p);
  p = good;
  p.num_variables = 0;
  expect_rejected("no variables", p);
  p = good;
  p.blocks[0].constant = MatrixXd(0, 0);
  expect_rejected("empty block", p);
  SdpSettings settings;
  settings.max_iterations = 0;
  EXPECT_EQ(solve_lmi_program(good, settings).status, SdpStatus::kInvalidInput);
}

TEST(SdpTest, PrintsNothing) {
  testing::internal::CaptureStdout();
  const SdpSolution s = solve_lmi_program(max_eigenvalue_program(fixed_symmetric(5)));
  std::fflush(stdout);
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_EQ(s.status, SdpStatus::kSolved);
  EXPECT_EQ(printed, "");
}

// A param.csdp that would wreck any solve that read it: loose tolerances,
// one iteration, verbose output.
void write_hostile_param_file(const std::filesystem::path& dir) {
  std::ofstream f(dir / "param.csdp");
  f << "axtol=1.0e-1\natytol=1.0e-1\nobjtol=1.0e-1\npinftol=1.0e0\ndinftol=1.0e0\n"
       "maxiter=1\nminstepfrac=0.10\nmaxstepfrac=0.20\nminstepp=1.0e-1\nminstepd=1.0e-1\n"
       "usexzgap=0\ntweakgap=1\naffine=1\nprintlevel=5\nperturbobj=0\nfastmode=1\n";
}

TEST(SdpTest, HostileParamFileInTheWorkingDirectoryIsIgnored) {
  const LmiProgram prog = max_eigenvalue_program(fixed_symmetric(6));
  const SdpSolution reference = solve_lmi_program(prog);
  ASSERT_EQ(reference.status, SdpStatus::kSolved);

  const std::filesystem::path old_cwd = std::filesystem::current_path();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("auvdive_param_csdp_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  write_hostile_param_file(dir);
  std::filesystem::current_path(dir);

  // the file is live in this directory: CSDP's own initparams reads it
  paramstruc read_back;
  int printlevel = 0;
  testing::internal::CaptureStdout();  // initparams echoes what it read
  initparams(&read_back, &printlevel);
  std::fflush(stdout);
  testing::internal::GetCapturedStdout();
  EXPECT_EQ(read_back.maxiter, 1);
  EXPECT_EQ(printlevel, 5);

  testing::internal::CaptureStdout();
  const SdpSolution s = solve_lmi_program(prog);
  std::fflush(stdout);
  const std::string printed = testing::internal::GetCapturedStdout();
  std::filesystem::current_path(old_cwd);
  std::filesystem::remove_all(dir);

  ASSERT_EQ(s.status, SdpStatus::kSolved) << s.message;
  EXPECT_EQ(s.y[0], reference.y[0]);  // bit for bit
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace auvdive
