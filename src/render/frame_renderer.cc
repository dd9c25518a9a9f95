#include "src/render/frame_renderer.h"

#include <GL/gl.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace auvdive::render {
namespace {

// The free camera around the vehicle for each view: distance [m],
// azimuth and elevation [deg] (MuJoCo: azimuth 90 looks along +y, from
// starboard; positive elevation looks up).
struct CameraPose {
  double distance, azimuth, elevation;
};

CameraPose pose_of(CameraView v) {
  switch (v) {
    case CameraView::kSide:
      return {13.0, 90.0, 4.0};
    case CameraView::kChase:
      return {11.0, 0.0, -10.0};
    case CameraView::kBelow:
      return {12.0, 70.0, 50.0};
    case CameraView::kAbove:
      return {15.0, 125.0, -32.0};
  }
  return {13.0, 90.0, 4.0};
}

// The look: water colour and visibility under the surface, the sea's
// colour seen from below (bright, the sky through it) and from above.
constexpr float kWaterFog[4] = {0.02f, 0.20f, 0.30f, 1.0f};
constexpr float kFogStart = 6.0f;  // [m]
constexpr float kFogEnd = 60.0f;   // [m]: visibility in clear coastal water
constexpr float kSeaFromBelow[4] = {0.55f, 0.80f, 0.88f, 0.80f};
constexpr float kSeaFromAbove[4] = {0.05f, 0.30f, 0.42f, 0.60f};
constexpr float kReferenceRgba[4] = {1.0f, 0.40f, 0.10f, 0.85f};

int font_scale_for(int height) {
  if (height < 300) return mjFONTSCALE_50;
  if (height < 600) return mjFONTSCALE_100;
  if (height < 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

}  // namespace

bool parse_camera_view(const std::string& name, CameraView* out) {
  if (name == "side")
    *out = CameraView::kSide;
  else if (name == "chase")
    *out = CameraView::kChase;
  else if (name == "below")
    *out = CameraView::kBelow;
  else if (name == "above")
    *out = CameraView::kAbove;
  else
    return false;
  return true;
}

const char* camera_view_name(CameraView v) {
  switch (v) {
    case CameraView::kSide:
      return "side";
    case CameraView::kChase:
      return "chase";
    case CameraView::kBelow:
      return "below";
    case CameraView::kAbove:
      return "above";
  }
  return "side";
}

FrameRenderer::FrameRenderer(const std::string& mjcf_path,
                             std::shared_ptr<const ocean::WaveField> waves, const FrameStyle& style,
                             const SeaPatchSpec& patch)
    : style_(style) {
  if (style.width < 16 || style.height < 16 || style.width > 7680 || style.height > 4320) {
    throw std::invalid_argument("render: frame size " + std::to_string(style.width) + "x" +
                                std::to_string(style.height) + " outside 16x16 .. 7680x4320");
  }
  // the GL context first: MuJoCo's renderer needs a current context
  if (!waves) throw std::invalid_argument("render: no wave field (use WaveField::calm())");
  SeaPatchSpec sea_patch = patch;
  if (!(sea_patch.max_elevation > 0)) sea_patch.max_elevation = elevation_bound(*waves);
  gl_ = std::make_unique<OffscreenContext>(style.width, style.height);
  model_ = std::make_unique<RenderModel>(mjcf_path, sea_patch, style.width, style.height);
  sea_ = std::make_unique<SeaSurface>(std::move(waves), sea_patch);

  // visualization: scene, options, camera, context on the offscreen buffer
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&cam_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model_->model(), &scene_, 1000);
  mjr_makeContext(model_->model(), &context_, font_scale_for(style.height));
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  if (context_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
    throw std::runtime_error("render: the OpenGL context has no offscreen framebuffer");
  }

  // a clean scene: no shadows or reflections (costly in software GL)
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 1;
  scene_.flags[mjRND_HAZE] = 0;
  scene_.flags[mjRND_CULL_FACE] = 1;
  cam_.type = mjCAMERA_FREE;
  bottom_up_.resize(static_cast<size_t>(style.width) * style.height * 3);
}

FrameRenderer::~FrameRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void FrameRenderer::place_camera() {
  const mjData* d = model_->data();
  const int hull = model_->parts().hull_body;
  const CameraPose pose = pose_of(style_.camera);
  for (int i = 0; i < 3; ++i) cam_.lookat[i] = d->xpos[3 * hull + i];
  cam_.distance = pose.distance;
  cam_.azimuth = pose.azimuth;
  cam_.elevation = pose.elevation;
}

void FrameRenderer::add_reference_marker(double depth_ref) {
  if (scene_.ngeom >= scene_.maxgeom) return;
  // a thin bar along the course at the reference depth, beside the hull
  const mjData* d = model_->data();
  const int hull = model_->parts().hull_body;
  mjvGeom* g = scene_.geoms + scene_.ngeom++;
  const mjtNum size[3] = {model_->sea().half_length, 0.05, 0.05};
  const mjtNum pos[3] = {d->xpos[3 * hull], d->xpos[3 * hull + 1], -depth_ref};
  const mjtNum mat[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  mjv_initGeom(g, mjGEOM_BOX, size, pos, mat, kReferenceRgba);
  g->category = mjCAT_DECOR;
  g->emission = 0.6f;
}

void FrameRenderer::draw(double t, const double* qpos, double depth_ref, Hud* hud, int k) {
  gl_->make_current();
  mjModel* m = model_->model();
  model_->set_qpos(qpos);
  place_camera();

  // is the camera under the sea surface?
  const double az = cam_.azimuth * M_PI / 180.0, el = cam_.elevation * M_PI / 180.0;
  double head[3];
  const double forward[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                             std::sin(el)};
  for (int i = 0; i < 3; ++i) head[i] = cam_.lookat[i] - cam_.distance * forward[i];
  under_water_ = head[2] < sea_->elevation(t, head[0], head[1]);

  // the sea around the vehicle at t (a calm sea only when it turns over)
  const int side = under_water_ ? 1 : 0;
  sea_->update(t, cam_.lookat[0], cam_.lookat[1], under_water_, m, model_->sea_hfield());
  if (!sea_->waves().is_calm() || side != uploaded_side_) {
    mjr_uploadHField(m, &context_, model_->sea_hfield());
    uploaded_side_ = side;
  }

  // the scene, with the sea geom moved onto the patch and turned over
  // for a view from below
  mjv_updateScene(m, model_->data(), &option_, nullptr, &cam_, mjCAT_ALL, &scene_);
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom* g = scene_.geoms + i;
    if (g->objtype == mjOBJ_GEOM && g->objid == model_->sea_geom()) {
      std::memcpy(g->pos, sea_->pos(), sizeof(g->pos));
      std::memcpy(g->mat, sea_->mat(), sizeof(g->mat));
      std::memcpy(g->rgba, under_water_ ? kSeaFromBelow : kSeaFromAbove, sizeof(g->rgba));
      // from below the surface glows with the light it lets through
      g->emission = under_water_ ? 0.55f : 0.1f;
      g->specular = 0.6f;
      g->shininess = 0.7f;
    }
  }
  add_reference_marker(depth_ref);

  // water: fog under the surface; clear air above it
  scene_.flags[mjRND_FOG] = under_water_ ? 1 : 0;
  std::memcpy(context_.fogRGBA, kWaterFog, sizeof(kWaterFog));
  context_.fogStart = kFogStart;
  context_.fogEnd = kFogEnd;
  glFogf(GL_FOG_START, kFogStart);
  glFogf(GL_FOG_END, kFogEnd);

  // render, HUD on top
  const mjrRect viewport{0, 0, style_.width, style_.height};
  mjr_render(viewport, &scene_, &context_);
  if (hud) hud->draw(k, viewport, &context_);
}

void FrameRenderer::read_rgb(unsigned char* out) {
  const mjrRect viewport{0, 0, style_.width, style_.height};
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  // OpenGL rows run bottom-up; images top-down
  const size_t row = static_cast<size_t>(style_.width) * 3;
  for (int r = 0; r < style_.height; ++r) {
    std::memcpy(out + r * row, bottom_up_.data() + (style_.height - 1 - r) * row, row);
  }
}

}  // namespace auvdive::render
