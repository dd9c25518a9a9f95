// The vehicle's MJCF as the renderer sees it: the model as written, plus
// a sea-surface heightfield, a skybox and a sun, loaded from an in-memory
// wrapper that includes the vehicle file (so relative paths in it still
// resolve against its own directory). The physics never sees these
// additions; they have no mass and no contacts.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace auvdive::render {

// The patch of sea drawn around the vehicle: a heightfield grid, centred
// on the vehicle every frame.
struct SeaPatchSpec {
  double half_length = 60.0;  // along the course (world x) [m]
  double half_width = 35.0;   // across (world y) [m]
  int columns = 121;          // grid points along x
  int rows = 71;              // grid points along y
  // |eta| the heightfield can show [m] (clipped beyond); 0: from the waves
  // (sea_surface.h, elevation_bound)
  double max_elevation = 0.0;
  // depth of the heightfield's solid below -max_elevation [m]: thin for a
  // surface seen from above or below, deep for the profile view, where its
  // near side wall is the water and its top edge the wave profile
  double base = 0.01;
};

// The sky the renderer adds when the model has none.
enum class SkyStyle {
  kDeep,   // a dark water-coloured gradient (views under and through the surface)
  kLight,  // a light blue sky (the profile view: sky, surface line and water distinct)
};

// The hull and elevators found in the model by name.
struct VehicleParts {
  int hull_body = -1;    // the body the camera follows
  int bow_joint = -1;    // hinge of the bow elevator (-1: none in the model)
  int stern_joint = -1;  // hinge of the stern elevator (-1: none)
};

// Finds the hull body ("hull", else the first body whose name contains
// "hull") and the elevator hinges (a hinge joint whose name contains
// "bow", one whose name contains "stern"). Throws std::runtime_error
// naming the model file and listing the bodies when there is no hull.
VehicleParts find_vehicle_parts(const mjModel* m, const std::string& model_path);

class RenderModel {
 public:
  // Loads `mjcf_path` with the renderer's additions and an offscreen
  // buffer of width x height. Throws std::runtime_error with MuJoCo's
  // message when the file does not load.
  RenderModel(const std::string& mjcf_path, const SeaPatchSpec& sea, int width, int height,
              SkyStyle sky = SkyStyle::kDeep);
  ~RenderModel();
  RenderModel(const RenderModel&) = delete;
  RenderModel& operator=(const RenderModel&) = delete;

  mjModel* model() const { return model_; }
  mjData* data() const { return data_; }
  const VehicleParts& parts() const { return parts_; }
  const SeaPatchSpec& sea() const { return sea_; }
  int sea_geom() const { return sea_geom_; }
  int sea_hfield() const { return sea_hfield_; }
  const std::string& path() const { return path_; }

  // Sets qpos (nq values) and computes the kinematics (mj_kinematics).
  void set_qpos(const double* qpos);

 private:
  std::string path_;
  SeaPatchSpec sea_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  VehicleParts parts_;
  int sea_geom_ = -1;
  int sea_hfield_ = -1;
};

}  // namespace auvdive::render
