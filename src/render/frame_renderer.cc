#include "src/render/frame_renderer.h"

#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "src/sim/scenario.h"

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
    case CameraView::kProfile:  // the distance comes from the framing (place_camera)
      return {10.0, 90.0, 0.0};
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

// The profile view: the water wall behind the track, the plane of its
// lines just behind the elevators' tips, and their colours.
// The profile camera is far away with a narrow field (zoomed to the span),
// nearly orthographic: the hull, the lines' plane and the wall behind it
// share one scale (to 3 %), so the depth reads against the lines.
constexpr double kProfileDistance = 50.0;  // [m]
constexpr double kWallGap = 1.5;           // [m] from the track to the water wall
constexpr double kPlaneGap = 1.1;          // [m] from the track to the lines' plane
constexpr double kWallHalfWidth = 0.5;     // [m] of the strip of sea behind the wall's edge
constexpr float kWallRgba[4] = {0.04f, 0.24f, 0.38f, 1.0f};
constexpr float kSurfaceLineRgba[4] = {1.0f, 1.0f, 1.0f, 1.0f};
constexpr float kDepthLineRgba[4] = {0.55f, 0.75f, 0.85f, 0.6f};
constexpr float kInvisible[4] = {0.0f, 0.0f, 0.0f, 0.0f};
constexpr int kSurfaceSegments = 96;
// the insets' field of view: this tall [m] at the elevator
constexpr double kInsetField = 0.9;
constexpr double kInsetDistance = 4.0;  // [m]

// The profile view's sea patch: a narrow strip whose near wall is the water.
SeaPatchSpec profile_patch(const SeaPatchSpec& spec) {
  SeaPatchSpec p = spec;
  p.half_length = 24.0;
  p.columns = 193;  // 0.25 m apart: 27 points on the shortest wave (6.8 m at 3 rad/s)
  p.half_width = kWallHalfWidth;
  p.rows = 2;
  p.base = 40.0;
  return p;
}

// Narrows the field of view of the scene's cameras so that `span` [m] at
// `distance` [m] fills the frame's height.
void zoom_to_span(const mjModel* m, double span, double distance, mjvScene* scene) {
  const double half_fov = 0.5 * m->vis.global.fovy * M_PI / 180.0;
  const float zoom = static_cast<float>(span / (2.0 * distance * std::tan(half_fov)));
  for (mjvGLCamera& gc : scene->camera) {
    gc.frustum_bottom *= zoom;
    gc.frustum_top *= zoom;
    gc.frustum_center *= zoom;
  }
}

int font_scale_for(int height) {
  if (height < 300) return mjFONTSCALE_50;
  if (height < 600) return mjFONTSCALE_100;
  if (height < 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

}  // namespace

bool parse_camera_view(const std::string& name, CameraView* out) {
  if (name == "profile")
    *out = CameraView::kProfile;
  else if (name == "side")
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

CameraView choose_camera(const std::string& option, RenderCamera scenario, const std::string& who) {
  const std::string name = option.empty() ? choice_name("render.camera", scenario) : option;
  CameraView view;
  if (!parse_camera_view(name, &view)) {
    throw std::invalid_argument(who + ": unknown camera '" + name +
                                "' (expected profile, side, chase, below or above)");
  }
  return view;
}

void profile_framing(double hull_z_min, double depth_ref_max, double max_elevation,
                     FrameStyle* style) {
  const double bottom = std::min(hull_z_min, -depth_ref_max) - 1.4;
  // the HUD's text takes about a fifth of the frame's height at the top
  const double top = std::max(max_elevation, 0.05) + 0.3 * (std::max(max_elevation, 0.05) - bottom);
  style->profile_top = top;
  style->profile_bottom = bottom;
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
  const bool profile = style.camera == CameraView::kProfile;
  SeaPatchSpec sea_patch = profile ? profile_patch(patch) : patch;
  if (!(sea_patch.max_elevation > 0)) sea_patch.max_elevation = elevation_bound(*waves);
  if (profile && !(style.profile_top > style.profile_bottom)) {
    throw std::invalid_argument("render: the profile view's top must be above its bottom");
  }
  gl_ = std::make_unique<OffscreenContext>(style.width, style.height);
  model_ = std::make_unique<RenderModel>(mjcf_path, sea_patch, style.width, style.height,
                                         profile ? SkyStyle::kLight : SkyStyle::kDeep);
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
  if (style_.camera == CameraView::kProfile) {
    // level, at the middle of the framed heights, far enough for the span
    // to fill the frame's height; the vehicle a little left of centre, so
    // that the HUD's panels on the right leave it free
    const double span = style_.profile_top - style_.profile_bottom;
    cam_.distance = kProfileDistance;
    const double aspect = static_cast<double>(style_.width) / style_.height;
    cam_.lookat[0] += 0.12 * span * aspect;
    cam_.lookat[2] = 0.5 * (style_.profile_top + style_.profile_bottom);
  }
}

mjvGeom* FrameRenderer::new_geom() {
  if (scene_.ngeom >= scene_.maxgeom) return nullptr;
  mjvGeom* g = scene_.geoms + scene_.ngeom++;
  return g;
}

void FrameRenderer::add_profile_lines(double t, double depth_ref) {
  const mjData* d = model_->data();
  const int hull = model_->parts().hull_body;
  const double yv = d->xpos[3 * hull + 1];
  profile_plane_y_ = yv + kPlaneGap;
  const double y = profile_plane_y_;
  // the lines span the frame's width at their plane, and a little more
  const double span = style_.profile_top - style_.profile_bottom;
  const double aspect = static_cast<double>(style_.width) / style_.height;
  const double half = 0.75 * span * aspect * (cam_.distance + kPlaneGap) / cam_.distance;
  const double x0 = cam_.lookat[0] - half, x1 = cam_.lookat[0] + half;
  const float px = static_cast<float>(std::max(1.0, style_.height / 360.0));
  const mjtNum size0[3] = {0, 0, 0};
  const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  auto line = [&](double xa, double za, double xb, double zb, const float* rgba, float width) {
    mjvGeom* g = new_geom();
    if (!g) return;
    mjv_initGeom(g, mjGEOM_LINE, size0, size0, eye, rgba);
    const mjtNum a[3] = {xa, y, za}, b[3] = {xb, y, zb};
    mjv_makeConnector(g, mjGEOM_LINE, width, a[0], a[1], a[2], b[0], b[1], b[2]);
    g->category = mjCAT_DECOR;
    g->emission = 1.0f;
  };

  // the surface along the track (the sea drawn is the sea felt there)
  double xa = x0, za = sea_->elevation(t, x0, yv);
  for (int i = 1; i <= kSurfaceSegments; ++i) {
    const double xb = x0 + (x1 - x0) * i / kSurfaceSegments;
    const double zb = sea_->elevation(t, xb, yv);
    line(xa, za, xb, zb, kSurfaceLineRgba, 2.0f * px);
    xa = xb;
    za = zb;
  }
  // depth lines every metre, labelled at the left edge
  const double x_label = cam_.lookat[0] - 0.45 * span * aspect;
  for (int m = 1; m <= static_cast<int>(-style_.profile_bottom); ++m) {
    line(x0, -m, x1, -m, kDepthLineRgba, px);
    mjvGeom* g = new_geom();
    if (!g) break;
    const mjtNum size[3] = {0.01, 0.01, 0.01};
    const mjtNum pos[3] = {x_label, y, -m + 0.12 * span / 7.0};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, eye, kInvisible);
    g->category = mjCAT_DECOR;
    std::snprintf(g->label, sizeof(g->label), "%d m", m);
  }
  // the reference depth
  line(x0, -depth_ref, x1, -depth_ref, kReferenceRgba, 3.0f * px);
}

void FrameRenderer::draw_fin_insets() {
  const mjModel* m = model_->model();
  mjData* d = model_->data();
  const VehicleParts& parts = model_->parts();
  const int joints[2] = {parts.bow_joint, parts.stern_joint};
  const char* names[2] = {"bow elevator", "stern elevator"};
  // in the sky, between the HUD's state (top left) and its labels (top right)
  const int w = style_.width * 19 / 100, h = style_.height * 21 / 100;
  const int margin = std::max(2, style_.width / 100);
  const int bottom = style_.height - h - margin;
  int left = style_.width * 26 / 100;
  for (int i = 0; i < 2; ++i) {
    if (joints[i] < 0) continue;
    const int body = m->jnt_bodyid[joints[i]];
    mjvCamera c;
    mjv_defaultCamera(&c);
    c.type = mjCAMERA_FREE;
    for (int k = 0; k < 3; ++k) c.lookat[k] = d->xpos[3 * body + k];
    c.distance = kInsetDistance;
    c.azimuth = 90.0;
    c.elevation = 0.0;
    mjv_updateCamera(m, d, &c, &scene_);
    // a narrower field than the model's: a close-up from a distance
    zoom_to_span(m, kInsetField, kInsetDistance, &scene_);
    const mjrRect frame{left - 2, bottom - 2, w + 4, h + 4};
    mjr_rectangle(frame, 0.9f, 0.9f, 0.9f, 1.0f);
    const mjrRect rect{left, bottom, w, h};
    mjr_render(rect, &scene_, &context_);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, rect, names[i], nullptr, &context_);
    left += w + margin;
  }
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

  // the sea around the vehicle at t (a calm sea only when it turns over);
  // in the profile view a strip behind the track, seen from its side
  const auto sea_start = std::chrono::steady_clock::now();
  const bool profile = style_.camera == CameraView::kProfile;
  const bool from_below = under_water_ && !profile;
  const int side = from_below ? 1 : 0;
  if (profile) {
    const int hull = model_->parts().hull_body;
    const double* xv = model_->data()->xpos + 3 * hull;
    sea_->update(t, xv[0], xv[1] + kWallGap + kWallHalfWidth, false, m, model_->sea_hfield());
  } else {
    sea_->update(t, cam_.lookat[0], cam_.lookat[1], from_below, m, model_->sea_hfield());
  }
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
      if (profile) {
        std::memcpy(g->rgba, kWallRgba, sizeof(g->rgba));
        g->emission = 0.3f;
        g->specular = 0.0f;
        continue;
      }
      std::memcpy(g->rgba, under_water_ ? kSeaFromBelow : kSeaFromAbove, sizeof(g->rgba));
      // from below the surface glows with the light it lets through
      g->emission = under_water_ ? 0.55f : 0.1f;
      g->specular = 0.6f;
      g->shininess = 0.7f;
    }
  }
  if (profile) {
    add_profile_lines(t, depth_ref);
    // zoom the model's field of view to the framed span
    zoom_to_span(m, style_.profile_top - style_.profile_bottom, cam_.distance, &scene_);
  } else {
    add_reference_marker(depth_ref);
  }
  main_camera_ = mjv_averageCamera(scene_.camera, scene_.camera + 1);
  sea_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sea_start).count();

  // water: fog under the surface; clear air above it; the profile view's
  // water is its wall
  scene_.flags[mjRND_FOG] = under_water_ && !profile ? 1 : 0;
  std::memcpy(context_.fogRGBA, kWaterFog, sizeof(kWaterFog));
  context_.fogStart = kFogStart;
  context_.fogEnd = kFogEnd;
  glFogf(GL_FOG_START, kFogStart);
  glFogf(GL_FOG_END, kFogEnd);

  // render, HUD on top
  const mjrRect viewport{0, 0, style_.width, style_.height};
  mjr_render(viewport, &scene_, &context_);
  if (profile && style_.fin_insets) draw_fin_insets();
  if (hud) hud->draw(k, viewport, &context_);
}

void FrameRenderer::read_rgb_bottom_up(unsigned char* out) {
  gl_->make_current();
  const mjrRect viewport{0, 0, style_.width, style_.height};
  mjr_readPixels(out, nullptr, viewport, &context_);
}

RgbImage FrameRenderer::overlay_text(const RgbImage& image,
                                     const std::vector<std::pair<mjrRect, std::string>>& texts) {
  if (!image.bottom_up || image.width > style_.width || image.height > style_.height ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("render: overlay_text needs a bottom-up image within the frame");
  }
  gl_->make_current();
  const mjrRect rect{0, 0, image.width, image.height};
  mjr_drawPixels(image.rgb.data(), nullptr, rect, &context_);
  for (const auto& [r, text] : texts) {
    if (!text.empty())
      mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, r, text.c_str(), nullptr, &context_);
  }
  RgbImage out;
  out.width = image.width;
  out.height = image.height;
  out.bottom_up = true;
  out.rgb.resize(image.rgb.size());
  mjr_readPixels(out.rgb.data(), nullptr, rect, &context_);
  return out;
}

bool FrameRenderer::project(const double p[3], double* column, double* row) const {
  const mjvGLCamera& c = main_camera_;
  const double v[3] = {p[0] - c.pos[0], p[1] - c.pos[1], p[2] - c.pos[2]};
  const double right[3] = {c.forward[1] * c.up[2] - c.forward[2] * c.up[1],
                           c.forward[2] * c.up[0] - c.forward[0] * c.up[2],
                           c.forward[0] * c.up[1] - c.forward[1] * c.up[0]};
  const double z = v[0] * c.forward[0] + v[1] * c.forward[1] + v[2] * c.forward[2];
  if (!(z > 0)) return false;
  const double x = v[0] * right[0] + v[1] * right[1] + v[2] * right[2];
  const double y = v[0] * c.up[0] + v[1] * c.up[1] + v[2] * c.up[2];
  // glFrustum(center -+ halfwidth, bottom, top, near): halfwidth from the aspect
  const double halfwidth = 0.5 * style_.width / style_.height * (c.frustum_top - c.frustum_bottom);
  const double xn = x * c.frustum_near / z, yn = y * c.frustum_near / z;
  *column = (xn - (c.frustum_center - halfwidth)) / (2.0 * halfwidth) * style_.width;
  *row =
      style_.height - (yn - c.frustum_bottom) / (c.frustum_top - c.frustum_bottom) * style_.height;
  return true;
}

void FrameRenderer::read_rgb(unsigned char* out) {
  read_rgb_bottom_up(bottom_up_.data());
  // OpenGL rows run bottom-up; images top-down
  const size_t row = static_cast<size_t>(style_.width) * 3;
  for (int r = 0; r < style_.height; ++r) {
    std::memcpy(out + r * row, bottom_up_.data() + (style_.height - 1 - r) * row, row);
  }
}

}  // namespace auvdive::render
