// Partial submergence of hull strips and mast: the closed forms, and the
// whole vehicle's buoyancy going smoothly to zero as it rises out of calm
// water.
#include "src/physics/buoyancy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/physics/hydrodynamics.h"
#include "src/physics/mujoco_plant.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

TEST(Buoyancy, CircleSegmentClosedForms) {
  const double r = 0.5;
  EXPECT_DOUBLE_EQ(submerged_circle(r, 0.6).area, M_PI * r * r);
  EXPECT_DOUBLE_EQ(submerged_circle(r, -0.6).area, 0.0);
  // Half submerged: half the circle, centroid 4r/(3 pi) below the centre.
  const CircleSubmergence half = submerged_circle(r, 0.0);
  EXPECT_NEAR(half.area, 0.5 * M_PI * r * r, 1e-12);
  EXPECT_NEAR(half.centroid, 4.0 * r / (3.0 * M_PI), 1e-12);
  EXPECT_NEAR(half.fraction, 0.5, 1e-12);
  // Symmetry: wet area at h plus wet area at -h is the whole circle.
  for (double h = -0.5; h <= 0.5; h += 0.05) {
    EXPECT_NEAR(submerged_circle(r, h).area + submerged_circle(r, -h).area, M_PI * r * r, 1e-12);
  }
}

TEST(Buoyancy, CircleAreaSlopeIsTheWaterlineWidth) {
  // dA/dh = 2 sqrt(r^2 - h^2): zero at both ends, so no kink in the force.
  const double r = 0.5, e = 1e-6;
  for (double h = -0.45; h <= 0.45; h += 0.05) {
    const double slope =
        (submerged_circle(r, h + e).area - submerged_circle(r, h - e).area) / (2 * e);
    EXPECT_NEAR(slope, 2.0 * std::sqrt(r * r - h * h), 1e-5) << h;
  }
}

TEST(Buoyancy, SmoothClampIsC1) {
  const double eps = 0.05;
  EXPECT_DOUBLE_EQ(smooth_unit_clamp(-1.0, eps), 0.0);
  EXPECT_DOUBLE_EQ(smooth_unit_clamp(0.5, eps), 0.5);
  EXPECT_DOUBLE_EQ(smooth_unit_clamp(2.0, eps), 1.0);
  double prev = smooth_unit_clamp(-0.1, eps), prev_slope = 0.0;
  for (double x = -0.099; x <= 1.1; x += 0.001) {
    const double v = smooth_unit_clamp(x, eps);
    const double slope = (v - prev) / 0.001;
    EXPECT_GE(slope, -1e-12);
    EXPECT_LE(std::abs(slope - prev_slope), 0.001 / (2 * eps) + 1e-6);  // bounded curvature
    prev = v;
    prev_slope = slope;
  }
}

TEST(Buoyancy, VehicleBuoyancyGoesSmoothlyToZeroAboveCalmWater) {
  ModelPtr m = load_mjcf(kModel);
  const VehicleParams p = load_vehicle_params(m.get(), kModel);
  Hydrodynamics hydro(p, nullptr, 0.0);
  double volume = 0;
  for (std::size_t i = 0; i < p.strip_x.size(); ++i) {
    volume += M_PI * 0.25 * p.strip_diameter[i] * p.strip_diameter[i] * p.strip_length[i];
  }
  const double mast = p.mast_section_area * (p.mast_base_z - p.mast_top_z);
  const double rho_g = p.water_density * p.gravity;
  const double fins[2] = {0, 0};
  SnamePose pose;
  // Deep: hull and mast fully submerged.
  pose.depth = 10.0;
  EXPECT_NEAR(-hydro.still_water_loads(pose, fins).buoyancy.Z, rho_g * (volume + mast), 1e-6);
  // Rising from 4 m to 1.5 m above the surface in 1 mm steps: the force
  // falls monotonically to exactly zero, without jumps.
  double prev = -hydro.still_water_loads(pose, fins).buoyancy.Z;
  double max_jump = 0;
  const double step = 0.001;
  for (pose.depth = 4.0; pose.depth >= -1.5; pose.depth -= step) {
    const double B = -hydro.still_water_loads(pose, fins).buoyancy.Z;
    EXPECT_LE(B, prev + 1e-6);
    max_jump = std::max(max_jump, prev - B);
    prev = B;
  }
  EXPECT_EQ(prev, 0.0);
  // The steepest fall is the hull's waterplane, rho g sum(D dx), per metre.
  double waterplane = 0;
  for (std::size_t i = 0; i < p.strip_x.size(); ++i)
    waterplane += p.strip_diameter[i] * p.strip_length[i];
  EXPECT_LE(max_jump, rho_g * waterplane * step * 1.01);
}

}  // namespace
}  // namespace auvdive::physics
