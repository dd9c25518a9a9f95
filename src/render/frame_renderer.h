// Draws one frame of a run headless: the vehicle in a given qpos, the sea
// surface at that time, the reference-depth marker, an underwater look
// (fog and colour) and the HUD, with MuJoCo's renderer on an OSMesa
// context, and reads the pixels back.
//
// The profile view (the default) is a cross-section: the camera looks
// from starboard, level, at a fixed height that frames the surface and
// the vehicle's whole depth range over the run (FrameStyle::profile_top,
// profile_bottom); behind the vehicle the water is a wall whose top edge
// is the wave profile, with a white line on the profile along the
// vehicle's track, depth lines every metre and the reference depth in
// orange in the vehicle's plane, so the depth reads against the waves
// above it; above the line is a light sky. Two insets bottom left show the
// bow and stern elevators close up from the side.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "src/ocean/wave_field.h"
#include "src/render/hud.h"
#include "src/render/offscreen_context.h"
#include "src/render/png_writer.h"
#include "src/render/render_model.h"
#include "src/render/sea_surface.h"

namespace auvdive {
enum class RenderCamera;  // src/sim/scenario.h
}

namespace auvdive::render {

// Where the camera that follows the vehicle looks from.
enum class CameraView {
  kProfile,  // cross-section from starboard: the surface and the vehicle's depth range
  kSide,     // from starboard at the vehicle's depth, the course to the right
  kChase,    // from behind and a little above
  kBelow,    // from below, looking up at the hull and the surface
  kAbove,    // from above the surface, through it
};

// Parses "profile", "side", "chase", "below", "above"; false on anything else.
bool parse_camera_view(const std::string& name, CameraView* out);

// The camera of a render: the --camera option's name when given, else the
// scenario's render.camera. Throws std::invalid_argument starting with
// `who` for a name that is no camera.
CameraView choose_camera(const std::string& option, RenderCamera scenario, const std::string& who);

struct FrameStyle {
  int width = 1280;
  int height = 720;
  CameraView camera = CameraView::kProfile;
  // profile view: the world heights (z up, mean surface 0) the frame
  // spans vertically [m] (profile_framing)
  double profile_top = 2.0;
  double profile_bottom = -5.5;
  bool fin_insets = true;  // profile view: close-ups of the elevators
};

// The profile view's vertical extent for a run whose hull centre goes as
// deep as hull_z_min [m, z up] with references as deep as depth_ref_max
// [m, down +] in a sea of |eta| <= max_elevation: room for the crests and
// the HUD above, for the hull and fins below.
void profile_framing(double hull_z_min, double depth_ref_max, double max_elevation,
                     FrameStyle* style);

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
  // The same with OpenGL's row order, bottom row first (no copy; for
  // ffmpeg, which flips it).
  void read_rgb_bottom_up(unsigned char* out);

  // Draws `image` (bottom-up RGB, at most the frame's size) at the frame's
  // bottom left with each text at the top left of its rectangle (pixels
  // from the bottom left) in the HUD's font, and returns that region read
  // back (bottom-up). For contact sheets; the next frame is drawn anew.
  RgbImage overlay_text(const RgbImage& image,
                        const std::vector<std::pair<mjrRect, std::string>>& texts);

  // The pixel (column from the left, row from the top, fractional) where
  // world point p appears in the last frame's main view; false when it is
  // behind the camera.
  bool project(const double p[3], double* column, double* row) const;

  // The y of the plane (world) where the profile view draws the surface
  // line and the depth lines in the last frame.
  double profile_plane_y() const { return profile_plane_y_; }

  int width() const { return style_.width; }
  int height() const { return style_.height; }
  const RenderModel& model() const { return *model_; }
  const SeaSurface& sea() const { return *sea_; }
  // The camera of the last frame (MuJoCo's free camera).
  const mjvCamera& camera() const { return cam_; }
  // Wall time spent so far refilling the sea and updating the scene [s].
  double sea_seconds() const { return sea_seconds_; }

 private:
  void place_camera();
  void add_reference_marker(double depth_ref);
  void add_profile_lines(double t, double depth_ref);
  void draw_fin_insets();
  mjvGeom* new_geom();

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
  double profile_plane_y_ = 0.0;
  double sea_seconds_ = 0.0;
  mjvGLCamera main_camera_{};  // the main view's camera of the last frame
};

}  // namespace auvdive::render
