#include "controllers/mpc/horizon.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace auvdive {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("predictive controller: " + what);
}

}  // namespace

void validate_prediction_settings(const char* who, const DiveModel& m, double period,
                                  double soft_penalty) {
  const std::string w = std::string(who) + ": ";
  if (!m.A.allFinite() || !m.B.allFinite() || !m.C.allFinite() || !m.g_coef.allFinite()) {
    throw std::invalid_argument(w + "the prediction model is not finite");
  }
  if (!(std::abs(m.Ts - period) <= 1e-9 * period)) {
    throw std::invalid_argument(w + "the model's Ts (" + std::to_string(m.Ts) +
                                " s) must equal the control period (" + std::to_string(period) +
                                " s)");
  }
  if (!std::isfinite(soft_penalty) || !(soft_penalty > 0.0)) {
    throw std::invalid_argument(w + "soft_penalty must be finite and positive");
  }
}

void validate_horizon(const HorizonSpec& s) {
  require(s.horizon >= 1, "horizon must be at least 1 (got " + std::to_string(s.horizon) + ")");
  require(
      s.control_horizon >= 1 && s.control_horizon <= s.horizon,
      "control_horizon must be in [1, horizon] (got " + std::to_string(s.control_horizon) + ")");
  require(std::isfinite(s.output_weight) && s.output_weight >= 0.0,
          "output_weight must be finite and >= 0");
  require(std::isfinite(s.input_weight) && s.input_weight > 0.0,
          "input_weight must be finite and > 0 (it keeps E positive definite)");
  require(std::isfinite(s.period) && s.period > 0.0, "period must be positive");
  require(s.actuator.bow_limit > 0.0 && s.actuator.stern_limit > 0.0,
          "elevator limits must be positive");
  require(s.actuator.rate_limit > 0.0, "elevator rate limit must be positive");
  require(s.outputs.pitch_limit > 0.0, "pitch_limit must be positive");
  require(std::isfinite(s.outputs.depth_min) && std::isfinite(s.outputs.depth_max) &&
              s.outputs.depth_min < s.outputs.depth_max,
          "depth_min must be below depth_max");
}

void stack_reference(const HorizonSpec& s, const ReferenceFn& reference, double t,
                     Eigen::Ref<Eigen::VectorXd> y_ref) {
  if (!reference) throw std::invalid_argument("predictive controller: no reference given");
  for (int i = 0; i < s.horizon; ++i) {
    y_ref.segment<2>(2 * i) = reference(t + (i + 1) * s.period);
  }
}

void stack_output_bounds(const HorizonSpec& s, Eigen::Ref<Eigen::VectorXd> y_min,
                         Eigen::Ref<Eigen::VectorXd> y_max) {
  for (int i = 0; i < s.horizon; ++i) {
    y_min[2 * i] = s.outputs.depth_min;
    y_max[2 * i] = s.outputs.depth_max;
    y_min[2 * i + 1] = -s.outputs.pitch_limit;
    y_max[2 * i + 1] = s.outputs.pitch_limit;
  }
}

int num_input_rows(const HorizonSpec& s) {
  return 8 * s.control_horizon;
}

void input_constraint_matrix(const HorizonSpec& s, Eigen::Ref<Eigen::MatrixXd> M) {
  M.setZero();
  for (int i = 0; i < s.control_horizon; ++i) {
    for (int e = 0; e < 2; ++e) {
      const int row = 8 * i + 4 * e;
      // u_e(k+i) is the sum of moves 0..i of elevator e.
      for (int j = 0; j <= i; ++j) {
        M(row, 2 * j + e) = 1.0;
        M(row + 1, 2 * j + e) = -1.0;
      }
      M(row + 2, 2 * i + e) = 1.0;
      M(row + 3, 2 * i + e) = -1.0;
    }
  }
}

void input_constraint_bounds(const HorizonSpec& s, const Vector2& u_prev,
                             Eigen::Ref<Eigen::VectorXd> gamma) {
  const Vector2 limit = s.actuator.deflection_limit();
  const double du = s.move_limit();
  for (int i = 0; i < s.control_horizon; ++i) {
    for (int e = 0; e < 2; ++e) {
      const int row = 8 * i + 4 * e;
      gamma[row] = limit[e] - u_prev[e];
      gamma[row + 1] = limit[e] + u_prev[e];
      gamma[row + 2] = du;
      gamma[row + 3] = du;
    }
  }
}

bool input_bounds_feasible(const HorizonSpec& s, const Vector2& u_prev) {
  const Vector2 limit = s.actuator.deflection_limit();
  const double du = s.move_limit();
  for (int e = 0; e < 2; ++e) {
    if (!(std::abs(u_prev[e]) <= limit[e] + du)) return false;
  }
  return true;
}

Vector2 safe_input(const HorizonSpec& s, const Vector2& u_prev, const Vector2& target) {
  const Vector2 limit = s.actuator.deflection_limit();
  const double du = s.move_limit();
  Vector2 u;
  for (int e = 0; e < 2; ++e) {
    const double goal = std::clamp(target[e], -limit[e], limit[e]);
    u[e] = u_prev[e] + std::clamp(goal - u_prev[e], -du, du);
  }
  return u;
}

double tracking_cost(const HorizonSpec& s, const Eigen::Ref<const Eigen::VectorXd>& Y,
                     const Eigen::Ref<const Eigen::VectorXd>& y_ref,
                     const Eigen::Ref<const Eigen::VectorXd>& dU) {
  return s.output_weight * (Y - y_ref).squaredNorm() + s.input_weight * dU.squaredNorm();
}

}  // namespace auvdive
