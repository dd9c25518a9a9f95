// The added mass follows the wetted hull (src/physics/added_mass.h): a dry
// hull falls at g, a submerged neutral vehicle at rest stays at rest, and
// in calm water with the thruster off and no control the mechanical energy
// (rigid body, wetted added mass, gravity, buoyancy and servo springs)
// never rises by more than the integration error at half the time step.
#include "src/physics/added_mass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "src/physics/buoyancy.h"
#include "src/physics/mujoco_plant.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

MujocoPlantConfig still_config(const std::string& model = kModel, double timestep = 0.001) {
  MujocoPlantConfig c;
  c.model_path = model;
  c.speed = 0.0;  // the speed loop holds zero: no thrust at rest
  c.step.timestep = timestep;
  return c;
}

TEST(WettedAddedMass, DryHullFallsAtGravity) {
  // Released 3 m above the surface, level and at rest: nothing but gravity
  // acts until the hull's lowest strip reaches the water (CG depth -0.5 m).
  MujocoPlant plant(still_config());
  const double z0 = -3.0;
  plant.reset(Vector4(0, 0, z0, 0));
  const double g = plant.params().gravity;
  int checked = 0;
  for (int k = 1; k <= 2000; ++k) {
    ASSERT_TRUE(plant.step(Vector2::Zero())) << plant.failure();
    if (plant.hydrodynamics().last().hull_submerged_fraction > 0) break;
    // Semi-implicit Euler falls g dt^2 n (n + 1) / 2: from 0.2 s on within 0.5 %.
    if (k == 500) {
      EXPECT_EQ(plant.model()->dof_armature[plant.params().dof_heave], 0.0);
    }
    if (k % 50 != 0 || k < 200) continue;
    const double t = plant.time();
    const double fall = plant.state()[kDepth] - z0;
    EXPECT_NEAR(2.0 * fall / (t * t), g, 0.02 * g) << "t = " << t;
    EXPECT_NEAR(plant.state()[kHeaveVel], g * t, 0.02 * g * t) << "t = " << t;
    ++checked;
  }
  EXPECT_GE(checked, 8);  // about 0.7 s of free fall, checked every 50 ms from 0.2 s
}

TEST(WettedAddedMass, ArmatureIsTheWettedShareOfTheSubmergedValue) {
  ModelPtr m = load_mjcf(kModel);
  const VehicleParams p = load_vehicle_params(m.get(), kModel);
  MujocoPlant plant(still_config());
  const VehicleParams& q = plant.params();
  // Deep: the MJCF's armature.
  plant.reset(Vector4(0, 0, 3.5, 0));
  EXPECT_DOUBLE_EQ(plant.model()->dof_armature[q.dof_heave], p.added_mass_heave);
  EXPECT_DOUBLE_EQ(plant.model()->dof_armature[q.dof_pitch], p.added_inertia_pitch);
  EXPECT_DOUBLE_EQ(plant.model()->dof_armature[q.dof_surge], p.added_mass_surge);
  // Axis on the calm surface, level: every strip half wet.
  plant.reset(Vector4(0, 0, -p.axis_z, 0));
  EXPECT_NEAR(plant.model()->dof_armature[q.dof_heave], 0.5 * p.added_mass_heave,
              1e-9 * p.added_mass_heave);
  EXPECT_NEAR(plant.model()->dof_armature[q.dof_pitch], 0.5 * p.added_inertia_pitch,
              1e-9 * p.added_inertia_pitch);
}

TEST(WettedAddedMass, SubmergedNeutralVehicleAtRestStaysAtRest) {
  // Deep enough that the mast is under water too: weight and buoyancy
  // balance, the centre of gravity lies under the centre of buoyancy.
  MujocoPlant plant(still_config());
  plant.reset(Vector4(0, 0, 3.5, 0));
  const SnamePose p0 = plant.pose();
  double max_move = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(plant.advance(Vector2::Zero(), 0.1)) << plant.failure();
    const SnamePose p = plant.pose();
    max_move = std::max({max_move, std::abs(p.x - p0.x), std::abs(p.depth - p0.depth)});
  }
  EXPECT_NEAR(plant.time(), 60.0, 1e-9);
  EXPECT_LT(max_move, 1e-3);
}

// The vehicle's mechanical energy in calm water: kinetic with the wetted
// added mass (MuJoCo's own mass matrix, the armature from the circle
// segments computed here again), gravity, buoyancy as the potential
// rho g sum dx G(h) with G' = submerged area (by Simpson's rule), the
// mast's likewise, and the servos' springs.
class Energy {
 public:
  explicit Energy(const MujocoPlant& plant) : plant_(plant) {
    probe_model_->opt.enableflags |= mjENBL_ENERGY;
    probe_data_.reset(mj_makeData(probe_model_.get()));
  }

  double operator()() {
    const VehicleParams& p = plant_.params();
    const SnamePose pose = plant_.pose();
    const double c = std::cos(pose.pitch), s = std::sin(pose.pitch);
    const double rho_g = p.water_density * p.gravity;
    double v = 0, v_x2 = 0, wet_v = 0, wet_x2 = 0, buoyancy = 0;
    for (std::size_t i = 0; i < p.strip_x.size(); ++i) {
      const double r = 0.5 * p.strip_diameter[i], x = p.strip_x[i], dx = p.strip_length[i];
      const double h = pose.depth - x * s + p.axis_z * c;
      const double f = submerged_circle(r, h).fraction;
      const double vol = M_PI * r * r * dx;
      v += vol;
      v_x2 += vol * x * x;
      wet_v += f * vol;
      wet_x2 += f * vol * x * x;
      buoyancy +=
          rho_g * dx * integral([r](double z) { return submerged_circle(r, z).area; }, -r, h);
    }
    const double L = p.mast_base_z - p.mast_top_z;
    const double base = pose.depth - p.mast_x * s + p.mast_base_z * c;
    buoyancy +=
        rho_g * p.mast_section_area *
        integral([&](double z) { return submerged_strut(L, z, c, 0.02).length; }, -L - 0.1, base);
    mjModel* m = probe_model_.get();
    mjData* d = probe_data_.get();
    m->dof_armature[p.dof_surge] = p.added_mass_surge * wet_v / v;
    m->dof_armature[p.dof_heave] = p.added_mass_heave * wet_v / v;
    m->dof_armature[p.dof_pitch] = p.added_inertia_pitch * wet_x2 / v_x2;
    const mjData* src = plant_.data();
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = src->qpos[i];
    for (int i = 0; i < m->nv; ++i) d->qvel[i] = src->qvel[i];
    for (int i = 0; i < m->nu; ++i) d->ctrl[i] = src->ctrl[i];
    mj_forward(m, d);
    double springs = 0;
    for (const FinParams& f : p.fins) {
      const double e = src->qpos[f.joint_qpos] - src->ctrl[f.servo];
      springs += 0.5 * m->actuator_gainprm[f.servo * mjNGAIN] * e * e;
    }
    // MuJoCo's potential is gravity's (z up); buoyancy's grows with depth.
    return d->energy[0] + d->energy[1] + buoyancy + springs;
  }

 private:
  template <typename F>
  static double integral(F f, double a, double b) {
    if (b <= a) return 0.0;
    const int n = 400;
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i) sum += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
    return sum * h / 3.0;
  }

  const MujocoPlant& plant_;
  ModelPtr probe_model_{mj_copyModel(nullptr, plant_.model())};
  DataPtr probe_data_;
};

// The MJCF with the thruster's speed loop switched off (no thrust at all).
std::string thruster_off_model() {
  std::ifstream in(kModel);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string gains = "name=\"thruster_gains\" data=\"3000 1000\"";
  const auto at = xml.find(gains);
  if (at == std::string::npos) return "";
  xml.replace(at, gains.size(), "name=\"thruster_gains\" data=\"0 0\"");
  const auto path = std::filesystem::temp_directory_path() / "auvdive_thruster_off.xml";
  std::ofstream(path) << xml;
  return path.string();
}

struct EnergyCase {
  const char* name;
  SnamePose start;
};

class EnergyTest : public ::testing::TestWithParam<EnergyCase> {};

// Energy every 0.05 s over 8 s from the case's start.
std::vector<double> energy_trace(const std::string& model, double timestep, const SnamePose& s) {
  MujocoPlant plant(still_config(model, timestep));
  plant.reset(Vector4::Zero());
  plant.set_pose(s);
  Energy energy(plant);
  std::vector<double> e{energy()};
  for (int k = 0; k < 160; ++k) {
    if (!plant.advance(Vector2::Zero(), 0.05)) return {};
    e.push_back(energy());
  }
  return e;
}

TEST_P(EnergyTest, MechanicalEnergyNeverRisesBeyondTheIntegrationError) {
  const std::string model = thruster_off_model();
  ASSERT_FALSE(model.empty());
  const SnamePose& s = GetParam().start;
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
  EXPECT_LE(rise, error) << GetParam().name << ": energy from " << e.front() << " to " << e.back()
                         << " J";
  // Not trivially: drag takes energy out.
  EXPECT_LT(e.back(), e.front() - 10.0 * error);
}

SnamePose pose(double depth, double pitch, double u, double w, double q) {
  SnamePose p;
  p.depth = depth;
  p.pitch = pitch;
  p.u = u;
  p.w = w;
  p.q = q;
  return p;
}

INSTANTIATE_TEST_SUITE_P(Calm, EnergyTest,
                         ::testing::Values(
                             // Deep, coasting at speed and pitching.
                             EnergyCase{"coasting_deep", pose(6.0, 0.05, 1.5, 0.2, 0.05)},
                             // Dropped level from 1 m above the surface into the water.
                             EnergyCase{"water_entry", pose(-1.0, 0.0, 0.0, 0.0, 0.0)},
                             // Half wet, rising and pitching through the surface.
                             EnergyCase{"through_the_surface", pose(0.2, 0.03, 0.5, -0.4, 0.05)}),
                         [](const ::testing::TestParamInfo<EnergyCase>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace auvdive::physics
