// Elevator lift and drag against the thin-wing formula, for both signs of
// angle and both flow directions; drag is never a thrust.
#include "src/physics/fin_lift.h"

#include <gtest/gtest.h>

#include <cmath>

namespace auvdive::physics {
namespace {

constexpr double kRho = 1025.0;

FinParams test_fin() {
  FinParams f;
  f.area = 0.233;
  f.aspect_ratio = 2.0;
  f.lift_slope = M_PI * 2.0 / (1.0 + std::sqrt(2.0));  // low-aspect formula, AR 2
  f.efficiency = 0.9;
  f.cd0 = 0.01;
  f.stall_angle = 0.40;
  f.stall_width = 0.12;
  return f;
}

TEST(FinLift, LinearRangeMatchesTheFormulaForBothSigns) {
  const FinParams f = test_fin();
  const double U = 1.832;
  for (double deg : {-10.0, -5.0, 2.0, 5.0, 10.0}) {
    const double delta = deg * M_PI / 180.0;
    const FinForce F = fin_force(f, delta, U, 0.0, kRho);
    const double lift = 0.5 * kRho * U * U * f.area * f.lift_slope * delta;
    EXPECT_NEAR(F.lift, lift, 1e-9 * std::abs(lift)) << deg;
    // Level flow: lift is vertical, up (Z < 0) for a positive deflection.
    EXPECT_NEAR(F.Z, -lift, 1e-9 * std::abs(lift)) << deg;
    const double cd = f.cd0 + std::pow(f.lift_slope * delta, 2) / (M_PI * 0.9 * 2.0);
    EXPECT_NEAR(F.X, -0.5 * kRho * U * U * f.area * cd, 1e-9) << deg;
  }
}

TEST(FinLift, FlowFromBelowActsLikeAPositiveAngle) {
  // The body sinking (w_r > 0) at forward speed: the water meets the fin
  // from below, so the fin lifts up, damping the heave.
  const FinParams f = test_fin();
  const FinForce F = fin_force(f, 0.0, 1.832, 0.05, kRho);
  EXPECT_NEAR(F.alpha, std::atan2(0.05, 1.832), 1e-15);
  EXPECT_LT(F.Z, 0.0);
  const FinForce G = fin_force(f, 0.0, 1.832, -0.05, kRho);
  EXPECT_GT(G.Z, 0.0);
  EXPECT_NEAR(G.Z, -F.Z, 1e-9);
}

TEST(FinLift, LiftIsOddAndStallsAboveTheStallAngle) {
  const FinParams f = test_fin();
  for (double a = 0.0; a < M_PI; a += 0.05) {
    EXPECT_NEAR(fin_lift_coefficient(f, -a), -fin_lift_coefficient(f, a), 1e-12);
    EXPECT_NEAR(fin_drag_coefficient(f, -a), fin_drag_coefficient(f, a), 1e-12);
  }
  const double a30 = 30.0 * M_PI / 180.0;
  EXPECT_LT(fin_lift_coefficient(f, a30), f.lift_slope * a30);
  EXPECT_NEAR(fin_lift_coefficient(f, a30), std::sin(2.0 * a30), 1e-12);  // past the blend
  // Broadside: no lift, flat-plate drag.
  EXPECT_NEAR(fin_lift_coefficient(f, M_PI / 2), 0.0, 1e-12);
  EXPECT_NEAR(fin_drag_coefficient(f, M_PI / 2), f.cd0 + 2.0, 1e-12);
}

TEST(FinLift, DragNeverPushesInAnyFlowOrDeflection) {
  // Power of the fin force on the relative motion, F . v_r, must be <= 0
  // for drag and 0 for lift: the total can never feed energy in.
  const FinParams f = test_fin();
  for (double delta = -0.6; delta <= 0.6; delta += 0.1) {
    for (double gamma = -M_PI; gamma < M_PI; gamma += 0.13) {
      const double u = 1.5 * std::cos(gamma), w = 1.5 * std::sin(gamma);
      const FinForce F = fin_force(f, delta, u, w, kRho);
      EXPECT_GE(F.drag, 0.0);
      const double power = F.X * u + F.Z * w;
      EXPECT_NEAR(power, -F.drag * 1.5, 1e-9 * (1.0 + F.drag));
    }
  }
}

TEST(FinLift, ReverseFlowHasTheFlatPlateSign) {
  // Moving backward while sinking slightly: a flat plate at small angle
  // pushes up against the sinking (lift opposes the normal velocity).
  const FinParams f = test_fin();
  const FinForce F = fin_force(f, 0.0, -1.0, 0.05, kRho);
  EXPECT_LT(F.Z, 0.0);
  EXPECT_GT(F.X, 0.0);  // drag opposes the backward motion
}

TEST(FinLift, NoFlowNoForce) {
  const FinForce F = fin_force(test_fin(), 0.3, 0.0, 0.0, kRho);
  EXPECT_EQ(F.X, 0.0);
  EXPECT_EQ(F.Z, 0.0);
}

}  // namespace
}  // namespace auvdive::physics
