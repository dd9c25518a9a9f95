#include "src/physics/identify.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "src/physics/mujoco_plant.h"
#include "src/physics/mujoco_plant_6dof.h"

namespace auvdive::physics {

namespace {

// The excitation of a fit: each variable alone at +amp and -amp, then
// `random_runs` combinations uniform in [-amp, amp] from the seed.
template <int N>
std::vector<Eigen::Matrix<double, N, 1>> excitation_design(const double (&amp)[N], int random_runs,
                                                           std::uint64_t seed) {
  std::vector<Eigen::Matrix<double, N, 1>> design;
  for (int i = 0; i < N; ++i) {
    for (double sign : {1.0, -1.0}) {
      Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Zero();
      v[i] = sign * amp[i];
      design.push_back(v);
    }
  }
  std::mt19937_64 rng(seed);
  auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
  for (int r = 0; r < random_runs; ++r) {
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = unit() * amp[i];
    design.push_back(v);
  }
  return design;
}

// The fit on either plant (the vertical-plane one or the 6-DOF one, whose
// lateral motion stays zero: the hull is symmetric and the rudder held at
// zero).
template <typename PlantT>
IdentifiedModel identify_on(PlantT& plant, const IdentifyOptions& opt) {
  // Operating point: level at the depth, elevators at zero.
  const Vector4 x0(0.0, 0.0, opt.depth, 0.0);
  auto run = [&](const Vector4& dx, const Vector2& du) -> Vector4 {
    plant.reset(x0 + dx);
    plant.set_pose(pose_from_state(x0 + dx, opt.speed), du);
    if (!plant.advance(du, opt.Ts)) {
      throw std::runtime_error("identify: MuJoCo run failed: " + plant.failure());
    }
    return plant.state();
  };

  // One-at-a-time +- runs, then random combinations.
  const double amp[6] = {opt.amp_w, opt.amp_q, opt.amp_z, opt.amp_theta, opt.amp_fin, opt.amp_fin};
  const auto design = excitation_design(amp, opt.random_runs, opt.seed);

  // Least squares for [A B c] in x(k+1) = A x + B u + c (deviations).
  const int n = static_cast<int>(design.size()) + 1;
  Eigen::MatrixXd Phi(n, 7), Y(n, 4);
  for (int r = 0; r < n; ++r) {
    Eigen::Matrix<double, 6, 1> v = r == 0 ? Eigen::Matrix<double, 6, 1>::Zero() : design[r - 1];
    const Vector4 dx = v.head<4>();
    const Vector2 du = v.tail<2>();
    const Vector4 x1 = run(dx, du);
    Phi.row(r) << dx.transpose(), du.transpose(), 1.0;
    Y.row(r) = (x1 - x0).transpose();
  }
  const Eigen::MatrixXd theta = Phi.colPivHouseholderQr().solve(Y);  // 7 x 4
  IdentifiedModel out;
  out.runs = n;
  out.A_flow = theta.topRows(4).transpose();
  out.B_flow = theta.middleRows(4, 2).transpose();
  out.drift = theta.row(6).transpose();
  out.fit_residual_rms = std::sqrt((Phi * theta - Y).squaredNorm() / (4.0 * n));

  // Continuous-time matrices of the exact discretization.
  out.Ac = out.A_flow.log() / opt.Ts;
  Matrix4 phi = Matrix4::Zero(), term = Matrix4::Identity() * opt.Ts;
  for (int k = 1; k < 20; ++k) {
    phi += term;
    term = term * out.Ac * opt.Ts / static_cast<double>(k + 1);
  }
  out.Bc = phi.colPivHouseholderQr().solve(out.B_flow);
  out.A_euler = Matrix4::Identity() + opt.Ts * out.Ac;
  out.B_euler = opt.Ts * out.Bc;
  return out;
}

}  // namespace

IdentifiedModel identify_dive_model(const IdentifyOptions& opt) {
  MujocoPlantConfig cfg;
  cfg.model_path = opt.model_path;
  cfg.speed = opt.speed;
  cfg.step.timestep = opt.timestep;
  cfg.step.integrator = opt.integrator;
  cfg.step.wave_update_period = 0.0;
  cfg.perturb = opt.perturb;
  // The fins are placed at their perturbed angle, not slewed there.
  cfg.limits.rate_limit = 1e6;
  if (mjcf_is_six_dof(opt.model_path)) {
    MujocoPlant6dof plant(cfg);
    plant.set_heading_hold(false);
    plant.set_rudder_command(0.0);
    return identify_on(plant, opt);
  }
  MujocoPlant plant(cfg);
  return identify_on(plant, opt);
}

IdentifiedLateral identify_lateral_model(const IdentifyOptions& opt) {
  if (!mjcf_is_six_dof(opt.model_path)) {
    throw std::invalid_argument(opt.model_path +
                                ": not a 6-DOF model (no sway, yaw and roll joints): no lateral "
                                "plane to identify");
  }
  MujocoPlantConfig cfg;
  cfg.model_path = opt.model_path;
  cfg.speed = opt.speed;
  cfg.step.timestep = opt.timestep;
  cfg.step.integrator = opt.integrator;
  cfg.step.wave_update_period = 0.0;
  cfg.perturb = opt.perturb;
  cfg.limits.rate_limit = 1e6;
  cfg.rudder.rate_limit = 1e6;
  MujocoPlant6dof plant(cfg);
  plant.set_heading_hold(false);
  const double amp[5] = {opt.amp_w, 0.01, opt.amp_q, opt.amp_theta, opt.amp_fin};
  auto lateral = [](const Pose6& p) { return Eigen::Vector4d(p.v, p.p, p.r, p.roll); };
  auto run = [&](const Eigen::Matrix<double, 5, 1>& v) -> Eigen::Vector4d {
    plant.reset(Vector4(0.0, 0.0, opt.depth, 0.0));
    Pose6 p = plant.pose();
    p.v = v[0];
    p.p = v[1];
    p.r = v[2];
    p.roll = v[3];
    plant.set_pose(p, Vector2::Zero(), v[4]);
    if (!plant.advance(Vector2::Zero(), opt.Ts)) {
      throw std::runtime_error("identify: MuJoCo run failed: " + plant.failure());
    }
    return lateral(plant.pose());
  };
  const auto design = excitation_design(amp, opt.random_runs, opt.seed);
  const int n = static_cast<int>(design.size()) + 1;
  Eigen::MatrixXd Phi(n, 6), Y(n, 4);
  for (int r = 0; r < n; ++r) {
    const Eigen::Matrix<double, 5, 1> v =
        r == 0 ? Eigen::Matrix<double, 5, 1>::Zero() : design[r - 1];
    const Eigen::Vector4d x1 = run(v);
    Phi.row(r) << v.transpose(), 1.0;
    Y.row(r) = (x1 - v.head<4>()).transpose();
  }
  const Eigen::MatrixXd theta = Phi.colPivHouseholderQr().solve(Y);  // 6 x 4
  IdentifiedLateral out;
  out.runs = n;
  const Matrix4 A = Matrix4::Identity() + theta.topRows(4).transpose();
  const Eigen::Vector4d B = theta.row(4).transpose();
  out.drift = theta.row(5).transpose();
  out.fit_residual_rms = std::sqrt((Phi * theta - Y).squaredNorm() / (4.0 * n));
  out.Ac = A.log() / opt.Ts;
  Matrix4 phi = Matrix4::Zero(), term = Matrix4::Identity() * opt.Ts;
  for (int k = 1; k < 20; ++k) {
    phi += term;
    term = term * out.Ac * opt.Ts / static_cast<double>(k + 1);
  }
  out.Bc = phi.colPivHouseholderQr().solve(B);
  return out;
}

Eigen::MatrixXd relative_errors(const Eigen::MatrixXd& identified, const Eigen::MatrixXd& paper,
                                double threshold) {
  Eigen::MatrixXd e(paper.rows(), paper.cols());
  for (int i = 0; i < paper.rows(); ++i) {
    for (int j = 0; j < paper.cols(); ++j) {
      e(i, j) = std::abs(paper(i, j)) >= threshold
                    ? std::abs(identified(i, j) - paper(i, j)) / std::abs(paper(i, j))
                    : std::numeric_limits<double>::quiet_NaN();
    }
  }
  return e;
}

}  // namespace auvdive::physics
