#include "src/physics/hydrodynamics.h"

#include <algorithm>
#include <cmath>

#include "src/ocean/morison.h"
#include "src/physics/buoyancy.h"
#include "src/physics/fin_lift.h"

namespace auvdive::physics {
namespace {

constexpr double kMastSmoothing = 0.02;  // [m] blend of the mast's waterline
constexpr double kFinWetBand = 0.3;      // [m] a fin wets over this depth band

// The pose advanced by dt at its current velocities.
SnamePose predict(const SnamePose& p, double dt) {
  SnamePose q = p;
  double xdot, zdot;
  earth_from_body(p.pitch, p.u, p.w, &xdot, &zdot);
  q.x += xdot * dt;
  q.depth += zdot * dt;
  q.pitch += p.q * dt;
  return q;
}

}  // namespace

Hydrodynamics::Hydrodynamics(VehicleParams params, std::shared_ptr<const ocean::WaveField> waves,
                             double wave_update_period, double wave_scale, bool apply_axial_wave)
    : params_(std::move(params)),
      waves_(std::move(waves)),
      calm_(!waves_ || waves_->is_calm() || wave_scale == 0.0),
      period_(std::max(0.0, wave_update_period)),
      wave_scale_(wave_scale),
      apply_axial_wave_(apply_axial_wave) {
  n_strips_ = static_cast<int>(params_.strip_x.size());
  point_x_ = params_.strip_x;
  point_z_.assign(n_strips_, params_.axis_z);
  for (const FinParams& f : params_.fins) {
    point_x_.push_back(f.x);
    point_z_.push_back(f.z);
  }
  point_x_.push_back(params_.mast_x);
  point_z_.push_back(0.5 * (params_.mast_base_z + params_.mast_top_z));
  now_.assign(point_x_.size(), ocean::PointKinematics{});
  double volume = 0, volume_x2 = 0;
  for (int i = 0; i < n_strips_; ++i) {
    const double r = 0.5 * params_.strip_diameter[i], x = params_.strip_x[i];
    const double v = M_PI * r * r * params_.strip_length[i];
    strip_volume_.push_back(v);
    strip_volume_x2_.push_back(v * x * x);
    volume += v;
    volume_x2 += v * x * x;
  }
  inv_volume_ = volume > 0 ? 1.0 / volume : 0.0;
  inv_volume_x2_ = volume_x2 > 0 ? 1.0 / volume_x2 : 0.0;
  // The surge added mass as a coefficient on the displaced volume.
  ca_axial_ = volume > 0 ? params_.added_mass_surge / (params_.water_density * volume) : 0.0;
  // Points on the strip line between two stations take its kinematics.
  for (int p = n_strips_; p < num_points(); ++p) {
    const bool mast = p == n_strips_ + 2;
    const bool on_axis = mast || std::abs(point_z_[p] - params_.axis_z) < 1e-9;
    bool placed = false;
    for (int i = 0; on_axis && i + 1 < n_strips_; ++i) {
      const double x0 = params_.strip_x[i], x1 = params_.strip_x[i + 1];
      const double lo = std::min(x0, x1), hi = std::max(x0, x1);
      if (point_x_[p] >= lo && point_x_[p] <= hi && hi > lo) {
        on_line_.push_back({p, i, (point_x_[p] - x0) / (x1 - x0)});
        placed = true;
        break;
      }
    }
    if (!placed) off_line_.push_back(p);
  }
}

void Hydrodynamics::reset() {
  window_valid_ = false;
  exact_valid_ = false;
  interpolated_ = false;
}

Hydrodynamics::WettedFractions Hydrodynamics::wetted_fractions(double t, const SnamePose& pose) {
  const std::vector<ocean::PointKinematics>& k = kinematics(t, pose);
  const VehicleParams& P = params_;
  const double c = std::cos(pose.pitch), s = std::sin(pose.pitch);
  double v = 0, v2 = 0;
  for (int i = 0; i < n_strips_; ++i) {
    const double r = 0.5 * P.strip_diameter[i];
    const double h = pose.depth - P.strip_x[i] * s + P.axis_z * c + k[i].eta;
    const double f = h >= r ? 1.0 : submerged_circle(r, h).fraction;
    v += f * strip_volume_[i];
    v2 += f * strip_volume_x2_[i];
  }
  return {std::min(1.0, v * inv_volume_), std::min(1.0, v2 * inv_volume_x2_)};
}

void Hydrodynamics::sample(double t, const SnamePose& pose,
                           std::vector<ocean::PointKinematics>* out) const {
  const int n = num_points();
  out->resize(n);
  if (calm_) {
    std::fill(out->begin(), out->end(), ocean::PointKinematics{});
    return;
  }
  thread_local std::vector<double> xe, de;
  xe.resize(n);
  de.resize(n);
  const double c = std::cos(pose.pitch), s = std::sin(pose.pitch);
  for (int p = 0; p < n; ++p) {
    xe[p] = pose.x + point_x_[p] * c + point_z_[p] * s;
    de[p] = pose.depth - point_x_[p] * s + point_z_[p] * c;
  }
  // The strips lie on a line (one phasor recurrence); fins and mast
  // between two stations are interpolated along it, the rest apart.
  waves_->kinematics(t, xe.data(), nullptr, de.data(), n_strips_, out->data());
  for (const OnLine& l : on_line_) {
    const ocean::PointKinematics& a = (*out)[l.strip];
    const ocean::PointKinematics& b = (*out)[l.strip + 1];
    ocean::PointKinematics& k = (*out)[l.point];
    const double s1 = l.weight, s0 = 1.0 - l.weight;
    k.eta = s0 * a.eta + s1 * b.eta;
    k.u = s0 * a.u + s1 * b.u;
    k.w = s0 * a.w + s1 * b.w;
    k.du = s0 * a.du + s1 * b.du;
    k.dw = s0 * a.dw + s1 * b.dw;
  }
  for (int p : off_line_) {
    waves_->kinematics(t, &xe[p], nullptr, &de[p], 1, out->data() + p);
  }
  if (wave_scale_ != 1.0) {
    for (ocean::PointKinematics& k : *out) {
      k.eta *= wave_scale_;
      k.u *= wave_scale_;
      k.w *= wave_scale_;
      k.du *= wave_scale_;
      k.dw *= wave_scale_;
    }
  }
}

std::vector<ocean::PointKinematics> Hydrodynamics::exact_kinematics(double t,
                                                                    const SnamePose& pose) const {
  std::vector<ocean::PointKinematics> k;
  sample(t, pose, &k);
  return k;
}

const std::vector<ocean::PointKinematics>& Hydrodynamics::kinematics(double t,
                                                                     const SnamePose& pose) {
  if (calm_) return now_;
  if (period_ <= 0.0) {
    // The same instant and pose as the last call (the plant's added-mass
    // update, then the step's first evaluation): no second evaluation.
    if (!(exact_valid_ && t == exact_t_ && pose.x == exact_pose_.x &&
          pose.depth == exact_pose_.depth && pose.pitch == exact_pose_.pitch)) {
      sample(t, pose, &now_);
      exact_valid_ = true;
      exact_t_ = t;
      exact_pose_ = pose;
    }
    return now_;
  }
  // Slide the window [a, b] forward to contain t, predicting the pose at
  // the new end from the current velocities.
  constexpr double kEps = 1e-9;
  if (!window_valid_ || t < a_.t - kEps || t > b_.t + period_) {
    interpolated_ = false;
    a_.t = t;
    sample(t, pose, &a_.k);
    b_.t = t + period_;
    sample(b_.t, predict(pose, period_), &b_.k);
    window_valid_ = true;
  }
  while (t > b_.t + kEps) {
    interpolated_ = false;
    std::swap(a_, b_);
    b_.t = a_.t + period_;
    sample(b_.t, predict(pose, b_.t - t), &b_.k);
  }
  // Interpolated at this instant already (the plant's added-mass update,
  // then the step's first evaluation): the window has not moved since.
  if (interpolated_ && t == interpolated_t_) return now_;
  interpolated_ = true;
  interpolated_t_ = t;
  const double s = std::clamp((t - a_.t) / (b_.t - a_.t), 0.0, 1.0);
  const int n = num_points();
  for (int p = 0; p < n; ++p) {
    const ocean::PointKinematics& ka = a_.k[p];
    const ocean::PointKinematics& kb = b_.k[p];
    ocean::PointKinematics& k = now_[p];
    k.eta = ka.eta + s * (kb.eta - ka.eta);
    k.u = ka.u + s * (kb.u - ka.u);
    k.w = ka.w + s * (kb.w - ka.w);
    k.du = ka.du + s * (kb.du - ka.du);
    k.dw = ka.dw + s * (kb.dw - ka.dw);
  }
  return now_;
}

HydroLoads Hydrodynamics::loads(double t, const SnamePose& pose, const double fins[2]) {
  const std::vector<ocean::PointKinematics>& k = kinematics(t, pose);
  return compute(pose, fins, k.data(), calm_);
}

HydroLoads Hydrodynamics::still_water_loads(const SnamePose& pose, const double fins[2]) const {
  const std::vector<ocean::PointKinematics> still(point_x_.size());
  return compute(pose, fins, still.data(), true);
}

HydroLoads Hydrodynamics::compute(const SnamePose& pose, const double fins[2],
                                  const ocean::PointKinematics* kin, bool calm) const {
  const VehicleParams& P = params_;
  const double rho = P.water_density;
  const double rho_g = rho * P.gravity * P.buoyancy_scale;
  const double c = std::cos(pose.pitch), s = std::sin(pose.pitch);
  const ocean::MorisonCoefficients morison{P.cross_flow_cd, P.inertia_cm};
  HydroLoads L;

  // An earth-vertical buoyancy B at body point (x, z): body components and
  // moment (the earth lever is x cos + z sin).
  auto add_buoyancy = [&](double B, double x, double z, BodyWrench* w) {
    w->X += B * s;
    w->Z += -B * c;
    w->M += B * (x * c + z * s);
  };

  // Hull strips: buoyancy on the submerged segment, Morison on the
  // submerged fraction, and the water's mean motion for the hull lift.
  double volume = 0, wet_volume = 0, u_water = 0, w_water = 0;
  for (int i = 0; i < n_strips_; ++i) {
    const double x = P.strip_x[i], D = P.strip_diameter[i], dx = P.strip_length[i];
    const double r = 0.5 * D;
    const double depth = pose.depth - x * s + P.axis_z * c;
    const ocean::PointKinematics& k = kin[i];
    const CircleSubmergence sub = submerged_circle(r, depth + k.eta);
    const double B = rho_g * sub.area * dx;
    add_buoyancy(B, x, P.axis_z + sub.centroid, &L.buoyancy);
    // Water and strip motion normal to the hull axis (body z).
    const double w_fluid = k.u * s + k.w * c;
    const double dw_fluid = k.du * s + k.dw * c;
    const double w_strip = pose.w - x * pose.q;
    const double dZ =
        sub.fraction * ocean::morison_strip_force(D, dx, w_fluid - w_strip, dw_fluid, morison, rho);
    L.morison.Z += dZ;
    L.morison.M += -x * dZ;
    const double a = M_PI * r * r * dx;
    volume += a;
    wet_volume += sub.fraction * a;
    u_water += sub.fraction * a * (k.u * c - k.w * s);
    w_water += sub.fraction * a * w_fluid;
    if (!calm) {
      // Along the axis: the wave's pressure gradient and the surge added
      // mass's share of the fluid's acceleration.
      const double du_axial = k.du * c - k.dw * s;
      L.axial_wave.X +=
          sub.fraction * ocean::axial_wave_inertia_force(D, dx, du_axial, ca_axial_, rho);
      // What the waves add: inertia, the change of drag and of buoyancy.
      const double still_drag =
          sub.fraction * ocean::morison_strip_force(D, dx, -w_strip, 0.0, morison, rho);
      const CircleSubmergence still = submerged_circle(r, depth);
      const double dB = B - rho_g * still.area * dx;
      const double dZw = (dZ - still_drag) - dB * c;
      L.wave_heave_force += dZw;
      L.wave_pitch_moment += -x * dZw + dB * s * P.axis_z;
      L.wave_surge_force += dB * s;
    }
  }
  L.axial_wave.M = P.axis_z * L.axial_wave.X;
  const double wet = volume > 0 ? wet_volume / volume : 0.0;
  L.hull_submerged_fraction = wet;
  if (wet_volume > 0) {
    u_water /= wet_volume;
    w_water /= wet_volume;
  }

  // Flow relative to the water at the hull: linear lift and damping (on
  // |u| so that damping stays damping in reverse), added-mass terms.
  const double u_r = pose.u - u_water, w_r = pose.w - w_water, q = pose.q;
  const double Lr = P.ref_length, half_rho_u = 0.5 * rho * std::abs(u_r) * wet;
  L.hull_lift.Z = half_rho_u * Lr * Lr * (P.Zw * w_r + P.Zq * Lr * q);
  L.hull_lift.M = half_rho_u * Lr * Lr * Lr * (P.Mw * w_r + P.Mq * Lr * q);
  const double da = (P.added_mass_heave - P.added_mass_surge) * wet;
  L.added_mass.X = -da * q * w_r;
  L.added_mass.Z = -da * u_r * q;
  L.added_mass.M = da * u_r * w_r;
  L.axial.X = -0.5 * rho * P.axial_cd * P.frontal_area * wet * u_r * std::abs(u_r);
  L.axial.M = P.axis_z * L.axial.X;
  if (!calm) {
    // The change of the axial drag that the water's motion makes.
    L.wave_surge_force +=
        L.axial.X + 0.5 * rho * P.axial_cd * P.frontal_area * wet * pose.u * std::abs(pose.u);
  }

  // Mast: buoyancy of the submerged length and its axial drag.
  {
    const ocean::PointKinematics& k = kin[n_strips_ + 2];
    const double length = P.mast_base_z - P.mast_top_z;
    const double base_depth = pose.depth - P.mast_x * s + P.mast_base_z * c;
    const double l =
        length > 0 ? submerged_strut(length, base_depth + k.eta, c, kMastSmoothing).length : 0.0;
    L.mast_submerged_length = l;
    const double zc = P.mast_base_z - 0.5 * l;
    const double B = rho_g * P.mast_section_area * l;
    add_buoyancy(B, P.mast_x, zc, &L.buoyancy);
    const double u_mast = pose.u + pose.q * zc - (k.u * c - k.w * s);
    const double X =
        -0.5 * rho * P.mast_axial_cd * P.mast_thickness * l * u_mast * std::abs(u_mast);
    L.axial.X += X;
    L.axial.M += zc * X;
    if (!calm) {
      const double l0 =
          length > 0 ? submerged_strut(length, base_depth, c, kMastSmoothing).length : 0.0;
      const double dB = B - rho_g * P.mast_section_area * l0;
      L.wave_heave_force += -dB * c;
      L.wave_pitch_moment += dB * (P.mast_x * c + zc * s);
      // The mast's Froude-Krylov force along the axis (a thin strut: its
      // own added mass along its chord is left out).
      const double Xw = rho * P.mast_section_area * l * (k.du * c - k.dw * s);
      L.axial_wave.X += Xw;
      L.axial_wave.M += zc * Xw;
      const double u_still = pose.u + pose.q * zc;
      const double X_still =
          -0.5 * rho * P.mast_axial_cd * P.mast_thickness * l * u_still * std::abs(u_still);
      L.wave_surge_force += dB * s + (X - X_still);
    }
  }

  // Elevators: relative flow at each fin, wetted over a depth band.
  for (int f = 0; f < 2; ++f) {
    const FinParams& fin = P.fins[f];
    const ocean::PointKinematics& k = kin[n_strips_ + f];
    const double depth = pose.depth - fin.x * s + fin.z * c;
    const double wetted = smooth_unit_clamp((depth + k.eta) / kFinWetBand + 0.5, 0.1);
    const double u_f = pose.u + pose.q * fin.z - (k.u * c - k.w * s);
    const double w_f = pose.w - pose.q * fin.x - (k.u * s + k.w * c);
    const FinForce F = fin_force(fin, fins[f], u_f, w_f, rho);
    L.fin_alpha[f] = F.alpha;
    L.fins[f].X = wetted * F.X;
    L.fins[f].Z = wetted * F.Z;
    L.fins[f].M = fin.z * L.fins[f].X - fin.x * L.fins[f].Z;
  }

  L.total = L.buoyancy;
  L.total += L.morison;
  L.total += L.hull_lift;
  L.total += L.added_mass;
  L.total += L.axial;
  if (apply_axial_wave_) L.total += L.axial_wave;
  L.total += L.fins[0];
  L.total += L.fins[1];
  L.wave_surge_force += L.axial_wave.X;
  return L;
}

void Hydrodynamics::apply(const mjModel* m, mjData* d) {
  const VehicleParams& P = params_;
  MujocoHullCoordinates hc;
  for (int i = 0; i < 3; ++i) {
    hc.qpos[i] = d->qpos[P.qpos_surge + i];
    hc.qvel[i] = d->qvel[P.dof_surge + i];
  }
  const SnamePose pose = sname_from_mujoco(hc);
  const double fins[2] = {fin_deflection_from_hinge(d->qpos[P.fins[0].joint_qpos]),
                          fin_deflection_from_hinge(d->qpos[P.fins[1].joint_qpos])};
  last_ = loads(d->time, pose, fins);
  double q[3];
  generalized_force_from_body_wrench(last_.total, pose.pitch, q);
  d->qfrc_passive[P.dof_surge] += q[0];
  d->qfrc_passive[P.dof_heave] += q[1];
  d->qfrc_passive[P.dof_pitch] += q[2];
}

}  // namespace auvdive::physics
