// The 6-DOF vehicle (models/dolphin_mk2_6dof.xml, src/physics/
// hydrodynamics_6dof.h, mujoco_plant_6dof.h) against closed forms and
// invariants: cross-flow drag on the strips, Morison inertia in a regular
// wave of any heading, roll restoring W BG sin(phi), rudder lift, the
// frame conversions, free fall at g, rest, symmetry in head and following
// seas, calm-water energy, and the vertical plane's identification.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "src/ocean/wave_field.h"
#include "src/physics/buoyancy.h"
#include "src/physics/fin_lift.h"
#include "src/physics/hydrodynamics_6dof.h"
#include "src/physics/identify.h"
#include "src/physics/mujoco_plant_6dof.h"
#include "src/plant/paper_model.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2_6dof.xml";
constexpr double kDeg = M_PI / 180.0;

Vehicle6dofParams model_params() {
  ModelPtr m = load_mjcf(kModel);
  return load_vehicle_6dof_params(m.get(), kModel);
}

double total_mass(const std::string& path = kModel) {
  ModelPtr m = load_mjcf(path);
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  return mass;
}

MujocoPlantConfig config(double speed = 1.832) {
  MujocoPlantConfig c;
  c.model_path = kModel;
  c.speed = speed;
  return c;
}

TEST(SixDof, ModelIsDetectedByItsJoints) {
  EXPECT_TRUE(mjcf_is_six_dof(kModel));
  EXPECT_FALSE(mjcf_is_six_dof(std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml"));
}

TEST(SixDof, FrameConversionRoundTripsAndMatchesMujocosBodyVelocity) {
  Pose6 p;
  p.x = 1.5;
  p.y = -0.7;
  p.depth = 3.2;
  p.roll = 0.3;
  p.pitch = -0.2;
  p.yaw = 2.0;
  p.u = 1.8;
  p.v = -0.3;
  p.w = 0.2;
  p.p = 0.1;
  p.q = -0.05;
  p.r = 0.07;
  double qpos[6], qvel[6];
  mujoco_from_pose6(p, qpos, qvel);
  const Pose6 b = pose6_from_mujoco(qpos, qvel);
  EXPECT_NEAR(b.roll, p.roll, 1e-12);
  EXPECT_NEAR(b.yaw, p.yaw, 1e-12);
  EXPECT_NEAR(b.v, p.v, 1e-12);
  EXPECT_NEAR(b.r, p.r, 1e-12);
  // MuJoCo's own body velocity (z up, y to port) in the hull's frame.
  MujocoPlant6dof plant(config());
  mjData* d = const_cast<mjData*>(plant.data());
  for (int i = 0; i < 6; ++i) {
    d->qpos[i] = qpos[i];
    d->qvel[i] = qvel[i];
  }
  mj_forward(plant.model(), d);
  mjtNum vel[6];  // [angular, linear] in the body's local frame, at its centre of mass
  const int hull = mj_name2id(plant.model(), mjOBJ_BODY, "hull");
  mj_objectVelocity(plant.model(), d, mjOBJ_BODY, hull, vel, 1);
  // ... moved to the body's origin: v_o = v_c - omega x ipos.
  const Eigen::Vector3d w(vel[0], vel[1], vel[2]);
  const Eigen::Vector3d c(plant.model()->body_ipos + 3 * hull);
  const Eigen::Vector3d vo = Eigen::Vector3d(vel[3], vel[4], vel[5]) - w.cross(c);
  for (int i = 0; i < 3; ++i) vel[3 + i] = vo[i];
  // MuJoCo body frame (x, y port, z up) = SNAME (x, -y, -z).
  EXPECT_NEAR(vel[3], p.u, 1e-9);
  EXPECT_NEAR(-vel[4], p.v, 1e-9);
  EXPECT_NEAR(-vel[5], p.w, 1e-9);
  EXPECT_NEAR(vel[0], p.p, 1e-9);
  EXPECT_NEAR(-vel[1], p.q, 1e-9);
  EXPECT_NEAR(-vel[2], p.r, 1e-9);
}

TEST(SixDof, CrossFlowDragOnTheStripsMatchesTheFormula) {
  // Deep, at rest in surge, moving in sway and heave and turning in yaw and
  // pitch: each strip's normal velocity is (v + r x, w - q x).
  Vehicle6dofParams P = model_params();
  Hydrodynamics6dof hydro(P, nullptr, 0.0);
  Pose6 p;
  p.depth = 10.0;
  p.v = 0.3;
  p.w = -0.2;
  p.r = 0.05;
  p.q = 0.04;
  const double zero[3] = {0, 0, 0};
  const HydroLoads6 L = hydro.still_water_loads(p, zero);
  const VehicleParams& b = P.base;
  double Y = 0, Z = 0, M = 0, N = 0;
  for (std::size_t i = 0; i < b.strip_x.size(); ++i) {
    const double x = b.strip_x[i];
    const double vy = p.v + p.r * x, vz = p.w - p.q * x;
    const double s = std::hypot(vy, vz);
    const double k =
        0.5 * b.water_density * b.cross_flow_cd * b.strip_diameter[i] * b.strip_length[i] * s;
    Y += -k * vy;
    Z += -k * vz;
    M += x * k * vz;
    N += -x * k * vy;
  }
  EXPECT_NEAR(L.cross_flow.f[1], Y, 1e-9 * std::abs(Y));
  EXPECT_NEAR(L.cross_flow.f[2], Z, 1e-9 * std::abs(Z));
  EXPECT_NEAR(L.cross_flow.f[4], M, 1e-9 * std::abs(M));
  EXPECT_NEAR(L.cross_flow.f[5], N, 1e-9 * std::abs(N));
  EXPECT_GT(std::abs(Y), 50.0);  // not trivially zero
}

// A uniform submerged cylinder at rest in a regular wave: the Morison
// inertia (no drag) against the closed form, for several headings.
class MorisonInertia : public ::testing::TestWithParam<double> {};

TEST_P(MorisonInertia, SubmergedCylinderInARegularWaveMatchesTheClosedForm) {
  const double heading = GetParam() * kDeg;
  Vehicle6dofParams P = model_params();
  const double D = 0.99;
  for (double& d : P.base.strip_diameter) d = D;
  P.base.cross_flow_cd = 0.0;  // inertia only
  const double a = 0.3, omega = 0.9, phase = 0.4, k = omega * omega / 9.81;
  Hydrodynamics6dof hydro(P, ocean::WaveField::regular(a, omega, heading, phase), 0.0);
  Pose6 pose;
  pose.depth = 5.0;
  const double depth = pose.depth + P.base.axis_z;
  const double x0 = P.base.strip_x.front() + 0.5 * P.base.strip_length.front();
  const double x1 = P.base.strip_x.back() - 0.5 * P.base.strip_length.back();
  const double kx = k * std::cos(heading);
  const double m = P.base.water_density * P.base.inertia_cm * M_PI * D * D / 4;
  const double amp = a * omega * omega * std::exp(-k * depth);
  const double zero[3] = {0, 0, 0};
  double worst = 0;
  for (double t : {0.0, 1.3, 2.9, 4.4}) {
    const HydroLoads6 L = hydro.loads(t, pose, zero);
    // int sin(th - kx x) dx and int cos(th - kx x) dx over the hull (x1 < x0).
    const double th = omega * t + phase;
    double Is, Ic;
    if (std::abs(kx) < 1e-12) {
      Is = (x0 - x1) * std::sin(th);
      Ic = (x0 - x1) * std::cos(th);
    } else {
      Is = (std::cos(th - kx * x0) - std::cos(th - kx * x1)) / kx;
      Ic = (std::sin(th - kx * x1) - std::sin(th - kx * x0)) / kx;
    }
    // Horizontal acceleration along the travel -a w^2 e^{-kd} sin, its
    // starboard part sin(heading); vertical (down +) a w^2 e^{-kd} cos.
    const double Y = -m * amp * std::sin(heading) * Is;
    const double Z = m * amp * Ic;
    worst = std::max({worst, std::abs(L.cross_flow.f[1] - Y), std::abs(L.cross_flow.f[2] - Z)});
  }
  // The midpoint rule over 20 strips: (k dx)^2 / 24 of the amplitude.
  EXPECT_LT(worst, 1e-3 * m * amp * (x0 - x1));
}

INSTANTIATE_TEST_SUITE_P(Headings, MorisonInertia,
                         ::testing::Values(0.0, 45.0, 90.0, 135.0, 200.0));

TEST(SixDof, RollRestoringIsWeightTimesBgTimesSinRoll) {
  const Vehicle6dofParams P = model_params();
  Hydrodynamics6dof hydro(P, nullptr, 0.0);
  const double W = total_mass() * P.base.gravity;
  const double zero[3] = {0, 0, 0};
  for (double roll : {5.0, 20.0, 45.0}) {
    Pose6 p;
    p.depth = 10.0;
    p.roll = roll * kDeg;
    const HydroLoads6 L = hydro.still_water_loads(p, zero);
    const double expected = -W * P.bg * std::sin(p.roll);
    EXPECT_NEAR(L.buoyancy.f[3], expected, 0.005 * std::abs(expected)) << roll << " deg";
    // Neutral: the buoyancy is the weight.
    EXPECT_NEAR(std::hypot(L.buoyancy.f[1], L.buoyancy.f[2]), W, 1e-4 * W);
  }
}

TEST(SixDof, RudderLiftMatchesTheFinFormulaAndTurnsTheNoseToStarboard) {
  const Vehicle6dofParams P = model_params();
  Hydrodynamics6dof hydro(P, nullptr, 0.0);
  Pose6 p;
  p.depth = 10.0;
  p.u = 1.832;
  const double rho = P.base.water_density;
  for (double delta : {3.0, 10.0, 35.0}) {
    const double d[3] = {0, 0, delta * kDeg};
    const HydroLoads6 L = hydro.still_water_loads(p, d);
    const FinParams& f = P.rudder;
    const double qS = 0.5 * rho * p.u * p.u * f.area;
    const double lift = qS * fin_lift_coefficient(f, delta * kDeg);
    const double drag = qS * fin_drag_coefficient(f, delta * kDeg);
    EXPECT_NEAR(L.rudder.f[1], -lift, 1e-9 * lift) << delta;
    EXPECT_NEAR(L.rudder.f[0], -drag, 1e-9 * drag) << delta;
    EXPECT_NEAR(L.rudder.f[5], f.x * -lift, 1e-9 * lift * std::abs(f.x)) << delta;
    EXPECT_GT(L.rudder.f[5], 0.0);  // nose to starboard
  }
  // Below stall it is the linear formula 1/2 rho U^2 S CL_alpha delta.
  const double d[3] = {0, 0, 3.0 * kDeg};
  const HydroLoads6 L = hydro.still_water_loads(p, d);
  const double linear = 0.5 * rho * p.u * p.u * P.rudder.area * P.rudder.lift_slope * 3.0 * kDeg;
  EXPECT_NEAR(-L.rudder.f[1], linear, 1e-9 * linear);
}

TEST(SixDof, DryHullFallsAtGravityUntilItTouchesTheWater) {
  MujocoPlant6dof plant(config(0.0));
  const double z0 = -3.0;
  plant.reset(Vector4(0, 0, z0, 0));
  const double g = plant.params().base.gravity;
  int checked = 0;
  for (int k = 1; k <= 2000; ++k) {
    ASSERT_TRUE(plant.step(Vector2::Zero())) << plant.failure();
    if (plant.hydrodynamics().last().hull_submerged_fraction > 0) break;
    if (k % 50 != 0 || k < 200) continue;
    const double t = plant.time();
    const double fall = plant.state()[kDepth] - z0;
    EXPECT_NEAR(2.0 * fall / (t * t), g, 0.02 * g) << "t = " << t;
    EXPECT_NEAR(plant.state()[kHeaveVel], g * t, 0.02 * g * t) << "t = " << t;
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

TEST(SixDof, SubmergedNeutralVehicleAtRestStaysAtRest) {
  MujocoPlant6dof plant(config(0.0));
  plant.reset(Vector4(0, 0, 3.5, 0));
  const Pose6 p0 = plant.pose();
  double max_move = 0, max_angle = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1)) << plant.failure();
    const Pose6 p = plant.pose();
    max_move = std::max(
        {max_move, std::abs(p.x - p0.x), std::abs(p.y - p0.y), std::abs(p.depth - p0.depth)});
    max_angle = std::max({max_angle, std::abs(p.roll), std::abs(p.pitch), std::abs(p.yaw)});
  }
  EXPECT_NEAR(plant.time(), 60.0, 1e-9);
  EXPECT_LT(max_move, 1e-3);
  EXPECT_LT(max_angle, 1e-4);
}

// The largest |roll| and |y| over a run in sea state 3 at a heading, depth
// kept by holding the elevators at zero (trimmed), the heading hold on.
struct SeaRun {
  double max_roll = 0, max_y = 0, max_rudder = 0;
};
SeaRun sea_run(double heading_deg, double duration) {
  ocean::SeaSpec spec;
  spec.heading = heading_deg * kDeg;
  spec.seed = 7;
  MujocoPlantConfig c = config();
  c.waves = std::make_shared<const ocean::WaveField>(spec);
  MujocoPlant6dof plant(c);
  plant.reset(Vector4(0, 0, 3.5, 0));
  SeaRun r;
  for (int k = 0; k < std::lround(duration / 0.1); ++k) {
    EXPECT_TRUE(plant.advance(Vector2::Zero(), 0.1)) << plant.failure();
    const Pose6 p = plant.pose();
    r.max_roll = std::max(r.max_roll, std::abs(p.roll));
    r.max_y = std::max(r.max_y, std::abs(p.y));
    r.max_rudder = std::max(r.max_rudder, std::abs(plant.rudder()));
  }
  return r;
}

TEST(SixDof, HeadAndFollowingSeasLeaveRollAndSwayAtZeroObliqueSeasDoNot) {
  for (double heading : {0.0, 180.0}) {
    const SeaRun r = sea_run(heading, 20.0);
    EXPECT_LT(r.max_roll, 0.05 * kDeg) << heading;
    EXPECT_LT(r.max_y, 0.01) << heading;
    EXPECT_LT(r.max_rudder, 0.05 * kDeg) << heading;  // no rudder activity needed
  }
  const SeaRun oblique = sea_run(45.0, 20.0);
  EXPECT_GT(oblique.max_roll, 0.2 * kDeg);
  EXPECT_GT(oblique.max_y, 0.01);
}

TEST(SixDof, AddedMassIsInTheMassMatrixAtEveryAttitude) {
  // After a step's dynamics, MuJoCo's mass matrix is the rigid body's plus
  // J^T M_A J: a body-frame heave push accelerates the submerged hull as
  // (m + a_z) in the body frame, whatever the roll and yaw.
  MujocoPlant6dof plant(config(0.0));
  Pose6 p;
  p.depth = 5.0;
  p.roll = 0.4;
  p.yaw = 1.1;
  p.pitch = 0.1;
  plant.set_pose(p);
  const mjModel* m = plant.model();
  mjData* d = const_cast<mjData*>(plant.data());
  std::vector<mjtNum> M(m->nv * m->nv), Mr(m->nv * m->nv);
  mj_fullM(m, M.data(), d->qM);
  // The rigid body alone: the same state without the callback's share.
  DataPtr rigid(mj_makeData(m));
  for (int i = 0; i < m->nq; ++i) rigid->qpos[i] = d->qpos[i];
  mj_fwdPosition(m, rigid.get());
  mj_fullM(m, Mr.data(), rigid->qM);
  const Matrix6 J = velocity_jacobian(plant.pose());
  const Matrix6 expected = J.transpose() * plant.hydrodynamics().added_mass() * J;
  double worst = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      worst = std::max(worst, std::abs(M[i * m->nv + j] - Mr[i * m->nv + j] - expected(i, j)));
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_NEAR(plant.hydrodynamics().added_mass()(2, 2), plant.params().added_mass[2], 1e-9);
}

// The MJCF with the thruster's speed loop switched off.
std::string thruster_off_model() {
  std::ifstream in(kModel);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string gains = "name=\"thruster_gains\" data=\"3000 1000\"";
  const auto at = xml.find(gains);
  if (at == std::string::npos) return "";
  xml.replace(at, gains.size(), "name=\"thruster_gains\" data=\"0 0\"");
  // The mesh path is inline; the file can live anywhere.
  const auto path = std::filesystem::temp_directory_path() / "auvdive_6dof_thruster_off.xml";
  std::ofstream(path) << xml;
  return path.string();
}

// Simpson's rule over [a, b] (zero if b <= a).
template <typename F>
double integral(F f, double a, double b) {
  if (b <= a) return 0.0;
  const int n = 400;
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return sum * h / 3.0;
}

// Mechanical energy in calm water: MuJoCo's rigid-body kinetic and gravity
// energy, 1/2 nu^T M_A nu with the wetted added mass at the current pose,
// the buoyancy's potential rho g sum dx G(h) with G' = the strip's
// submerged area (any roll: the sections are circles) and the mast's
// likewise, and the servos' springs.
double energy(MujocoPlant6dof& plant, mjModel* probe_m, mjData* probe_d) {
  const mjData* src = plant.data();
  for (int i = 0; i < probe_m->nq; ++i) probe_d->qpos[i] = src->qpos[i];
  for (int i = 0; i < probe_m->nv; ++i) probe_d->qvel[i] = src->qvel[i];
  mj_forward(probe_m, probe_d);
  const Vehicle6dofParams& P = plant.params();
  const Pose6 p = plant.pose();
  Vector6 nu;
  nu << p.u, p.v, p.w, p.p, p.q, p.r;
  const double added = 0.5 * nu.dot(plant.hydrodynamics().wetted_added_mass(plant.time(), p) * nu);
  const Eigen::Matrix3d R = body_to_earth(p);
  const double rho_g = P.base.water_density * P.base.gravity;
  double buoyancy = 0;
  for (std::size_t i = 0; i < P.base.strip_x.size(); ++i) {
    const double r = 0.5 * P.base.strip_diameter[i];
    const double h = p.depth + R.row(2).dot(Eigen::Vector3d(P.base.strip_x[i], 0, P.base.axis_z));
    const double wet =
        integral([r](double z) { return submerged_circle(r, z).area; }, -r, std::min(h, r));
    buoyancy += rho_g * P.base.strip_length[i] * (wet + M_PI * r * r * std::max(0.0, h - r));
  }
  const double L = P.base.mast_base_z - P.base.mast_top_z;
  const double base = p.depth + R.row(2).dot(Eigen::Vector3d(P.base.mast_x, 0, P.base.mast_base_z));
  const double up = R(2, 2);
  const double rise = L * up;
  const double top = std::min(base, rise + 0.1);
  buoyancy +=
      rho_g * P.base.mast_section_area *
      (integral([&](double z) { return submerged_strut(L, z, up, 0.02).length; }, -0.1, top) +
       L * std::max(0.0, base - top));
  double springs = 0;
  for (int s : {P.base.fins[0].servo, P.base.fins[1].servo, P.rudder.servo}) {
    const int j = probe_m->actuator_trnid[2 * s];
    const double e = src->qpos[probe_m->jnt_qposadr[j]] - src->ctrl[s];
    springs += 0.5 * probe_m->actuator_gainprm[s * mjNGAIN] * e * e;
  }
  return probe_d->energy[0] + probe_d->energy[1] + added + buoyancy + springs;
}

std::vector<double> energy_trace(const std::string& model, double timestep, const Pose6& s) {
  MujocoPlantConfig c;
  c.model_path = model;
  c.speed = 0.0;
  c.step.timestep = timestep;
  MujocoPlant6dof plant(c);
  plant.set_heading_hold(false);
  plant.set_pose(s);
  ModelPtr probe_m(mj_copyModel(nullptr, plant.model()));
  probe_m->opt.enableflags |= mjENBL_ENERGY;
  DataPtr probe_d(mj_makeData(probe_m.get()));
  std::vector<double> e{energy(plant, probe_m.get(), probe_d.get())};
  for (int k = 0; k < 160; ++k) {
    if (!plant.advance(Vector2::Zero(), 0.05)) return {};
    e.push_back(energy(plant, probe_m.get(), probe_d.get()));
  }
  return e;
}

class SixDofEnergy : public ::testing::TestWithParam<int> {};

TEST_P(SixDofEnergy, CalmWaterEnergyNeverRisesBeyondTheIntegrationError) {
  const std::string model = thruster_off_model();
  ASSERT_FALSE(model.empty());
  Pose6 s;
  s.depth = 8.0;
  if (GetParam() == 0) {  // coasting, rolling and yawing
    s.u = 1.5;
    s.p = 0.3;
    s.r = 0.1;
    s.roll = 0.2;
  } else if (GetParam() == 2) {  // dropped rolled from 1 m above the surface
    s.depth = -1.0;
    s.roll = 0.2;
    s.yaw = 0.5;
  } else if (GetParam() == 3) {  // half wet, rising, rolling and sideslipping through it
    s.depth = 0.2;
    s.u = 0.5;
    s.v = 0.2;
    s.w = -0.4;
    s.p = 0.1;
    s.q = 0.03;
    s.roll = 0.1;
  } else {  // sideslipping, heaving, pitching at an attitude
    s.u = 1.0;
    s.v = 0.4;
    s.w = -0.3;
    s.q = 0.05;
    s.yaw = 0.7;
    s.pitch = 0.1;
    s.roll = -0.3;
  }
  const std::vector<double> e = energy_trace(model, 0.001, s);
  const std::vector<double> e_half = energy_trace(model, 0.0005, s);
  ASSERT_EQ(e.size(), 161u);
  ASSERT_EQ(e_half.size(), e.size());
  double error = 0, rise = 0, low = e[0];
  for (std::size_t k = 0; k < e.size(); ++k) {
    error = std::max(error, std::abs(e[k] - e_half[k]));
    low = std::min(low, e[k]);
    rise = std::max(rise, e[k] - low);
  }
  EXPECT_LE(rise, error) << "energy from " << e.front() << " to " << e.back() << " J";
  EXPECT_LT(e.back(), e.front() - 10.0 * error);  // drag takes energy out
}

INSTANTIATE_TEST_SUITE_P(Calm, SixDofEnergy, ::testing::Values(0, 1, 2, 3));

// The MJCF with every dissipative or lifting term switched off (drag,
// hull lift, fins, rudder, roll damping, hinge damping, thrust): what
// remains (rigid body, added mass, gravity, buoyancy, servo springs) is
// conservative, so the energy may change only by the integrator's error.
std::string conservative_model() {
  std::ifstream in(kModel);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::pair<std::string, std::string> edits[] = {
      {"name=\"hull_cross_flow_cd\" data=\"0.65\"", "name=\"hull_cross_flow_cd\" data=\"0\""},
      {"name=\"hull_axial_cd\" data=\"0.2\"", "name=\"hull_axial_cd\" data=\"0\""},
      {"data=\"-0.0403446 -0.0132464 -0.023005 -0.0021707\"", "data=\"0 0 0 0\""},
      {"name=\"mast_axial_cd\" data=\"0.05\"", "name=\"mast_axial_cd\" data=\"0\""},
      {"name=\"fin_area\" data=\"0.232979 0.136531\"", "name=\"fin_area\" data=\"0 0\""},
      {"name=\"roll_damping\" data=\"100\"", "name=\"roll_damping\" data=\"0\""},
      {"name=\"mast_side_cd\" data=\"1.0\"", "name=\"mast_side_cd\" data=\"0\""},
      {"name=\"rudder_area\" data=\"0.136531\"", "name=\"rudder_area\" data=\"0\""},
      {"name=\"thruster_gains\" data=\"3000 1000\"", "name=\"thruster_gains\" data=\"0 0\""}};
  for (const auto& [from, to] : edits) {
    const auto at = xml.find(from);
    if (at == std::string::npos) return "";
    xml.replace(at, from.size(), to);
  }
  for (std::size_t at; (at = xml.find("damping=\"19\"")) != std::string::npos;) {
    xml.replace(at, 12, "damping=\"0\"");
  }
  const auto path = std::filesystem::temp_directory_path() / "auvdive_6dof_conservative.xml";
  std::ofstream(path) << xml;
  return path.string();
}

TEST(SixDof, ConservativeHullKeepsItsEnergyToFirstOrderInTheStep) {
  // Sideslipping, heaving, rolling, pitching and yawing at an attitude,
  // deep: the added mass's inertia and velocity terms must do no work, so
  // the largest energy change over 4 s halves with the step (semi-implicit
  // Euler, first order); a term that works would not shrink.
  const std::string model = conservative_model();
  ASSERT_FALSE(model.empty());
  Pose6 s;
  s.depth = 8.0;
  s.u = 1.0;
  s.v = 0.4;
  s.w = -0.3;
  s.p = 0.3;
  s.q = 0.05;
  s.r = 0.1;
  s.yaw = 0.7;
  s.pitch = 0.1;
  s.roll = -0.3;
  auto drift = [&](double dt) {
    MujocoPlantConfig c;
    c.model_path = model;
    c.speed = 0.0;
    c.step.timestep = dt;
    MujocoPlant6dof plant(c);
    plant.set_heading_hold(false);
    plant.set_pose(s);
    ModelPtr probe_m(mj_copyModel(nullptr, plant.model()));
    probe_m->opt.enableflags |= mjENBL_ENERGY;
    DataPtr probe_d(mj_makeData(probe_m.get()));
    const double e0 = energy(plant, probe_m.get(), probe_d.get());
    double worst = 0;
    for (int k = 0; k < 80; ++k) {
      EXPECT_TRUE(plant.advance(Vector2::Zero(), 0.05)) << plant.failure();
      worst = std::max(worst, std::abs(energy(plant, probe_m.get(), probe_d.get()) - e0));
    }
    return std::pair(worst, e0);
  };
  const auto [d1, e0] = drift(0.001);
  const auto [d2, e0_half] = drift(0.0005);
  EXPECT_LT(d2, 0.7 * d1) << "energy change " << d1 << " J at 1 ms, " << d2 << " J at 0.5 ms";
  EXPECT_LT(d1, 1e-3 * e0) << "of " << e0 << " J";
}

TEST(SixDof, VerticalPlaneIdentifiesWithinFivePercentOfThePaper) {
  IdentifyOptions opt;
  opt.model_path = kModel;
  const IdentifiedModel id = identify_dive_model(opt);
  const Matrix4 Ac = continuous_A(paper_model());
  const Matrix42 Bc = continuous_B(paper_model());
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (std::abs(Ac(i, j)) >= 0.05) {
        EXPECT_NEAR(id.Ac(i, j), Ac(i, j), 0.05 * std::abs(Ac(i, j))) << i << "," << j;
      }
    }
    for (int j = 0; j < 2; ++j) {
      if (std::abs(Bc(i, j)) >= 0.05) {
        EXPECT_NEAR(id.Bc(i, j), Bc(i, j), 0.05 * std::abs(Bc(i, j))) << i << "," << j;
      }
    }
  }
  EXPECT_LT(id.drift.cwiseAbs().maxCoeff(), 1e-4);
}

TEST(SixDof, LateralIdentificationFindsTheRudderYawAuthority) {
  // r' from the rudder: N_delta / I_z', N_delta = x_r (-1/2 rho U^2 S CL_alpha)
  // (x_r < 0: positive rudder turns the nose to starboard).
  IdentifyOptions opt;
  opt.model_path = kModel;
  const IdentifiedLateral lat = identify_lateral_model(opt);
  MujocoPlant6dof plant(config());
  plant.reset(Vector4(0, 0, opt.depth, 0));
  const mjModel* m = plant.model();
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m, M.data(), plant.data()->qM);
  const double Iz = M[3 * m->nv + 3];  // the yaw hinge's rigid and added inertia
  const FinParams& f = plant.params().rudder;
  const double N_delta = -f.x * 0.5 * plant.params().base.water_density * opt.speed * opt.speed *
                         f.area * f.lift_slope;
  EXPECT_GT(N_delta, 0.0);
  EXPECT_NEAR(lat.Bc[2], N_delta / Iz, 0.03 * N_delta / Iz);
  // Roll: a restoring stiffness, a yaw rate that is damped.
  EXPECT_LT(lat.Ac(1, 3), 0.0);
  EXPECT_LT(lat.Ac(2, 2), 0.0);
  EXPECT_LT(lat.fit_residual_rms, 1e-4);
  EXPECT_THROW(identify_lateral_model(IdentifyOptions{
                   .model_path = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml"}),
               std::invalid_argument);
}

TEST(SixDof, HeadingHoldBringsTheVehicleBackToItsCourse) {
  MujocoPlant6dof plant(config());
  plant.reset(Vector4(0, 0, 3.5, 0));
  Pose6 p = plant.pose();
  p.yaw = 10.0 * kDeg;
  plant.set_pose(p);
  double max_rudder = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1)) << plant.failure();
    max_rudder = std::max(max_rudder, std::abs(plant.rudder()));
  }
  EXPECT_LT(std::abs(plant.pose().yaw), 0.5 * kDeg);
  EXPECT_GT(max_rudder, 2.0 * kDeg);          // it steered
  EXPECT_LE(max_rudder, 30.0 * kDeg + 1e-3);  // within the rudder's limit
  EXPECT_NEAR(wrapped_heading_error(3.0 * M_PI / 2, 0.0), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapped_heading_error(-M_PI, 0.0), M_PI, 1e-12);
}

}  // namespace
}  // namespace auvdive::physics
