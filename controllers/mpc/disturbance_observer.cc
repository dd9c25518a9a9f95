#include "controllers/mpc/disturbance_observer.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "controllers/dive_model/lqg_bound.h"

namespace auvdive {
namespace {

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(std::string("disturbance observer: ") + field +
                                " must be finite and positive");
  }
}

// The exact discretization over Ts of p'' + 2 zeta wn p' + wn^2 p = 0.
Matrix2 resonator_transition(double wn, double zeta, double Ts) {
  const double sigma = zeta * wn, wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double decay = std::exp(-sigma * Ts), c = std::cos(wd * Ts), s = std::sin(wd * Ts);
  Matrix2 phi;
  phi << c + sigma / wd * s, s / wd, -wn * wn / wd * s, c - sigma / wd * s;
  return decay * phi;
}

// One step of the filter's Riccati map: A P A' - A P C' (C P C' + R)^-1 C P A' + Q.
Eigen::MatrixXd riccati_step(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd S = C * P * C.transpose() + R;
  const Eigen::MatrixXd K = A * P * C.transpose() * S.inverse();
  return A * P * A.transpose() - K * C * P * A.transpose() + Q;
}

}  // namespace

const char* disturbance_model_name(DisturbanceModel model) {
  switch (model) {
    case DisturbanceModel::kNone:
      return "none";
    case DisturbanceModel::kConstant:
      return "constant";
    case DisturbanceModel::kWave:
      return "wave";
  }
  return "?";
}

int disturbance_states_per_channel(DisturbanceModel model) {
  switch (model) {
    case DisturbanceModel::kNone:
      return 0;
    case DisturbanceModel::kConstant:
      return 1;
    case DisturbanceModel::kWave:
      return 3;
  }
  return 0;
}

DisturbanceObserverDesign design_disturbance_observer(const DisturbanceObserverConfig& c) {
  if (c.disturbance == DisturbanceModel::kNone) {
    throw std::invalid_argument("disturbance observer: the disturbance model is none");
  }
  const DiveModel& m = c.model;
  if (!m.A.allFinite() || !m.B.allFinite() || !m.C.allFinite()) {
    throw std::invalid_argument("disturbance observer: the model is not finite");
  }
  require_positive(m.Ts, "the model's Ts");
  require_positive(c.state_noise, "state_noise");
  require_positive(c.bias_noise, "bias_noise");
  require_positive(c.depth_noise, "depth_noise");
  require_positive(c.pitch_noise, "pitch_noise");
  require_positive(c.pitch_channel_scale, "pitch_channel_scale");
  if (!std::isfinite(c.forecast_time) || c.forecast_time < 0.0) {
    throw std::invalid_argument("disturbance observer: forecast_time must be finite and >= 0");
  }
  const bool wave = c.disturbance == DisturbanceModel::kWave;
  if (wave) {
    require_positive(c.wave_frequency, "wave_frequency");
    require_positive(c.wave_noise, "wave_noise");
    if (!(c.wave_damping > 0.0 && c.wave_damping < 1.0)) {
      throw std::invalid_argument("disturbance observer: wave_damping must be in (0, 1)");
    }
  }

  DisturbanceObserverDesign d;
  const int nd = 2 * disturbance_states_per_channel(c.disturbance), n = 4 + nd;
  const double Ts = m.Ts;
  d.Bd = Eigen::MatrixXd::Zero(4, 2);
  d.Bd(kHeaveVel, 0) = Ts;
  d.Bd(kPitchRate, 1) = Ts;
  d.Ad = Eigen::MatrixXd::Identity(nd, nd);
  d.H = Eigen::MatrixXd::Zero(2, nd);
  d.H.leftCols(2).setIdentity();  // the biases
  if (wave) {
    const Matrix2 phi = resonator_transition(c.wave_frequency, c.wave_damping, Ts);
    for (int ch = 0; ch < 2; ++ch) {
      d.Ad.block<2, 2>(2 + 2 * ch, 2 + 2 * ch) = phi;
      // the resonator's rate: a band-pass output with no gain at zero
      // frequency, so a constant load is the bias's alone (with the
      // position, of DC gain 1/wn^2 per unit drive, a constant load split
      // between the two and decayed as a slow oscillation)
      d.H(ch, 2 + 2 * ch + 1) = 1.0;
    }
  }
  d.Aa = Eigen::MatrixXd::Zero(n, n);
  d.Aa.topLeftCorner(4, 4) = m.A;
  d.Aa.topRightCorner(4, nd) = d.Bd * d.H;
  d.Aa.bottomRightCorner(nd, nd) = d.Ad;
  d.Ba = Eigen::MatrixXd::Zero(n, 2);
  d.Ba.topRows(4) = m.B;
  d.Ca = Eigen::MatrixXd::Zero(2, n);
  d.Ca.leftCols(4) = m.C;

  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  const double sx = c.state_noise * c.state_noise;
  q << sx, sx, sx * Ts * Ts, sx * Ts * Ts, Eigen::VectorXd::Zero(nd);
  const double k2 = c.pitch_channel_scale * c.pitch_channel_scale;
  q[4] = c.bias_noise * c.bias_noise;
  q[5] = k2 * c.bias_noise * c.bias_noise;
  if (wave) {
    q[4 + 3] = c.wave_noise * c.wave_noise;  // on the resonators' rates
    q[4 + 5] = k2 * c.wave_noise * c.wave_noise;
  }
  d.Q = q.asDiagonal();
  d.R = Eigen::Vector2d(c.depth_noise * c.depth_noise, c.pitch_noise * c.pitch_noise).asDiagonal();

  // The filter's Riccati equation is the control one of the dual pair (Aa', Ca').
  RiccatiSolution riccati;
  try {
    riccati = solve_dare(d.Aa.transpose(), d.Ca.transpose(), d.Q, d.R, 1e-13, 100);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("disturbance observer: ") + e.what());
  }
  d.doubling_iterations = riccati.iterations;
  d.P = 0.5 * (riccati.X + riccati.X.transpose());
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  d.riccati_residual = (d.P - riccati_step(d.Aa, d.Ca, d.Q, d.R, d.P)).cwiseAbs().maxCoeff() /
                       (1.0 + d.P.cwiseAbs().maxCoeff());
  if (!(d.riccati_residual < 1e-8)) {
    throw std::runtime_error("disturbance observer: the Riccati residual is " +
                             std::to_string(d.riccati_residual));
  }
  const Eigen::MatrixXd S = d.Ca * d.P * d.Ca.transpose() + d.R;
  d.L = d.P * d.Ca.transpose() * S.inverse();
  const Eigen::MatrixXd error = d.Aa * (I - d.L * d.Ca);
  d.spectral_radius = error.eigenvalues().cwiseAbs().maxCoeff();
  if (!(d.spectral_radius < 1.0)) {
    throw std::runtime_error(
        "disturbance observer: the error dynamics are not stable (spectral "
        "radius " +
        std::to_string(d.spectral_radius) + ")");
  }
  return d;
}

DisturbanceObserver::DisturbanceObserver(const DisturbanceObserverConfig& config)
    : cfg_(config), design_(design_disturbance_observer(config)) {
  xa_.setZero(design_.Aa.rows());
  scratch_.setZero(design_.Aa.rows());
}

void DisturbanceObserver::reset(const Vector4& x0, const Eigen::VectorXd& s0) {
  const Eigen::Index nd = xa_.size() - 4;
  if (s0.size() != 0 && s0.size() != nd) {
    throw std::invalid_argument("disturbance observer: the disturbance state has " +
                                std::to_string(s0.size()) + " entries, expected " +
                                std::to_string(nd));
  }
  xa_.setZero();
  xa_.head<4>() = x0;
  if (s0.size() != 0) xa_.tail(nd) = s0;
}

Vector4 DisturbanceObserver::update(const Vector2& y) {
  const Vector2 innovation = y - design_.Ca.leftCols<4>() * xa_.head<4>();
  xa_.noalias() += design_.L * innovation;
  return xa_.head<4>();
}

void DisturbanceObserver::predict(const Vector2& u) {
  scratch_.noalias() = design_.Aa * xa_;
  scratch_.noalias() += design_.Ba * u;
  scratch_.head<4>() += cfg_.model.g(xa_.head<4>());
  xa_.swap(scratch_);
}

Vector2 DisturbanceObserver::disturbance_estimate() const {
  const int nd = static_cast<int>(xa_.size()) - 4;
  return design_.H * xa_.tail(nd);
}

void DisturbanceObserver::forecast_increments(
    int steps, Eigen::Matrix<double, 4, Eigen::Dynamic>* increments) const {
  const int nd = static_cast<int>(xa_.size()) - 4;
  increments->resize(4, steps);
  Eigen::VectorXd s = xa_.tail(nd);
  const double Ts = cfg_.model.Ts;
  for (int i = 0; i < steps; ++i) {
    if (cfg_.forecast_time > 0.0 && i * Ts >= cfg_.forecast_time - 1e-9 * Ts) {
      increments->rightCols(steps - i).setZero();
      break;
    }
    increments->col(i).noalias() = design_.Bd * (design_.H * s);
    if (i + 1 < steps) s = design_.Ad * s;
  }
}

}  // namespace auvdive
