// An augmented state observer that estimates the wave load as an unmeasured
// input disturbance (offset-free predictive control: the disturbance model
// in the observer, its estimate in the prediction).
//
// The disturbance d = [a_w, a_q] is a heave and a pitch acceleration
// (m/s^2, rad/s^2) entering the w and q rows as the physical wave-load
// mapping does (src/plant/paper_plant.h: force over mass, moment over
// inertia):
//
//   x(k+1) = A x(k) + g(x(k)) + B u(k) + Bd d(k),   Bd = Ts [I2; 0]
//   y(k)   = C x(k) + v(k)
//
// and d is the output of a small linear model with state s, per channel:
//
//   constant: d = b,            b(k+1) = b(k) + noise          (1 state)
//   wave:     d = b + p',       b as above, and (p, p') a damped
//             resonator p'' + 2 zeta wn p' + wn^2 p = noise at the wave's
//             encounter frequency wn, discretized exactly     (3 states);
//             its output is the rate p', a band-pass with no gain at zero
//             frequency, so a constant load is the bias's alone
//
// The augmented state xa = [x; b_w, b_q; p_w, p_w', p_q, p_q'] (4 + 2 or
// 4 + 6) is estimated by a steady-state Kalman filter of the linear part
// (A, Bd, the disturbance model, C) with the nonlinear g added to the time
// update (as the paper's ROSO does with its model):
//
//   update:   xa+ = xa- + L (y - Ca xa-)
//   predict:  xa-(k+1) = Aa xa+(k) + [g(x+(k)); 0] + [B u(k); 0]
//
// L = P Ca' (Ca P Ca' + R)^-1 with P the stabilizing solution of the
// filter's discrete algebraic Riccati equation (structured doubling). The
// design is accepted only if the Riccati residual is small and the error
// dynamics of the linear part, e(k+1) = Aa (I - L Ca) e(k), have every
// eigenvalue strictly inside the unit circle (design_disturbance_observer
// checks both and says which failed).
#pragma once

#include <string>

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

// The disturbance model of the observer and the prediction (the scenario's
// controller.disturbance.model: "none", "constant", "wave").
enum class DisturbanceModel { kNone, kConstant, kWave };

struct DisturbanceObserverConfig {
  DisturbanceModel disturbance = DisturbanceModel::kNone;
  DiveModel model;  // the prediction model (filled by the run)
  // The resonator (wave): natural frequency [rad/s] and damping ratio. The
  // default is the peak encounter frequency of the paper's sea (Pierson-
  // Moskowitz peak period 7.5 s, w0 = 0.838 rad/s) met 45 deg off a
  // following sea at 1.832 m/s: w0 - w0^2 U cos(45 deg) / 9.81.
  double wave_frequency = 0.745;
  double wave_damping = 0.1;
  // Kalman design weights, standard deviations per sample: of the model
  // error on w [m/s] and q [rad/s] (z and theta get this times Ts), of the
  // bias's random walk [m/s^2 or rad/s^2], of the resonator's drive (on
  // its rate), and of the measurement noise [m, rad].
  double state_noise = 1e-3;
  double bias_noise = 1e-3;
  double wave_noise = 2e-2;
  double depth_noise = 0.01;
  double pitch_noise = 0.1 * M_PI / 180.0;
  // The pitch channel's bias and resonator noise relative to the heave
  // channel's (the wave's pitch acceleration is smaller than its heave one).
  double pitch_channel_scale = 1.0;
  // How far the prediction uses the forecast [s]: the disturbance is taken
  // as zero beyond it (0: over the whole horizon).
  double forecast_time = 0.0;
};

// The name a scenario uses ("none", "constant", "wave").
const char* disturbance_model_name(DisturbanceModel model);

// Disturbance states per channel: 0 (none), 1 (constant) or 3 (wave).
int disturbance_states_per_channel(DisturbanceModel model);

// The augmented linear model and its steady-state Kalman gain.
struct DisturbanceObserverDesign {
  Eigen::MatrixXd Aa;             // (4 + nd) square: [A, Bd H; 0, Ad]
  Eigen::MatrixXd Ba;             // (4 + nd) x 2: [B; 0]
  Eigen::MatrixXd Ca;             // 2 x (4 + nd): [C, 0]
  Eigen::MatrixXd Ad;             // nd square: the disturbance model
  Eigen::MatrixXd H;              // 2 x nd: d = H s
  Eigen::MatrixXd Bd;             // 4 x 2: Ts [I2; 0]
  Eigen::MatrixXd Q;              // process noise covariance of the design
  Eigen::MatrixXd R;              // measurement noise covariance
  Eigen::MatrixXd P;              // prior error covariance (the Riccati solution)
  Eigen::MatrixXd L;              // filter gain (4 + nd) x 2
  double riccati_residual = 0.0;  // |P - Riccati(P)| / (1 + |P|), max norm
  double spectral_radius = 0.0;   // of Aa (I - L Ca)
  int doubling_iterations = 0;
};

// Builds the augmented model and designs its gain. Throws
// std::invalid_argument naming the field of a bad configuration (kNone,
// non-finite or non-positive weights or frequency, a damping outside
// (0, 1)), std::runtime_error if the Riccati iteration does not converge
// or the error dynamics are not stable.
DisturbanceObserverDesign design_disturbance_observer(const DisturbanceObserverConfig& config);

class DisturbanceObserver {
 public:
  // Designs the gain (see design_disturbance_observer for what it throws).
  explicit DisturbanceObserver(const DisturbanceObserverConfig& config);

  // Restart from the state estimate x0 and the disturbance model's state
  // s0 (2 or 6 entries; empty: no disturbance). Throws std::invalid_argument
  // for an s0 of another size.
  void reset(const Vector4& x0, const Eigen::VectorXd& s0 = Eigen::VectorXd());
  // The measurement update with y(k); returns the filtered state estimate.
  Vector4 update(const Vector2& y);
  // The time update with the input u(k) applied over [k, k+1).
  void predict(const Vector2& u);

  // The filtered augmented estimate and its parts.
  const Eigen::VectorXd& augmented_estimate() const { return xa_; }
  Vector4 state_estimate() const { return xa_.head<4>(); }
  // The disturbance d(k) = H s(k) [m/s^2, rad/s^2].
  Vector2 disturbance_estimate() const;
  // The state increments Bd d(k + i), i = 0 .. steps - 1, of the
  // disturbance model run forward from the current estimate, as the
  // columns of `increments` (4 x steps, resized if needed); zero from
  // i Ts >= forecast_time on when that is positive.
  void forecast_increments(int steps, Eigen::Matrix<double, 4, Eigen::Dynamic>* increments) const;

  const DisturbanceObserverDesign& design() const { return design_; }
  const DisturbanceObserverConfig& config() const { return cfg_; }

 private:
  DisturbanceObserverConfig cfg_;
  DisturbanceObserverDesign design_;
  Eigen::VectorXd xa_;
  Eigen::VectorXd scratch_;
};

}  // namespace auvdive
