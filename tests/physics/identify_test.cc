// The MuJoCo vehicle, identified about straight and level flight, is the
// vehicle the paper's model describes: every continuous-time entry with
// |paper| >= 0.05 within 25 %.
#include "src/physics/identify.h"

#include <gtest/gtest.h>

#include "src/model/paper_model.h"

namespace auvdive::physics {
namespace {

const std::string kModel = std::string(AUVDIVE_SOURCE_DIR) + "/models/dolphin_mk2.xml";

TEST(Identify, DolphinMatchesThePaperWithin25Percent) {
  IdentifyOptions opt;
  opt.model_path = kModel;
  const IdentifiedModel id = identify_dive_model(opt);
  const DiveModel paper = paper_model();
  const Matrix4 Ac = continuous_A(paper);
  const Matrix42 Bc = continuous_B(paper);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (std::abs(Ac(i, j)) >= 0.05) {
        EXPECT_NEAR(id.Ac(i, j), Ac(i, j), 0.25 * std::abs(Ac(i, j)))
            << "Ac(" << i << "," << j << ")";
      } else {
        EXPECT_LT(std::abs(id.Ac(i, j)), 0.05) << "Ac(" << i << "," << j << ")";
      }
    }
    for (int j = 0; j < 2; ++j) {
      if (std::abs(Bc(i, j)) >= 0.05) {
        EXPECT_NEAR(id.Bc(i, j), Bc(i, j), 0.25 * std::abs(Bc(i, j)))
            << "Bc(" << i << "," << j << ")";
      } else {
        EXPECT_LT(std::abs(id.Bc(i, j)), 0.05) << "Bc(" << i << "," << j << ")";
      }
    }
  }
  // The kinematic rows are exact physics: z' = w - U theta, theta' = q.
  EXPECT_NEAR(id.Ac(kDepth, kPitch), -opt.speed, 0.01 * opt.speed);
  EXPECT_NEAR(id.Ac(kDepth, kHeaveVel), 1.0, 0.01);
  EXPECT_NEAR(id.Ac(kPitch, kPitchRate), 1.0, 0.01);
  // A linear model explains the small-perturbation runs.
  EXPECT_LT(id.fit_residual_rms, 1e-4);
  // The operating point is (nearly) an equilibrium: the vehicle is trimmed.
  EXPECT_LT(id.drift.cwiseAbs().maxCoeff(), 1e-4);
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
