// Draws one frame of a run headless: the vehicle in a given qpos, the sea
// surface at that time, the reference-depth marker, an underwater look
// (fog and colour) and the HUD, with MuJoCo's renderer on an OSMesa
// context, and reads the pixels back.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "src/ocean/wave_field.h"
#include "src/render/hud.h"
#include "src/render/offscreen_context.h"
#include "src/render/render_model.h"
#include "src/render/sea_surface.h"

namespace auvdive::render {

// Where the camera that follows the vehicle looks from.
enum class CameraView {
  kSide,   // from starboard at the vehicle's depth, the course to the right
  kChase,  // from behind and a little above
  kBelow,  // from below, looking up at the hull and the surface
  kAbove,  // from above the surface, through it
};

// Parses "side", "chase", "below", "above"; false on anything else.
bool parse_camera_view(const std::string& name, CameraView* out);
const char* camera_view_name(CameraView v);

struct FrameStyle {
  int width = 1280;
  int height = 720;
  CameraView camera = CameraView::kSide;
};

class FrameRenderer {
 public:
  // Creates the offscreen context and loads the model with the sea
  // surface. Throws std::runtime_error (model, context) or
  // std::invalid_argument (sizes).
  FrameRenderer(const std::string& mjcf_path, std::shared_ptr<const ocean::WaveField> waves,
                const FrameStyle& style, const SeaPatchSpec& patch = {});
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Draws the vehicle at qpos (model nq values) and time t, the marker at
  // depth_ref [m, down +], and frame k of the HUD if hud is not null.
  void draw(double t, const double* qpos, double depth_ref, Hud* hud = nullptr, int k = 0);

  // Reads the last frame as top-down RGB (width * height * 3 bytes).
  void read_rgb(unsigned char* out);

  int width() const { return style_.width; }
  int height() const { return style_.height; }
  const RenderModel& model() const { return *model_; }
  const SeaSurface& sea() const { return *sea_; }
  // Whether the camera of the last frame was under the sea surface.
  bool camera_under_water() const { return under_water_; }
  // The camera of the last frame (MuJoCo's free camera).
  const mjvCamera& camera() const { return cam_; }
  const char* gl_renderer() const { return gl_->renderer_name(); }

 private:
  void place_camera();
  void add_reference_marker(double depth_ref);

  FrameStyle style_;
  std::unique_ptr<OffscreenContext> gl_;
  std::unique_ptr<RenderModel> model_;
  std::unique_ptr<SeaSurface> sea_;
  mjvScene scene_;
  mjrContext context_;
  mjvOption option_;
  mjvCamera cam_;
  bool under_water_ = true;
  int uploaded_side_ = -1;  // orientation of the heightfield last uploaded (calm sea)
  std::vector<unsigned char> bottom_up_;
};

}  // namespace auvdive::render
