#include "controllers/mpc/horizon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace auvdive {
namespace {

constexpr double kDeg = M_PI / 180.0;

HorizonSpec paper_spec() {
  HorizonSpec s;  // defaults are the paper's: Np 30, Nu 2, limits 30/25 deg, 5 deg/s
  return s;
}

// Checks the deflection and rate bounds directly on the input sequence.
bool inputs_within_bounds(const HorizonSpec& s, const Vector2& u_prev, const Eigen::VectorXd& dU,
                          double slack) {
  Vector2 u = u_prev;
  const Vector2 limit = s.actuator.deflection_limit();
  for (int i = 0; i < s.control_horizon; ++i) {
    const Vector2 du = dU.segment<2>(2 * i);
    u += du;
    for (int e = 0; e < 2; ++e) {
      if (std::abs(u[e]) > limit[e] + slack) return false;
      if (std::abs(du[e]) > s.move_limit() + slack) return false;
    }
  }
  return true;
}

TEST(Horizon, InputRowsAgreeWithTheInputSequence) {
  const HorizonSpec s = [] {
    HorizonSpec h = paper_spec();
    h.control_horizon = 3;
    return h;
  }();
  const int rows = num_input_rows(s);
  ASSERT_EQ(rows, 24);
  Eigen::MatrixXd M(rows, s.num_moves());
  input_constraint_matrix(s, M);
  Eigen::VectorXd gamma(rows);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u_dist(-32 * kDeg, 32 * kDeg);
  std::uniform_real_distribution<double> du_dist(-0.7 * kDeg, 0.7 * kDeg);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vector2 u_prev(u_dist(rng), u_dist(rng));
    Eigen::VectorXd dU(s.num_moves());
    for (int i = 0; i < dU.size(); ++i) dU[i] = du_dist(rng);
    input_constraint_bounds(s, u_prev, gamma);
    const bool rows_hold = ((M * dU - gamma).array() <= 0.0).all();
    EXPECT_EQ(rows_hold, inputs_within_bounds(s, u_prev, dU, 0.0)) << "trial " << trial;
    (rows_hold ? inside : outside)++;
  }
  EXPECT_GT(inside, 100);  // both outcomes were exercised
  EXPECT_GT(outside, 100);
}

TEST(Horizon, ReferenceIsPreviewedOneStepAhead) {
  HorizonSpec s = paper_spec();
  s.horizon = 4;
  const ReferenceFn ref = [](double t) { return Vector2(t, -t); };
  Eigen::VectorXd y_ref(8);
  stack_reference(s, ref, 2.0, y_ref);
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(y_ref[2 * i], 2.0 + (i + 1) * 0.1);
    EXPECT_DOUBLE_EQ(y_ref[2 * i + 1], -(2.0 + (i + 1) * 0.1));
  }
  EXPECT_THROW(stack_reference(s, ReferenceFn(), 0.0, y_ref), std::invalid_argument);
}

TEST(Horizon, OutputBoundsAreThePapersDepthAndPitchLimits) {
  HorizonSpec s = paper_spec();
  s.horizon = 3;
  Eigen::VectorXd lo(6), hi(6);
  stack_output_bounds(s, lo, hi);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(lo[2 * i], 0.0);
    EXPECT_EQ(hi[2 * i], 5.0);
    EXPECT_DOUBLE_EQ(lo[2 * i + 1], -5 * kDeg);
    EXPECT_DOUBLE_EQ(hi[2 * i + 1], 5 * kDeg);
  }
}

TEST(Horizon, SafeInputIsRateLimitedAndMovesTowardTheLimits) {
  const HorizonSpec s = paper_spec();
  const double du = s.move_limit();
  EXPECT_DOUBLE_EQ(du, 0.5 * kDeg);
  // Inside: the target is reached if it is one move away.
  Vector2 u = safe_input(s, Vector2(0.1, -0.1), Vector2(0.1 + 0.2 * kDeg, -0.1));
  EXPECT_DOUBLE_EQ(u[0], 0.1 + 0.2 * kDeg);
  EXPECT_DOUBLE_EQ(u[1], -0.1);
  // Far targets are approached by one move, never past the limit.
  u = safe_input(s, Vector2(29.8 * kDeg, 0.0), Vector2(1.0, -1.0));
  EXPECT_DOUBLE_EQ(u[0], 30 * kDeg);
  EXPECT_DOUBLE_EQ(u[1], -du);
  // Outside the limits (bad input): back toward them by one move.
  u = safe_input(s, Vector2(40 * kDeg, -40 * kDeg), Vector2(40 * kDeg, -40 * kDeg));
  EXPECT_NEAR(u[0], 40 * kDeg - du, 1e-15);
  EXPECT_NEAR(u[1], -40 * kDeg + du, 1e-15);
  EXPECT_TRUE(input_bounds_feasible(s, Vector2(30.5 * kDeg, -25.5 * kDeg)));
  EXPECT_FALSE(input_bounds_feasible(s, Vector2(30.6 * kDeg, 0.0)));
  EXPECT_FALSE(input_bounds_feasible(s, Vector2(0.0, std::nan(""))));
}

TEST(Horizon, TrackingCostIsWeightedSquares) {
  HorizonSpec s = paper_spec();
  s.output_weight = 2.0;
  s.input_weight = 3.0;
  Eigen::VectorXd Y(2), ref(2), dU(2);
  Y << 1.0, 2.0;
  ref << 0.5, 2.5;
  dU << 0.1, -0.2;
  EXPECT_DOUBLE_EQ(tracking_cost(s, Y, ref, dU), 2.0 * 0.5 + 3.0 * 0.05);
}

TEST(Horizon, ValidationNamesTheBadField) {
  EXPECT_NO_THROW(validate_horizon(paper_spec()));
  auto expect_error = [](HorizonSpec s, const char* word) {
    try {
      validate_horizon(s);
      ADD_FAILURE() << "accepted a bad " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  HorizonSpec s = paper_spec();
  s.horizon = 0;
  expect_error(s, "horizon");
  s = paper_spec();
  s.control_horizon = 31;
  expect_error(s, "control_horizon");
  s = paper_spec();
  s.input_weight = 0.0;
  expect_error(s, "input_weight");
  s = paper_spec();
  s.output_weight = -1.0;
  expect_error(s, "output_weight");
  s = paper_spec();
  s.period = 0.0;
  expect_error(s, "period");
  s = paper_spec();
  s.outputs.depth_min = 6.0;
  expect_error(s, "depth_min");
  s = paper_spec();
  s.actuator.rate_limit = 0.0;
  expect_error(s, "rate");
  s = paper_spec();
  s.outputs.pitch_limit = 0.0;
  expect_error(s, "pitch_limit");
}

}  // namespace
}  // namespace auvdive
