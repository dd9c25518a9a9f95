// The paper plant stops with a status when its state leaves any physical
// meaning (pitch past the vertical, a depth far outside any bound), as the
// MuJoCo plant does on a blow-up, instead of integrating on.
#include <gtest/gtest.h>

#include <cmath>

#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"

namespace auvdive {
namespace {

TEST(PaperPlantStatus, PitchPastTheVerticalStopsThePlant) {
  PaperPlantConfig c;
  c.model = paper_model();
  PaperModelPlant p(c);
  // Steep but meaningful: steps on.
  p.reset(Vector4(0.0, 0.0, 3.0, 80.0 * M_PI / 180.0));
  EXPECT_TRUE(p.advance(Vector2::Zero(), 0.1)) << p.failure();
  // Past the vertical (either way): the step that gets there fails.
  for (const double pitch : {95.0, -95.0}) {
    p.reset(Vector4(0.0, 0.0, 3.0, pitch * M_PI / 180.0));
    EXPECT_FALSE(p.advance(Vector2::Zero(), 0.1)) << pitch;
    EXPECT_TRUE(p.state().allFinite());
    EXPECT_NE(p.failure().find("past +-90 deg"), std::string::npos) << p.failure();
    EXPECT_FALSE(p.advance(Vector2::Zero(), 0.1));  // stays stopped until reset
  }
  p.reset(Vector4::Zero());
  EXPECT_TRUE(p.failure().empty());
  EXPECT_TRUE(p.advance(Vector2::Zero(), 0.1));
}

TEST(PaperPlantStatus, ADepthFarOutsideAnyBoundStopsThePlant) {
  PaperPlantConfig c;
  c.model = paper_model();
  PaperModelPlant p(c);
  p.reset(Vector4(0.0, 0.0, 999.0, 0.0));
  EXPECT_TRUE(p.advance(Vector2::Zero(), 0.1)) << p.failure();
  p.reset(Vector4(0.0, 0.0, 1500.0, 0.0));
  EXPECT_FALSE(p.advance(Vector2::Zero(), 0.1));
  EXPECT_NE(p.failure().find("depth 1500"), std::string::npos) << p.failure();
  p.reset(Vector4(0.0, 0.0, -1500.0, 0.0));
  EXPECT_FALSE(p.advance(Vector2::Zero(), 0.1));
  EXPECT_NE(p.failure().find("depth -1500"), std::string::npos) << p.failure();
}

}  // namespace
}  // namespace auvdive
