#include "src/physics/hydrodynamics_6dof.h"

#include <algorithm>
#include <cmath>

#include "src/ocean/morison.h"
#include "src/physics/buoyancy.h"
#include "src/physics/fin_lift.h"

namespace auvdive::physics {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kMastSmoothing = 0.02;  // [m], as the vertical model
constexpr double kFinWetBand = 0.3;      // [m]

// Euler angle rates [phi, theta, psi] from the body angular velocity.
Vector3d euler_rates(const Pose6& p) {
  const double sf = std::sin(p.roll), cf = std::cos(p.roll);
  const double ct = std::cos(p.pitch), tt = std::tan(p.pitch);
  return {p.p + (p.q * sf + p.r * cf) * tt, p.q * cf - p.r * sf, (p.q * sf + p.r * cf) / ct};
}

Pose6 predict(const Pose6& p, double dt) {
  Pose6 n = p;
  const Vector3d v = body_to_earth(p) * Vector3d(p.u, p.v, p.w);
  const Vector3d e = euler_rates(p);
  n.x += v[0] * dt;
  n.y += v[1] * dt;
  n.depth += v[2] * dt;
  n.roll += e[0] * dt;
  n.pitch += e[1] * dt;
  n.yaw += e[2] * dt;
  return n;
}

Vector3d fluid_velocity(const ocean::PointKinematics& k) {
  return {k.u, k.v, k.w};
}
Vector3d fluid_acceleration(const ocean::PointKinematics& k) {
  return {k.du, k.dv, k.dw};
}

ocean::PointKinematics blend(const ocean::PointKinematics& a, const ocean::PointKinematics& b,
                             double s) {
  ocean::PointKinematics k;
  k.eta = a.eta + s * (b.eta - a.eta);
  k.u = a.u + s * (b.u - a.u);
  k.v = a.v + s * (b.v - a.v);
  k.w = a.w + s * (b.w - a.w);
  k.du = a.du + s * (b.du - a.du);
  k.dv = a.dv + s * (b.dv - a.dv);
  k.dw = a.dw + s * (b.dw - a.dw);
  return k;
}

}  // namespace

SnamePose Pose6::vertical() const {
  SnamePose s;
  s.x = x;
  s.depth = depth;
  s.pitch = pitch;
  s.u = u;
  s.w = w;
  s.q = q;
  return s;
}

Pose6 Pose6::from_vertical(const SnamePose& s) {
  Pose6 p;
  p.x = s.x;
  p.depth = s.depth;
  p.pitch = s.pitch;
  p.u = s.u;
  p.w = s.w;
  p.q = s.q;
  return p;
}

Matrix3d body_to_earth(const Pose6& p) {
  // Rz(psi) Ry(theta) Rx(phi), written out.
  const double cf = std::cos(p.roll), sf = std::sin(p.roll);
  const double ct = std::cos(p.pitch), st = std::sin(p.pitch);
  const double cp = std::cos(p.yaw), sp = std::sin(p.yaw);
  Matrix3d R;
  R << cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,  //
      sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,   //
      -st, ct * sf, ct * cf;
  return R;
}

Pose6 pose6_from_mujoco(const double qpos[6], const double qvel[6], Matrix6* J) {
  Pose6 p;
  p.x = qpos[0];
  p.y = -qpos[1];
  p.depth = -qpos[2];
  p.yaw = -qpos[3];
  p.pitch = -qpos[4];
  p.roll = qpos[5];
  Vector6 qv;
  for (int i = 0; i < 6; ++i) qv[i] = qvel[i];
  const Matrix6 jac = velocity_jacobian(p);
  if (J) *J = jac;
  const Vector6 nu = jac * qv;
  p.u = nu[0];
  p.v = nu[1];
  p.w = nu[2];
  p.p = nu[3];
  p.q = nu[4];
  p.r = nu[5];
  return p;
}

void mujoco_from_pose6(const Pose6& p, double qpos[6], double qvel[6]) {
  qpos[0] = p.x;
  qpos[1] = -p.y;
  qpos[2] = -p.depth;
  qpos[3] = -p.yaw;
  qpos[4] = -p.pitch;
  qpos[5] = p.roll;
  const Vector3d v = body_to_earth(p) * Vector3d(p.u, p.v, p.w);
  const Vector3d e = euler_rates(p);
  qvel[0] = v[0];
  qvel[1] = -v[1];
  qvel[2] = -v[2];
  qvel[3] = -e[2];
  qvel[4] = -e[1];
  qvel[5] = e[0];
}

Matrix6 velocity_jacobian(const Pose6& p) {
  const Matrix3d Rt = body_to_earth(p).transpose();
  const double sf = std::sin(p.roll), cf = std::cos(p.roll);
  const double st = std::sin(p.pitch), ct = std::cos(p.pitch);
  Matrix6 J = Matrix6::Zero();
  // Slides along world x, y (port) and z (up): NED rates x, -y, -depth.
  J.block<3, 1>(0, 0) = Rt.col(0);
  J.block<3, 1>(0, 1) = -Rt.col(1);
  J.block<3, 1>(0, 2) = -Rt.col(2);
  // Hinges yaw (-psi), pitch (-theta), roll (phi): the columns of
  // [p q r] = E [phi_dot theta_dot psi_dot].
  J.block<3, 1>(3, 3) = -Vector3d(-st, ct * sf, ct * cf);
  J.block<3, 1>(3, 4) = -Vector3d(0, cf, -sf);
  J.block<3, 1>(3, 5) = Vector3d(1, 0, 0);
  return J;
}

bool is_six_dof_model(const mjModel* m) {
  const int hull = mj_name2id(m, mjOBJ_BODY, "hull");
  if (hull < 0) return false;
  for (const char* name : {"sway", "yaw", "roll"}) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name);
    if (j < 0 || m->jnt_bodyid[j] != hull) return false;
  }
  return true;
}

Vehicle6dofParams load_vehicle_6dof_params(const mjModel* m, const std::string& source) {
  ModelReader r(m, source);
  Vehicle6dofParams p;
  p.base = load_vehicle_numerics(m, source);
  const int hull = r.id(mjOBJ_BODY, "hull", "body");
  const char* names[6] = {"surge", "sway", "heave", "yaw", "pitch", "roll"};
  const int types[6] = {mjJNT_SLIDE, mjJNT_SLIDE, mjJNT_SLIDE,
                        mjJNT_HINGE, mjJNT_HINGE, mjJNT_HINGE};
  const double axes[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  for (int i = 0; i < 6; ++i) {
    const int j = r.joint(names[i], types[i]);
    if (m->jnt_bodyid[j] != hull) {
      r.fail(std::string("joint \"") + names[i] + "\" must belong to body \"hull\"");
    }
    const mjtNum* a = m->jnt_axis + 3 * j;
    const mjtNum* pos = m->jnt_pos + 3 * j;
    if (std::abs(a[0] - axes[i][0]) > 1e-9 || std::abs(a[1] - axes[i][1]) > 1e-9 ||
        std::abs(a[2] - axes[i][2]) > 1e-9 ||
        std::abs(pos[0]) + std::abs(pos[1]) + std::abs(pos[2]) > 1e-12) {
      r.fail(
          "hull joints must be surge \"1 0 0\", sway \"0 1 0\", heave \"0 0 1\" (slides), yaw "
          "\"0 0 1\", pitch \"0 1 0\", roll \"1 0 0\" (hinges at the body origin)");
    }
    if (i == 0) {
      p.qpos0 = m->jnt_qposadr[j];
      p.dof0 = m->jnt_dofadr[j];
    }
    if (m->jnt_qposadr[j] != p.qpos0 + i || m->jnt_dofadr[j] != p.dof0 + i ||
        (i > 0 && m->dof_parentid[p.dof0 + i] != p.dof0 + i - 1)) {
      r.fail("joints of body \"hull\" must be surge, sway, heave, yaw, pitch, roll in that order");
    }
    if (m->dof_armature[p.dof0 + i] != 0.0) {
      r.fail(std::string("joint \"") + names[i] +
             "\": the 6-DOF hull's added mass is numeric \"added_mass\", not armature");
    }
  }
  const mjtNum* hq = m->body_quat + 4 * hull;
  if (std::abs(hq[0] - 1) > 1e-9 || m->body_parentid[hull] != 0 || p.dof0 != 0) {
    r.fail("body \"hull\" must be the world's first child, with no rotation");
  }
  const std::vector<double> a = r.numeric("added_mass", 6);
  for (int i = 0; i < 6; ++i) {
    if (!(a[i] >= 0)) r.fail("numeric \"added_mass\" must be >= 0");
    p.added_mass[i] = a[i];
  }
  p.base.added_mass_surge = a[0];
  p.base.added_mass_heave = a[2];
  p.base.added_inertia_pitch = a[4];
  p.bg = r.positive("bg");
  p.roll_damping = r.scalar("roll_damping");
  p.mast_chord = r.positive("mast_chord");
  p.mast_side_cd = r.scalar("mast_side_cd");
  p.mast_segments = static_cast<int>(std::lround(r.positive("mast_segments")));
  const std::vector<double> span = r.numeric("fin_span_y", 2);
  p.fin_span_y[0] = span[0];
  p.fin_span_y[1] = span[1];
  // Rudder: its body's position, the servo, the blade numerics.
  const int b = r.id(mjOBJ_BODY, "rudder", "body");
  if (m->body_parentid[b] != hull) r.fail("body \"rudder\" must be a child of \"hull\"");
  FinParams& f = p.rudder;
  f.x = m->body_pos[3 * b + 0];
  f.z = -m->body_pos[3 * b + 2];
  const int j = r.joint("rudder", mjJNT_HINGE);
  if (m->jnt_bodyid[j] != b) r.fail("joint \"rudder\" must belong to body \"rudder\"");
  f.joint_qpos = m->jnt_qposadr[j];
  f.joint_dof = m->jnt_dofadr[j];
  f.servo = r.id(mjOBJ_ACTUATOR, "rudder_servo", "actuator");
  if (m->actuator_trntype[f.servo] != mjTRN_JOINT || m->actuator_trnid[2 * f.servo] != j) {
    r.fail("actuator \"rudder_servo\" must drive joint \"rudder\"");
  }
  f.area = r.scalar("rudder_area");
  f.lift_slope = r.scalar("rudder_lift_slope");
  f.aspect_ratio = r.positive("rudder_aspect_ratio");
  f.efficiency = r.positive("rudder_efficiency");
  f.cd0 = r.scalar("rudder_cd0");
  const std::vector<double> stall = r.numeric("rudder_stall", 2);
  f.stall_angle = stall[0];
  f.stall_width = stall[1];
  if (!(f.area >= 0) || !(f.stall_angle > 0) || !(f.stall_width > 0) ||
      f.stall_angle + f.stall_width >= M_PI / 2) {
    r.fail("rudder numerics: area >= 0, stall angle and width > 0, their sum < pi/2");
  }
  p.rudder_blade_z = r.scalar("rudder_blade_z");
  return p;
}

void apply_perturbation_6dof(const VehiclePerturbation& pt, mjModel* m, Vehicle6dofParams* p) {
  // The vertical-plane fields through the vertical model's function (its
  // armature scaling finds no hull joints to scale: dof addresses unset).
  VehiclePerturbation shift = pt;
  shift.cg_z += (pt.bg - 1.0) * p->bg;  // BG grows as the CG moves down
  apply_perturbation(shift, m, &p->base);
  for (double& a : p->added_mass) a *= pt.added_mass;
  p->bg *= pt.bg;
  p->roll_damping *= pt.roll_damping;
  p->rudder.area *= pt.rudder_area * pt.fin_area;
  p->rudder.lift_slope *= pt.lift;
  p->rudder.cd0 *= pt.drag;
  p->mast_side_cd *= pt.drag;
}

Hydrodynamics6dof::Hydrodynamics6dof(Vehicle6dofParams params,
                                     std::shared_ptr<const ocean::WaveField> waves,
                                     double wave_update_period, double wave_scale,
                                     bool apply_axial_wave)
    : params_(std::move(params)),
      waves_(std::move(waves)),
      calm_(!waves_ || waves_->is_calm() || wave_scale == 0.0),
      period_(std::max(0.0, wave_update_period)),
      wave_scale_(wave_scale),
      apply_axial_wave_(apply_axial_wave) {
  const VehicleParams& P = params_.base;
  n_strips_ = static_cast<int>(P.strip_x.size());
  for (int i = 0; i < n_strips_; ++i) {
    point_.emplace_back(P.strip_x[i], 0.0, P.axis_z);
    const double r = 0.5 * P.strip_diameter[i];
    const double v = M_PI * r * r * P.strip_length[i];
    strip_volume_.push_back(v);
    strip_volume_x2_.push_back(v * P.strip_x[i] * P.strip_x[i]);
    volume_ += v;
    volume_x2_ += v * P.strip_x[i] * P.strip_x[i];
  }
  ca_axial_ = volume_ > 0 ? params_.added_mass[0] / (P.water_density * volume_) : 0.0;
  const int n = params_.mast_segments;
  const double length = P.mast_base_z - P.mast_top_z;
  for (int j = 0; j < n; ++j) {
    point_.emplace_back(P.mast_x, 0.0, P.mast_base_z - (j + 0.5) * length / n);
  }
  // Fins and rudder take the strip line's kinematics at their station.
  auto place = [&](double x) {
    for (int i = 0; i + 1 < n_strips_; ++i) {
      const double x0 = P.strip_x[i], x1 = P.strip_x[i + 1];
      if (x <= std::max(x0, x1) && x >= std::min(x0, x1) && x0 != x1) {
        return OnLine{i, (x - x0) / (x1 - x0)};
      }
    }
    // Outside the strips: the nearest end.
    return std::abs(x - P.strip_x.front()) < std::abs(x - P.strip_x.back())
               ? OnLine{0, 0.0}
               : OnLine{n_strips_ - 2, 1.0};
  };
  for (int f = 0; f < 2; ++f) fin_line_[f] = place(P.fins[f].x);
  rudder_line_ = place(params_.rudder.x);
  now_.assign(point_.size(), ocean::PointKinematics{});
}

void Hydrodynamics6dof::reset() {
  window_valid_ = false;
  interpolated_ = false;
}

void Hydrodynamics6dof::sample(double t, const Pose6& pose,
                               std::vector<ocean::PointKinematics>* out) const {
  const int n = num_points();
  out->assign(n, ocean::PointKinematics{});
  if (calm_) return;
  thread_local std::vector<double> xe, ye, de;
  xe.resize(n);
  ye.resize(n);
  de.resize(n);
  const Matrix3d R = body_to_earth(pose);
  const Vector3d o(pose.x, pose.y, pose.depth);
  for (int i = 0; i < n; ++i) {
    const Vector3d e = o + R * point_[i];
    xe[i] = e[0];
    ye[i] = e[1];
    de[i] = e[2];
  }
  // Two lines: the strips, the mast's segments.
  waves_->kinematics(t, xe.data(), ye.data(), de.data(), n_strips_, out->data());
  const int nm = n - n_strips_;
  if (nm > 0) {
    waves_->kinematics(t, xe.data() + n_strips_, ye.data() + n_strips_, de.data() + n_strips_, nm,
                       out->data() + n_strips_);
  }
  if (wave_scale_ != 1.0) {
    for (ocean::PointKinematics& k : *out) k = blend(ocean::PointKinematics{}, k, wave_scale_);
  }
}

const std::vector<ocean::PointKinematics>& Hydrodynamics6dof::kinematics(double t,
                                                                         const Pose6& pose) {
  if (calm_) return now_;
  if (period_ <= 0.0) {
    sample(t, pose, &now_);
    return now_;
  }
  constexpr double kEps = 1e-9;
  if (!window_valid_ || t < a_t_ - kEps || t > b_t_ + period_) {
    interpolated_ = false;
    a_t_ = t;
    sample(t, pose, &a_k_);
    b_t_ = t + period_;
    sample(b_t_, predict(pose, period_), &b_k_);
    window_valid_ = true;
  }
  while (t > b_t_ + kEps) {
    interpolated_ = false;
    std::swap(a_k_, b_k_);
    a_t_ = b_t_;
    b_t_ = a_t_ + period_;
    sample(b_t_, predict(pose, b_t_ - t), &b_k_);
  }
  if (interpolated_ && t == interpolated_t_) return now_;
  interpolated_ = true;
  interpolated_t_ = t;
  const double s = std::clamp((t - a_t_) / (b_t_ - a_t_), 0.0, 1.0);
  for (int i = 0; i < num_points(); ++i) now_[i] = blend(a_k_[i], b_k_[i], s);
  return now_;
}

ocean::PointKinematics Hydrodynamics6dof::on_line(const ocean::PointKinematics* kin,
                                                  const OnLine& l) const {
  return blend(kin[l.strip], kin[l.strip + 1], l.weight);
}

double Hydrodynamics6dof::mast_eta(const ocean::PointKinematics* kin) const {
  // The surface where the mast pierces it: the top segment's elevation.
  return params_.mast_segments > 0 ? kin[num_points() - 1].eta : 0.0;
}

double Hydrodynamics6dof::mast_wet_length(const Pose6& pose, double eta) const {
  const VehicleParams& P = params_.base;
  const double length = P.mast_base_z - P.mast_top_z;
  if (!(length > 0)) return 0.0;
  const Matrix3d R = body_to_earth(pose);
  const double base_depth = pose.depth + R.row(2).dot(Vector3d(P.mast_x, 0.0, P.mast_base_z));
  // The mast's axis (body -z) in the earth: its vertical component.
  const double up = R(2, 2);
  return submerged_strut(length, base_depth + eta, up, kMastSmoothing).length;
}

Matrix6 Hydrodynamics6dof::wetted_added_mass(double t, const Pose6& pose) {
  const std::vector<ocean::PointKinematics>& k = kinematics(t, pose);
  const VehicleParams& P = params_.base;
  const Matrix3d R = body_to_earth(pose);
  double v = 0, v2 = 0;
  for (int i = 0; i < n_strips_; ++i) {
    const double r = 0.5 * P.strip_diameter[i];
    const double h = pose.depth + R.row(2).dot(point_[i]) + k[i].eta;
    const double f = h >= r ? 1.0 : submerged_circle(r, h).fraction;
    v += f * strip_volume_[i];
    v2 += f * strip_volume_x2_[i];
  }
  const double fv = volume_ > 0 ? std::min(1.0, v / volume_) : 0.0;
  const double fq = volume_x2_ > 0 ? std::min(1.0, v2 / volume_x2_) : 0.0;
  const std::array<double, 6>& a = params_.added_mass;
  Matrix6 M = Matrix6::Zero();
  M(0, 0) = fv * a[0];
  M(1, 1) = fv * a[1];
  M(2, 2) = fv * a[2];
  M(3, 3) = fv * a[3];
  M(4, 4) = fq * a[4];
  M(5, 5) = fq * a[5];
  // The wetted mast segments' sway added mass at their heights.
  const int n = params_.mast_segments;
  const double length = P.mast_base_z - P.mast_top_z;
  const double wet = mast_wet_length(pose, mast_eta(k.data()));
  const double per_metre = P.water_density * M_PI * 0.25 * params_.mast_chord * params_.mast_chord;
  for (int j = 0; j < n; ++j) {
    const double s0 = j * length / n;
    const double l = std::clamp(wet - s0, 0.0, length / n);
    if (l <= 0) continue;
    const double z = P.mast_base_z - s0 - 0.5 * l;
    Vector6 g;
    g << 0, 1, 0, -z, 0, P.mast_x;
    M += per_metre * l * g * g.transpose();
  }
  return M;
}

void Hydrodynamics6dof::set_added_mass(const Matrix6& a, double dt) {
  added_mass_rate_ = dt > 0 && added_mass_set_ ? Matrix6((a - added_mass_) / dt) : Matrix6::Zero();
  added_mass_ = a;
  added_mass_set_ = true;
}

HydroLoads6 Hydrodynamics6dof::loads(double t, const Pose6& pose, const double deflections[3]) {
  const std::vector<ocean::PointKinematics>& k = kinematics(t, pose);
  return compute(pose, deflections, k.data(), calm_);
}

HydroLoads6 Hydrodynamics6dof::still_water_loads(const Pose6& pose,
                                                 const double deflections[3]) const {
  const std::vector<ocean::PointKinematics> still(point_.size());
  return compute(pose, deflections, still.data(), true);
}

void Hydrodynamics6dof::hull_and_mast(const Pose6& pose, const Matrix3d& Rt,
                                      const ocean::PointKinematics* kin, bool still, HydroLoads6* L,
                                      double* wet_volume, Vector3d* water_velocity) const {
  const VehicleParams& P = params_.base;
  const double rho = P.water_density;
  const double rho_g = rho * P.gravity * P.buoyancy_scale;
  const ocean::MorisonCoefficients morison{P.cross_flow_cd, P.inertia_cm};
  const Vector3d down_body = Rt.col(2);  // earth down in the body frame
  const Vector3d nu(pose.u, pose.v, pose.w), omega(pose.p, pose.q, pose.r);
  const ocean::PointKinematics none{};
  *wet_volume = 0;
  water_velocity->setZero();
  for (int i = 0; i < n_strips_; ++i) {
    const ocean::PointKinematics& k = still ? none : kin[i];
    const Vector3d& r = point_[i];
    const double D = P.strip_diameter[i], dx = P.strip_length[i], radius = 0.5 * D;
    const double depth = pose.depth + down_body.dot(r);
    const CircleSubmergence sub = submerged_circle(radius, depth + k.eta);
    // Buoyancy up through the segment's centroid (below the centre).
    L->buoyancy.add_at(-rho_g * sub.area * dx * down_body, r + sub.centroid * down_body);
    if (sub.fraction <= 0) continue;
    const Vector3d vw = Rt * fluid_velocity(k), aw = Rt * fluid_acceleration(k);
    const Vector3d rel = vw - (nu + omega.cross(r));
    const double speed = std::sqrt(rel[1] * rel[1] + rel[2] * rel[2]);
    const double drag = ocean::morison_strip_force(D, dx, speed, 0.0, morison, rho);
    Vector3d F(0, 0, 0);
    if (speed > 0) {
      F[1] = drag * rel[1] / speed;
      F[2] = drag * rel[2] / speed;
    }
    F[1] += ocean::morison_strip_force(D, dx, 0.0, aw[1], morison, rho);
    F[2] += ocean::morison_strip_force(D, dx, 0.0, aw[2], morison, rho);
    L->cross_flow.add_at(sub.fraction * F, r);
    if (!still) {
      const Vector3d Fx(
          sub.fraction * ocean::axial_wave_inertia_force(D, dx, aw[0], ca_axial_, rho), 0, 0);
      L->axial_wave.add_at(Fx, r);
    }
    const double a = strip_volume_[i] * sub.fraction;
    *wet_volume += a;
    *water_velocity += a * vw;
  }
  if (*wet_volume > 0) *water_velocity /= *wet_volume;

  // Mast: buoyancy of the wetted length, side loads on its segments.
  const double length = P.mast_base_z - P.mast_top_z;
  const double wet = mast_wet_length(pose, still ? 0.0 : mast_eta(kin));
  L->mast_submerged_length = wet;
  const double zc = P.mast_base_z - 0.5 * wet;
  L->buoyancy.add_at(-rho_g * P.mast_section_area * wet * down_body, Vector3d(P.mast_x, 0, zc));
  const int n = params_.mast_segments;
  const double c = params_.mast_chord;
  const double inertia = rho * (P.mast_section_area + M_PI * 0.25 * c * c);
  for (int j = 0; j < n; ++j) {
    const double s0 = j * length / n;
    const double l = std::clamp(wet - s0, 0.0, length / n);
    if (l <= 0) continue;
    const Vector3d r(P.mast_x, 0, P.mast_base_z - s0 - 0.5 * l);
    const ocean::PointKinematics& k = still ? none : kin[n_strips_ + j];
    const Vector3d vw = Rt * fluid_velocity(k), aw = Rt * fluid_acceleration(k);
    const double rel = vw[1] - (nu + omega.cross(r))[1];
    const double Y =
        l * (0.5 * rho * params_.mast_side_cd * c * rel * std::abs(rel) + inertia * aw[1]);
    L->mast_side.add_at(Vector3d(0, Y, 0), r);
  }
}

HydroLoads6 Hydrodynamics6dof::compute(const Pose6& pose, const double deflections[3],
                                       const ocean::PointKinematics* kin, bool calm) const {
  const VehicleParams& P = params_.base;
  const double rho = P.water_density;
  const Matrix3d R = body_to_earth(pose), Rt = R.transpose();
  const Vector3d down_body = Rt.col(2);
  const Vector3d nu(pose.u, pose.v, pose.w), omega(pose.p, pose.q, pose.r);
  HydroLoads6 L;
  double wet_volume = 0;
  Vector3d vw_mean;
  hull_and_mast(pose, Rt, kin, calm, &L, &wet_volume, &vw_mean);
  const double wet = volume_ > 0 ? wet_volume / volume_ : 0.0;
  L.hull_submerged_fraction = wet;
  if (!calm && track_wave_) {
    // The waves' part: the same pose in still water, subtracted.
    HydroLoads6 S;
    double sv;
    Vector3d sw;
    hull_and_mast(pose, Rt, kin, true, &S, &sv, &sw);
    L.wave.f = (L.buoyancy.f + L.cross_flow.f + L.mast_side.f + L.axial_wave.f) -
               (S.buoyancy.f + S.cross_flow.f + S.mast_side.f);
  }

  // Hull lift and damping on the flow relative to the water, by symmetry in yaw.
  const Vector3d vr = nu - vw_mean;
  const double Lr = P.ref_length, k = 0.5 * rho * std::abs(vr[0]) * wet;
  const double L2 = k * Lr * Lr, L3 = L2 * Lr;
  L.hull_lift.f[1] = L2 * (P.Zw * vr[1] - P.Zq * Lr * pose.r);
  L.hull_lift.f[2] = L2 * (P.Zw * vr[2] + P.Zq * Lr * pose.q);
  L.hull_lift.f[4] = L3 * (P.Mw * vr[2] + P.Mq * Lr * pose.q);
  L.hull_lift.f[5] = L3 * (-P.Mw * vr[1] + P.Mq * Lr * pose.r);
  L.roll_damping.f[3] = -params_.roll_damping * wet * pose.p;

  // Added mass: Kirchhoff's velocity terms and the body velocity's change
  // at zero joint acceleration, on the relative velocity; the wetted
  // change's energy correction.
  {
    const Matrix6& MA = added_mass_;
    Vector6 nr;
    nr << vr, omega;
    const Vector6 h = MA * nr;
    const Vector3d pA = h.head<3>(), hA = h.tail<3>();
    Vector6 kirchhoff;
    kirchhoff << omega.cross(pA), omega.cross(hA) + vr.cross(pA);
    // dE/dt eta_dot with eta_dot the Euler rates.
    const Vector3d e = euler_rates(pose);
    const double sf = std::sin(pose.roll), cf = std::cos(pose.roll);
    const double st = std::sin(pose.pitch), ct = std::cos(pose.pitch);
    const double fd = e[0], td = e[1], pd = e[2];
    Vector6 jdot;
    jdot << -omega.cross(vr), -pd * ct * td, -fd * sf * td + pd * (-st * td * sf + ct * cf * fd),
        -fd * cf * td + pd * (-st * td * cf - ct * sf * fd);
    Vector6 nu6;
    nu6 << nu, omega;
    L.added_mass.f = -(MA * jdot + kirchhoff) - 0.5 * added_mass_rate_ * nu6;
  }

  // Axial drag of the hull (at its axis) and the mast.
  {
    const double X = -0.5 * rho * P.axial_cd * P.frontal_area * wet * vr[0] * std::abs(vr[0]);
    L.axial.add_at(Vector3d(X, 0, 0), Vector3d(0, 0, P.axis_z));
    const double l = L.mast_submerged_length;
    const Vector3d r(P.mast_x, 0, P.mast_base_z - 0.5 * l);
    const ocean::PointKinematics& km = kin[num_points() - 1];
    const double u_mast = (nu + omega.cross(r))[0] - (Rt * fluid_velocity(km))[0];
    const double Xm =
        -0.5 * rho * P.mast_axial_cd * P.mast_thickness * l * u_mast * std::abs(u_mast);
    L.axial.add_at(Vector3d(Xm, 0, 0), r);
  }

  // Elevator halves at their spans, the rudder's two blades.
  auto wetting = [&](const Vector3d& r, double eta) {
    const double depth = pose.depth + down_body.dot(r);
    return smooth_unit_clamp((depth + eta) / kFinWetBand + 0.5, 0.1);
  };
  for (int f = 0; f < 2; ++f) {
    FinParams half = P.fins[f];
    half.area *= 0.5;
    const ocean::PointKinematics kf = on_line(kin, fin_line_[f]);
    const Vector3d vw = Rt * fluid_velocity(kf);
    for (double side : {-1.0, 1.0}) {
      const Vector3d r(half.x, side * params_.fin_span_y[f], half.z);
      const Vector3d rel = nu + omega.cross(r) - vw;
      const FinForce F = fin_force(half, deflections[f], rel[0], rel[2], rho);
      L.fins[f].add_at(wetting(r, kf.eta) * Vector3d(F.X, 0, F.Z), r);
    }
  }
  {
    FinParams half = params_.rudder;
    half.area *= 0.5;
    const ocean::PointKinematics kr = on_line(kin, rudder_line_);
    const Vector3d vw = Rt * fluid_velocity(kr);
    for (double side : {-1.0, 1.0}) {
      const Vector3d r(half.x, 0, half.z + side * params_.rudder_blade_z);
      const Vector3d rel = nu + omega.cross(r) - vw;
      // The fin formula in the body x-y plane: y takes z's place, and
      // positive rudder (leading edge to port) is "leading edge up".
      const FinForce F = fin_force(half, deflections[2], rel[0], rel[1], rho);
      if (side > 0) L.rudder_alpha = F.alpha;
      L.rudder.add_at(wetting(r, kr.eta) * Vector3d(F.X, F.Z, 0), r);
    }
  }

  L.total.f = L.buoyancy.f + L.cross_flow.f + L.hull_lift.f + L.roll_damping.f + L.added_mass.f +
              L.axial.f + L.mast_side.f + L.fins[0].f + L.fins[1].f + L.rudder.f;
  if (apply_axial_wave_) L.total.f += L.axial_wave.f;
  return L;
}

void Hydrodynamics6dof::apply(const mjModel* m, mjData* d) {
  const int d0 = params_.dof0;
  Matrix6 J;
  const Pose6 pose = pose6_from_mujoco(d->qpos + params_.qpos0, d->qvel + d0, &J);
  const VehicleParams& P = params_.base;
  const double deflections[3] = {fin_deflection_from_hinge(d->qpos[P.fins[0].joint_qpos]),
                                 fin_deflection_from_hinge(d->qpos[P.fins[1].joint_qpos]),
                                 d->qpos[params_.rudder.joint_qpos]};
  last_ = loads(d->time, pose, deflections);
  const Vector6 Q = J.transpose() * last_.total.f;
  for (int i = 0; i < 6; ++i) d->qfrc_passive[d0 + i] += Q[i];
  // The added mass into the hull's block of the mass matrix: the hull's
  // dofs are a chain, so row i holds (i, i), (i, i - 1), ... at dof_Madr[i].
  const Matrix6 MA = J.transpose() * added_mass_ * J;
  for (int i = 0; i < 6; ++i) {
    const int adr = m->dof_Madr[d0 + i];
    for (int j = 0; j <= i; ++j) d->qM[adr + (i - j)] += MA(i, j);
  }
  mj_factorM(m, d);
}

}  // namespace auvdive::physics
