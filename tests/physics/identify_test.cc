// The MuJoCo vehicle, identified about straight and level flight, is the
// vehicle the paper's model describes: every continuous-time entry with
// |paper| >= 0.05 within 3.5 %, the pitch damping Mq (calibrated with the
// mast's own damping included) within 1 %.
#include "src/physics/identify.h"

#include <gtest/gtest.h>

#include "src/physics/mujoco_plant.h"
#include "src/plant/paper_model.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

TEST(Identify, DolphinMatchesThePaperWithin3Point5Percent) {
  IdentifyOptions opt;
  opt.model_path = kModel;
  const IdentifiedModel id = identify_dive_model(opt);
  const DiveModel paper = paper_model();
  const Matrix4 Ac = continuous_A(paper);
  const Matrix42 Bc = continuous_B(paper);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (std::abs(Ac(i, j)) >= 0.05) {
        EXPECT_NEAR(id.Ac(i, j), Ac(i, j), 0.035 * std::abs(Ac(i, j)))
            << "Ac(" << i << "," << j << ")";
      } else {
        EXPECT_LT(std::abs(id.Ac(i, j)), 0.05) << "Ac(" << i << "," << j << ")";
      }
    }
    for (int j = 0; j < 2; ++j) {
      if (std::abs(Bc(i, j)) >= 0.05) {
        EXPECT_NEAR(id.Bc(i, j), Bc(i, j), 0.035 * std::abs(Bc(i, j)))
            << "Bc(" << i << "," << j << ")";
      } else {
        EXPECT_LT(std::abs(id.Bc(i, j)), 0.05) << "Bc(" << i << "," << j << ")";
      }
    }
  }
  // Mq: the hull's M'q, the fins and the mast's axial drag on its lever
  // (-rho Cd t l U zc^2, about -72 N m s) together give the paper's value.
  EXPECT_NEAR(id.Ac(kPitchRate, kPitchRate), Ac(kPitchRate, kPitchRate),
              0.01 * std::abs(Ac(kPitchRate, kPitchRate)));
  // The kinematic rows are exact physics: z' = w - U theta, theta' = q.
  EXPECT_NEAR(id.Ac(kDepth, kPitch), -opt.speed, 0.01 * opt.speed);
  EXPECT_NEAR(id.Ac(kDepth, kHeaveVel), 1.0, 0.01);
  EXPECT_NEAR(id.Ac(kPitch, kPitchRate), 1.0, 0.01);
  // A linear model explains the small-perturbation runs.
  EXPECT_LT(id.fit_residual_rms, 1e-4);
  // The operating point is (nearly) an equilibrium: the vehicle is trimmed.
  EXPECT_LT(id.drift.cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Identify, LoweringTheCentreOfGravityStiffensPitchByWeightTimesShift) {
  // M_theta = -W BG: moving the CG down by dz adds -W dz / I' to Ac(q, theta).
  IdentifyOptions opt;
  opt.model_path = kModel;
  const IdentifiedModel base = identify_dive_model(opt);
  opt.perturb.cg_z = 0.01;
  const IdentifiedModel low = identify_dive_model(opt);
  ModelPtr m = load_mjcf(kModel);
  const VehicleParams p = load_vehicle_params(m.get(), kModel);
  double mass = 0;
  for (int b = 1; b < m->nbody; ++b) mass += m->body_mass[b];
  // Pitch inertia about the origin, from MuJoCo's mass matrix at rest.
  DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m.get(), M.data(), d->qM);
  const double inertia = M[p.dof_pitch * m->nv + p.dof_pitch];
  const double expected = -mass * p.gravity * 0.01 / inertia;
  EXPECT_NEAR(low.Ac(kPitchRate, kPitch) - base.Ac(kPitchRate, kPitch), expected,
              0.1 * std::abs(expected));
}

TEST(Identify, RelativeErrorsSkipSmallEntries) {
  Eigen::MatrixXd paper(1, 3), ours(1, 3);
  paper << 0.5, 0.01, -2.0;
  ours << 0.6, 0.5, -1.0;
  const Eigen::MatrixXd e = relative_errors(ours, paper);
  EXPECT_NEAR(e(0, 0), 0.2, 1e-12);
  EXPECT_TRUE(std::isnan(e(0, 1)));
  EXPECT_NEAR(e(0, 2), 0.5, 1e-12);
}

}  // namespace
}  // namespace auvdive::physics
