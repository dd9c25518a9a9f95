// Wave kinematics interpolation error against its bound, the wave load
// against ocean::morison_wave_load (a second implementation), and the
// hull's still-water loads against their formulas.
#include "src/physics/hydrodynamics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/ocean/morison.h"
#include "src/physics/mujoco_plant.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

VehicleParams dolphin() {
  ModelPtr m = load_mjcf(kModel);
  return load_vehicle_params(m.get(), kModel);
}

std::shared_ptr<const ocean::WaveField> sea_state_3(double heading) {
  ocean::SeaSpec spec;  // the paper's sea: PM, Hs 0.88 m, T0 7.5 s, 271 components
  spec.heading = heading;
  spec.seed = 7;
  return std::make_shared<const ocean::WaveField>(spec);
}

// A pose moving at constant velocity (no pitch rate): its prediction is exact.
SnamePose moving_pose(double t) {
  SnamePose p;
  p.u = 1.832;
  p.w = 0.05;
  p.pitch = 0.04;
  double xdot, zdot;
  earth_from_body(p.pitch, p.u, p.w, &xdot, &zdot);
  p.x = 5.0 + xdot * t;
  p.depth = 3.5 + zdot * t;
  return p;
}

TEST(WaveInterpolation, ErrorStaysUnderTheLinearInterpolationBound) {
  const double h = 0.02;
  for (double heading : {0.0, M_PI / 4, M_PI}) {
    const auto waves = sea_state_3(heading);
    Hydrodynamics hydro(dolphin(), waves, h);
    // |f''| <= sum a omega^n e^{-k d} omega_e^2 with |omega_e| <= omega + k U.
    double bound_w = 0, bound_dw = 0, bound_eta = 0, w_var = 0;
    const double d_min = 2.5, U = 1.9;
    for (const ocean::WaveComponent& c : waves->components()) {
      const double we2 = std::pow(c.omega + c.k * U, 2);
      const double decay = std::exp(-c.k * d_min);
      bound_eta += c.amplitude * we2;
      bound_w += c.amplitude * c.omega * decay * we2;
      bound_dw += c.amplitude * c.omega * c.omega * decay * we2;
      w_var += 0.5 * std::pow(c.amplitude * c.omega * decay, 2);
    }
    const double scale = h * h / 8.0;
    double err_w = 0, err_dw = 0, err_eta = 0;
    for (int i = 0; i <= 20000; ++i) {
      const double t = 0.001 * i;
      const SnamePose p = moving_pose(t);
      const auto approx = hydro.kinematics(t, p);
      const auto exact = hydro.exact_kinematics(t, p);
      for (int j = 0; j < hydro.num_points(); ++j) {
        err_w = std::max(err_w, std::abs(approx[j].w - exact[j].w));
        err_dw = std::max(err_dw, std::abs(approx[j].dw - exact[j].dw));
        err_eta = std::max(err_eta, std::abs(approx[j].eta - exact[j].eta));
      }
    }
    EXPECT_LE(err_w, scale * bound_w) << heading;
    EXPECT_LE(err_dw, scale * bound_dw) << heading;
    EXPECT_LE(err_eta, scale * bound_eta) << heading;
    // ... and that bound is small against the motion itself (under 1 %).
    EXPECT_LT(scale * bound_w, 0.01 * std::sqrt(w_var)) << heading;
    EXPECT_GT(err_w, 0.0);  // it did interpolate
  }
}

TEST(WaveInterpolation, FinsTakeTheStripLineWithinTheSpatialBound) {
  // The fins sit on the hull axis between two strips; their kinematics
  // come from interpolation along the strips, error <= (k dx)^2/8 per
  // component.
  const VehicleParams p = dolphin();
  const auto waves = sea_state_3(M_PI / 4);
  Hydrodynamics hydro(p, waves, 0.0);
  const double dx = std::abs(p.strip_x[1] - p.strip_x[0]);
  double bound_w = 0;
  for (const ocean::WaveComponent& c : waves->components()) {
    const double kx = c.k * std::abs(std::cos(M_PI / 4));
    bound_w += c.amplitude * c.omega * std::exp(-c.k * 3.0) * kx * kx * dx * dx / 8.0;
  }
  double err = 0;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.1 * i;
    const SnamePose pose = moving_pose(t);
    const auto k = hydro.exact_kinematics(t, pose);
    for (int f = 0; f < 2; ++f) {
      const FinParams& fin = p.fins[f];
      double ex, ez;
      earth_from_body(pose.pitch, fin.x, fin.z, &ex, &ez);
      const double x = pose.x + ex, d = pose.depth + ez;
      ocean::PointKinematics direct;
      waves->kinematics(t, &x, nullptr, &d, 1, &direct);
      err = std::max(err, std::abs(k[hydro.num_points() - 3 + f].w - direct.w));
    }
  }
  EXPECT_GT(err, 0.0);
  EXPECT_LE(err, bound_w * 1.2);  // the depth varies a little along the line too
}

TEST(WaveLoad, MatchesTheOceanModulesMorisonWaveLoad) {
  // Level and fully submerged, the waves' share of the hull load is the
  // Morison inertia plus the change of cross-flow drag, as src/ocean
  // computes it independently.
  VehicleParams p = dolphin();
  p.axis_z = 0.0;  // src/ocean puts the strips on the CG's line
  const auto waves = sea_state_3(M_PI / 4);
  Hydrodynamics hydro(p, waves, 0.0);
  ocean::HullStrips strips{p.strip_x, p.strip_diameter, p.strip_length};
  const ocean::MorisonCoefficients c{p.cross_flow_cd, p.inertia_cm};
  const double fins[2] = {0, 0};
  double max_err = 0, max_load = 0;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.37 * i;
    SnamePose pose;
    pose.x = 1.832 * t;
    pose.depth = 5.0;
    pose.pitch = 0.03;
    pose.u = 1.832;
    pose.w = 0.04 * std::sin(t);
    pose.q = 0.01 * std::cos(t);
    const HydroLoads L = hydro.loads(t, pose, fins);
    ocean::HullMotion m;
    m.x = pose.x;
    m.depth = pose.depth;
    m.pitch = pose.pitch;
    m.u = pose.u;
    m.w = pose.w;
    m.q = pose.q;
    const ocean::HullLoad ref = ocean::morison_wave_load(*waves, strips, c, m, t);
    max_err = std::max(max_err, std::abs(L.wave_heave_force - ref.heave_force));
    max_err = std::max(max_err, std::abs(L.wave_pitch_moment - ref.pitch_moment));
    max_load = std::max(max_load, std::abs(ref.heave_force));
  }
  EXPECT_GT(max_load, 200.0);  // a real sea
  EXPECT_LT(max_err, 1e-6 * max_load);
}

TEST(WaveLoad, WaveScaleScalesTheSeaTheVehicleFeels) {
  // Held still and deep, the waves' load is Morison inertia (linear in the
  // kinematics) plus a drag change (quadratic, small): half the sea gives
  // very nearly half the load; zero gives calm water.
  const auto waves = sea_state_3(M_PI / 4);
  Hydrodynamics full(dolphin(), waves, 0.0), half(dolphin(), waves, 0.0, 0.5),
      none(dolphin(), waves, 0.0, 0.0);
  const double fins[2] = {0, 0};
  double sum_full = 0, sum_half = 0;
  for (int i = 0; i < 100; ++i) {
    SnamePose pose;
    pose.depth = 6.0;
    const double t = 0.5 * i;
    sum_full += std::abs(full.loads(t, pose, fins).wave_heave_force);
    sum_half += std::abs(half.loads(t, pose, fins).wave_heave_force);
    EXPECT_EQ(none.loads(t, pose, fins).wave_heave_force, 0.0);
  }
  EXPECT_NEAR(sum_half / sum_full, 0.5, 0.02);
}

TEST(StillWater, CalmLoadsHaveNoWavePartAndDampHeave) {
  const VehicleParams p = dolphin();
  Hydrodynamics hydro(p, ocean::WaveField::calm(), 0.02);
  SnamePose pose;
  pose.depth = 3.5;
  pose.u = 1.832;
  pose.w = 0.1;
  const double fins[2] = {0, 0};
  const HydroLoads L = hydro.loads(0.0, pose, fins);
  EXPECT_EQ(L.wave_heave_force, 0.0);
  EXPECT_EQ(L.wave_pitch_moment, 0.0);
  // Cross-flow drag: -1/2 rho Cd sum(D dx) w |w|.
  double sum_d = 0;
  for (std::size_t i = 0; i < p.strip_x.size(); ++i)
    sum_d += p.strip_diameter[i] * p.strip_length[i];
  EXPECT_NEAR(L.morison.Z, -0.5 * p.water_density * p.cross_flow_cd * sum_d * 0.01, 1e-9);
  // Linear hull lift: 1/2 rho L^2 u Z'w w; Munk moment (a_z - a_x) u w.
  const double Lr = p.ref_length;
  EXPECT_NEAR(L.hull_lift.Z, 0.5 * p.water_density * Lr * Lr * 1.832 * p.Zw * 0.1, 1e-9);
  EXPECT_NEAR(L.added_mass.M, (p.added_mass_heave - p.added_mass_surge) * 1.832 * 0.1, 1e-9);
  // Every heave-damping term opposes the sinking.
  EXPECT_LT(L.morison.Z + L.hull_lift.Z + L.fins[0].Z + L.fins[1].Z, 0.0);
}

}  // namespace
}  // namespace auvdive::physics

namespace auvdive::physics {
namespace {

TEST(WaveSurgeForce, LongWaveGivesDisplacedMassPlusSurgeAddedMassTimesTheWaterAcceleration) {
  // A long regular wave (k L = 0.15) on the hull at rest and level: the
  // water's axial acceleration is nearly uniform over the hull, so the
  // axial inertia is (rho V + a_x) du + rho V_mast du_mast (Froude-Krylov
  // plus the surge added mass's share; the mast has none of its own).
  const VehicleParams p = dolphin();
  const auto wave = ocean::WaveField::regular(0.5, 0.5, M_PI / 4);
  Hydrodynamics hydro(p, wave, 0.0);
  SnamePose pose;
  pose.depth = 3.5;
  const double fins[2] = {0, 0};
  double volume = 0;
  for (std::size_t i = 0; i < p.strip_x.size(); ++i) {
    volume += M_PI / 4 * p.strip_diameter[i] * p.strip_diameter[i] * p.strip_length[i];
  }
  const double mast_length = p.mast_base_z - p.mast_top_z;
  double peak = 0, max_err = 0;
  for (double t = 0; t < 12.6; t += 0.3) {
    const HydroLoads L = hydro.loads(t, pose, fins);
    const std::vector<ocean::PointKinematics> k = hydro.exact_kinematics(t, pose);
    double du_cg, du_mast;
    {
      ocean::PointKinematics kin;
      const double x = 0, d = pose.depth;
      wave->kinematics(t, &x, nullptr, &d, 1, &kin);
      du_cg = kin.du;
    }
    du_mast = k[hydro.num_points() - 1].du;
    const double expected = (p.water_density * volume + p.added_mass_surge) * du_cg +
                            p.water_density * p.mast_section_area * mast_length * du_mast;
    max_err = std::max(max_err, std::abs(L.axial_wave.X - expected));
    peak = std::max(peak, std::abs(expected));
    EXPECT_NEAR(L.axial_wave.M,
                p.axis_z * (L.axial_wave.X -
                            p.water_density * p.mast_section_area * mast_length * du_mast) +
                    0.5 * (p.mast_base_z + p.mast_top_z) * p.water_density * p.mast_section_area *
                        mast_length * du_mast,
                1e-3 * peak);
  }
  EXPECT_GT(peak, 100.0);  // not trivially: over 0.1 kN
  EXPECT_LT(max_err, 0.01 * peak);
  // The logged wave surge force is that inertia plus the (small) change of
  // the axial drag the orbital velocity makes; in calm water it is zero.
  Hydrodynamics calm(p, ocean::WaveField::calm(), 0.0);
  EXPECT_EQ(calm.loads(1.0, pose, fins).wave_surge_force, 0.0);
}

}  // namespace
}  // namespace auvdive::physics
