#include "src/render/render_model.h"

#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace auvdive::render {
namespace {

constexpr const char* kSeaName = "auvdive_render_sea";

// Loads an MJCF file, or throws with MuJoCo's message.
mjModel* load_or_throw(const std::string& path, const mjVFS* vfs, const std::string& shown_path) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), vfs, error, sizeof(error));
  if (!m) throw std::runtime_error(shown_path + ": MuJoCo could not load the model: " + error);
  return m;
}

bool has_skybox(const mjModel* m) {
  for (int i = 0; i < m->ntex; ++i) {
    if (m->tex_type[i] == mjTEXTURE_SKYBOX) return true;
  }
  return false;
}

// The wrapper: includes the vehicle, adds the sea heightfield (no
// contacts, no mass), a water-coloured sky gradient and a sun.
std::string wrapper_xml(const std::string& vehicle_file, const SeaPatchSpec& sea, bool add_sky,
                        SkyStyle sky) {
  std::ostringstream x;
  x << "<mujoco model=\"auvdive_render\">\n"
    << "  <include file=\"" << vehicle_file << "\"/>\n"
    << "  <asset>\n"
    << "    <hfield name=\"" << kSeaName << "\" nrow=\"" << sea.rows << "\" ncol=\"" << sea.columns
    << "\" size=\"" << sea.half_length << " " << sea.half_width << " " << 2.0 * sea.max_elevation
    << " " << sea.base << "\"/>\n";
  if (add_sky) {
    const char* colours = sky == SkyStyle::kLight
                              ? " rgb1=\"0.78 0.88 0.97\" rgb2=\"0.60 0.76 0.90\""
                              : " rgb1=\"0.35 0.62 0.78\" rgb2=\"0.01 0.06 0.13\"";
    x << "    <texture name=\"auvdive_render_sky\" type=\"skybox\" builtin=\"gradient\"" << colours
      << " width=\"256\" height=\"256\"/>\n";
  }
  x << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light name=\"auvdive_render_sun\" directional=\"true\" pos=\"0 0 50\" dir=\"0.3 0.2 "
       "-1\""
    << " diffuse=\"0.55 0.6 0.6\" specular=\"0.2 0.2 0.2\" castshadow=\"false\"/>\n"
    << "    <geom name=\"" << kSeaName << "\" type=\"hfield\" hfield=\"" << kSeaName << "\""
    << " contype=\"0\" conaffinity=\"0\" group=\"0\" rgba=\"0.55 0.75 0.85 0.75\"/>\n"
    << "  </worldbody>\n"
    << "</mujoco>\n";
  return x.str();
}

std::string body_names(const mjModel* m) {
  std::string out;
  for (int b = 1; b < m->nbody; ++b) {
    if (!out.empty()) out += ", ";
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    if (n) {
      out += n;
    } else {
      out += '#';
      out += std::to_string(b);
    }
  }
  return out.empty() ? "none" : out;
}

// The first hinge joint whose name contains `word`, or -1.
int find_hinge(const mjModel* m, const char* word) {
  for (int j = 0; j < m->njnt; ++j) {
    const char* n = mj_id2name(m, mjOBJ_JOINT, j);
    if (n && m->jnt_type[j] == mjJNT_HINGE && std::strstr(n, word)) return j;
  }
  return -1;
}

}  // namespace

VehicleParts find_vehicle_parts(const mjModel* m, const std::string& model_path) {
  VehicleParts p;
  p.hull_body = mj_name2id(m, mjOBJ_BODY, "hull");
  for (int b = 1; p.hull_body < 0 && b < m->nbody; ++b) {
    const char* n = mj_id2name(m, mjOBJ_BODY, b);
    if (n && std::strstr(n, "hull")) p.hull_body = b;
  }
  if (p.hull_body < 0) {
    throw std::runtime_error(model_path +
                             ": no hull body (expected a body named 'hull' or containing 'hull'; "
                             "bodies: " +
                             body_names(m) + ")");
  }
  p.bow_joint = find_hinge(m, "bow");
  p.stern_joint = find_hinge(m, "stern");
  return p;
}

RenderModel::RenderModel(const std::string& mjcf_path, const SeaPatchSpec& sea, int width,
                         int height, SkyStyle sky)
    : path_(mjcf_path), sea_(sea) {
  if (sea.columns < 2 || sea.rows < 2 || !(sea.half_length > 0) || !(sea.half_width > 0) ||
      !(sea.max_elevation > 0) || !(sea.base > 0)) {
    throw std::invalid_argument("render: bad sea patch (needs >= 2 x 2 points and positive sizes)");
  }
  namespace fs = std::filesystem;
  if (!fs::exists(mjcf_path)) throw std::runtime_error(mjcf_path + ": no such model file");

  // the vehicle alone first: its own errors, and whether it has a sky
  mjModel* vehicle = load_or_throw(mjcf_path, nullptr, mjcf_path);
  const bool add_sky = !has_skybox(vehicle);
  try {
    find_vehicle_parts(vehicle, mjcf_path);
  } catch (...) {
    mj_deleteModel(vehicle);
    throw;
  }
  mj_deleteModel(vehicle);

  // the wrapper, as a virtual file beside the vehicle file (MuJoCo
  // resolves the include against the wrapper's directory)
  const fs::path vehicle_path(mjcf_path);
  const std::string xml = wrapper_xml(vehicle_path.filename().string(), sea, add_sky, sky);
  const std::string wrapper_name = "auvdive_render_wrapper.xml";
  const fs::path dir = vehicle_path.parent_path();
  const std::string wrapper_path =
      (dir.empty() ? fs::path(wrapper_name) : dir / wrapper_name).string();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, wrapper_name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("render: could not create the model wrapper in MuJoCo's VFS");
  }
  const int file = mj_findFileVFS(&vfs, wrapper_name.c_str());
  std::memcpy(vfs.filedata[file], xml.data(), xml.size());
  try {
    model_ = load_or_throw(wrapper_path, &vfs, mjcf_path);
  } catch (...) {
    mj_deleteVFS(&vfs);
    throw;
  }
  mj_deleteVFS(&vfs);

  // offscreen buffer of the frame size; no multisampling (software GL)
  model_->vis.global.offwidth = width;
  model_->vis.global.offheight = height;
  model_->vis.quality.offsamples = 0;
  // a brighter head light than MuJoCo's default: the sun is dim under water
  for (int i = 0; i < 3; ++i) {
    model_->vis.headlight.ambient[i] = 0.3f;
    model_->vis.headlight.diffuse[i] = 0.6f;
  }

  data_ = mj_makeData(model_);
  parts_ = find_vehicle_parts(model_, mjcf_path);
  sea_geom_ = mj_name2id(model_, mjOBJ_GEOM, kSeaName);
  sea_hfield_ = mj_name2id(model_, mjOBJ_HFIELD, kSeaName);
  mj_kinematics(model_, data_);
}

RenderModel::~RenderModel() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void RenderModel::set_qpos(const double* qpos) {
  mju_copy(data_->qpos, qpos, model_->nq);
  mj_kinematics(model_, data_);
}

}  // namespace auvdive::render
