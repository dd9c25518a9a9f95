#include "src/physics/vehicle_params.h"

#include <cmath>
#include <stdexcept>

namespace auvdive::physics {

VehicleParams load_vehicle_params(const mjModel* m, const std::string& source) {
  ModelReader r(m, source);
  VehicleParams p = load_vehicle_numerics(m, source);

  // The hull's three joints, in the order the frame conversion assumes.
  const int hull = r.id(mjOBJ_BODY, "hull", "body");
  const int js = r.joint("surge", mjJNT_SLIDE), jh = r.joint("heave", mjJNT_SLIDE);
  const int jp = r.joint("pitch", mjJNT_HINGE);
  if (m->jnt_bodyid[js] != hull || m->jnt_bodyid[jh] != hull || m->jnt_bodyid[jp] != hull) {
    r.fail("joints surge, heave and pitch must belong to body \"hull\"");
  }
  if (m->jnt_qposadr[jh] != m->jnt_qposadr[js] + 1 ||
      m->jnt_qposadr[jp] != m->jnt_qposadr[js] + 2) {
    r.fail("joints of body \"hull\" must be surge, heave, pitch in that order");
  }
  auto axis_is = [&](int j, double x, double y, double z) {
    const mjtNum* a = m->jnt_axis + 3 * j;
    return std::abs(a[0] - x) < 1e-9 && std::abs(a[1] - y) < 1e-9 && std::abs(a[2] - z) < 1e-9;
  };
  if (!axis_is(js, 1, 0, 0) || !axis_is(jh, 0, 0, 1) || !axis_is(jp, 0, 1, 0)) {
    r.fail("joint axes must be surge \"1 0 0\", heave \"0 0 1\", pitch \"0 1 0\"");
  }
  const mjtNum* hq = m->body_quat + 4 * hull;
  if (std::abs(hq[0] - 1) > 1e-9 || m->body_parentid[hull] != 0) {
    r.fail("body \"hull\" must be a child of the world with no rotation");
  }
  p.qpos_surge = m->jnt_qposadr[js];
  p.qpos_heave = m->jnt_qposadr[jh];
  p.qpos_pitch = m->jnt_qposadr[jp];
  p.dof_surge = m->jnt_dofadr[js];
  p.dof_heave = m->jnt_dofadr[jh];
  p.dof_pitch = m->jnt_dofadr[jp];
  p.added_mass_surge = m->dof_armature[p.dof_surge];
  p.added_mass_heave = m->dof_armature[p.dof_heave];
  p.added_inertia_pitch = m->dof_armature[p.dof_pitch];
  return p;
}

VehicleParams load_vehicle_numerics(const mjModel* m, const std::string& source) {
  ModelReader r(m, source);
  VehicleParams p;
  p.source = source;
  p.water_density = r.positive("water_density");
  p.gravity = std::abs(m->opt.gravity[2]);
  const int hull = r.id(mjOBJ_BODY, "hull", "body");

  // Hull strips.
  p.strip_x = r.numeric("hull_strip_x");
  const int n = static_cast<int>(p.strip_x.size());
  if (n < 2) r.fail("numeric \"hull_strip_x\" needs at least 2 strips");
  p.strip_diameter = r.numeric("hull_strip_diameter", n);
  p.strip_length = r.numeric("hull_strip_length", n);
  for (int i = 0; i < n; ++i) {
    if (!(p.strip_diameter[i] > 0) || !(p.strip_length[i] > 0)) {
      r.fail("hull strip diameters and lengths must be > 0");
    }
  }
  p.axis_z = -r.scalar("hull_axis_z");  // MJCF z up -> SNAME z down
  p.cross_flow_cd = r.scalar("hull_cross_flow_cd");
  p.inertia_cm = r.scalar("hull_inertia_cm");
  p.axial_cd = r.scalar("hull_axial_cd");
  p.frontal_area = r.positive("hull_frontal_area");
  p.ref_length = r.positive("hull_reference_length");
  const std::vector<double> lin = r.numeric("hull_linear_coefficients", 4);
  p.Zw = lin[0];
  p.Zq = lin[1];
  p.Mw = lin[2];
  p.Mq = lin[3];

  // Mast.
  const std::vector<double> mast = r.numeric("mast_geometry", 3);  // x, base z, top z (up +)
  p.mast_x = mast[0];
  p.mast_base_z = -mast[1];
  p.mast_top_z = -mast[2];
  if (!(p.mast_top_z <= p.mast_base_z)) r.fail("mast_geometry: top must be above the base");
  p.mast_section_area = r.scalar("mast_section_area");
  p.mast_thickness = r.scalar("mast_thickness");
  p.mast_axial_cd = r.scalar("mast_axial_cd");

  // Elevators: positions from their bodies, coefficients from numerics.
  const std::vector<double> area = r.numeric("fin_area", 2);
  const std::vector<double> slope = r.numeric("fin_lift_slope", 2);
  const std::vector<double> ar = r.numeric("fin_aspect_ratio", 2);
  const std::vector<double> eff = r.numeric("fin_efficiency", 2);
  const std::vector<double> cd0 = r.numeric("fin_cd0", 2);
  const std::vector<double> stall = r.numeric("fin_stall_angle", 2);
  const std::vector<double> width = r.numeric("fin_stall_width", 2);
  const char* bodies[2] = {"bow_plane", "stern_plane"};
  const char* servos[2] = {"bow_servo", "stern_servo"};
  for (int f = 0; f < 2; ++f) {
    FinParams& fin = p.fins[f];
    const int b = r.id(mjOBJ_BODY, bodies[f], "body");
    if (m->body_parentid[b] != hull)
      r.fail(std::string("body \"") + bodies[f] + "\" must be a child of \"hull\"");
    fin.x = m->body_pos[3 * b + 0];
    fin.z = -m->body_pos[3 * b + 2];
    const int j = r.joint(bodies[f], mjJNT_HINGE);
    if (m->jnt_bodyid[j] != b)
      r.fail(std::string("joint \"") + bodies[f] + "\" must belong to its body");
    fin.joint_qpos = m->jnt_qposadr[j];
    fin.joint_dof = m->jnt_dofadr[j];
    fin.servo = r.id(mjOBJ_ACTUATOR, servos[f], "actuator");
    if (m->actuator_trntype[fin.servo] != mjTRN_JOINT || m->actuator_trnid[2 * fin.servo] != j) {
      r.fail(std::string("actuator \"") + servos[f] + "\" must drive joint \"" + bodies[f] + "\"");
    }
    fin.area = area[f];
    fin.lift_slope = slope[f];
    fin.aspect_ratio = ar[f];
    fin.efficiency = eff[f];
    fin.cd0 = cd0[f];
    fin.stall_angle = stall[f];
    fin.stall_width = width[f];
    if (!(fin.area >= 0) || !(fin.aspect_ratio > 0) || !(fin.efficiency > 0) ||
        !(fin.stall_angle > 0) || !(fin.stall_width > 0) ||
        fin.stall_angle + fin.stall_width >= M_PI / 2) {
      r.fail(
          "fin numerics: area >= 0, aspect ratio, efficiency, stall angle and width > 0, "
          "stall angle + width < pi/2");
    }
  }

  // Thruster.
  p.thruster = r.id(mjOBJ_ACTUATOR, "thruster", "actuator");
  if (m->actuator_trntype[p.thruster] != mjTRN_SITE)
    r.fail("actuator \"thruster\" must act on a site");
  const std::vector<double> gains = r.numeric("thruster_gains", 2);
  p.thrust_kp = gains[0];
  p.thrust_ki = gains[1];
  p.thrust_max = r.positive("thruster_max_force");
  return p;
}

void apply_perturbation(const VehiclePerturbation& pt, mjModel* m, VehicleParams* p) {
  // Mass and inertia of every body.
  for (int b = 1; b < m->nbody; ++b) {
    m->body_mass[b] *= pt.mass;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= pt.mass;
  }
  // Centre of gravity of the hull (MJCF z is up, cg_z is down +).
  const int hull = mj_name2id(m, mjOBJ_BODY, "hull");
  if (hull >= 0) {
    m->body_ipos[3 * hull + 0] += pt.cg_x;
    m->body_ipos[3 * hull + 2] -= pt.cg_z;
  }
  // Added mass: the armature and the Coriolis terms that use it.
  for (int dof : {p->dof_surge, p->dof_heave, p->dof_pitch}) {
    if (dof >= 0) m->dof_armature[dof] *= pt.added_mass;
  }
  p->added_mass_surge *= pt.added_mass;
  p->added_mass_heave *= pt.added_mass;
  p->added_inertia_pitch *= pt.added_mass;
  p->buoyancy_scale *= pt.buoyancy;
  p->drag_scale *= pt.drag;
  p->cross_flow_cd *= pt.drag;
  p->axial_cd *= pt.drag;
  p->mast_axial_cd *= pt.drag;
  p->Zw *= pt.lift;
  p->Zq *= pt.lift;
  p->Mw *= pt.lift;
  p->Mq *= pt.lift;
  for (FinParams& f : p->fins) {
    f.cd0 *= pt.drag;
    f.lift_slope *= pt.lift;
    f.area *= pt.fin_area;
  }
}

}  // namespace auvdive::physics
