// What a tracking predictive controller over a finite horizon asks for,
// whatever it predicts with: the reference preview, the weights of the
// paper's cost (Eq. 21) and the bounds of Eq. 17-19. PC-NMOL
// (controllers/mpc/pc_nmol.h) turns these into one QP with its condensed
// linear prediction; a nonlinear controller (NPC) can evaluate the same
// cost and bounds on its own prediction.
//
// Stacking conventions (shared by every user):
//   outputs  Y  = [y(k+1); ...; y(k+Np)],      y = [depth, pitch]
//   moves    dU = [du(k); ...; du(k+Nu-1)],    du = [bow, stern]
//   inputs   u(k+i) = u(k-1) + du(k) + ... + du(k+i), held after i = Nu-1
#pragma once

#include "controllers/interfaces.h"
#include "controllers/mpc/qp.h"

namespace auvdive {

// The one home of these settings: PcNmolConfig and NpcConfig hold one.
struct HorizonSpec {
  int horizon = 30;            // Np: predicted steps
  int control_horizon = 2;     // Nu: free moves (1 <= Nu <= Np)
  double output_weight = 1.0;  // Q = output_weight * I on the stacked outputs
  double input_weight = 10.0;  // R = input_weight * I on the stacked moves
  ActuatorLimits actuator;     // deflection and rate bounds (hard)
  OutputLimits outputs;        // depth and pitch bounds
  double period = 0.1;         // Ts [s]

  int num_outputs() const { return 2 * horizon; }
  int num_moves() const { return 2 * control_horizon; }
  // The largest elevator change in one period [rad].
  double move_limit() const { return actuator.rate_limit * period; }
};

// Throws std::invalid_argument naming the offending field.
void validate_horizon(const HorizonSpec& spec);

// What every predictive controller checks of its prediction model: finite
// matrices, Ts equal to the control period, a finite positive soft-bound
// penalty. Throws std::invalid_argument prefixed by `who` ("npc: ...").
void validate_prediction_settings(const char* who, const DiveModel& model, double period,
                                  double soft_penalty);

// y_ref[2i..2i+1] = reference(t + (i+1) Ts), i = 0..Np-1: the preview that
// goes with Y. Throws std::invalid_argument if the reference is empty.
void stack_reference(const HorizonSpec& spec, const ReferenceFn& reference, double t,
                     Eigen::Ref<Eigen::VectorXd> y_ref);

// The bounds of Eq. 19 per predicted output (size 2 Np each):
// depth in [depth_min, depth_max], pitch in [-pitch_limit, pitch_limit].
void stack_output_bounds(const HorizonSpec& spec, Eigen::Ref<Eigen::VectorXd> y_min,
                         Eigen::Ref<Eigen::VectorXd> y_max);

// The deflection bounds (Eq. 17) on u(k..k+Nu-1) and the rate bounds
// (Eq. 18) on every move, as rows of M dU <= gamma. There are
// num_input_rows() of them, 8 per move in the order
//   u_e <= limit_e,  -u_e <= limit_e,  du_e <= move_limit,  -du_e <= move_limit
// for e = bow, stern. M depends on Nu only; gamma on u(k-1).
int num_input_rows(const HorizonSpec& spec);
void input_constraint_matrix(const HorizonSpec& spec, Eigen::Ref<Eigen::MatrixXd> M);
void input_constraint_bounds(const HorizonSpec& spec, const Vector2& u_prev,
                             Eigen::Ref<Eigen::VectorXd> gamma);

// Whether some plan meets the deflection and rate bounds from u(k-1) (it
// does unless u(k-1) lies beyond a limit by more than one move).
bool input_bounds_feasible(const HorizonSpec& spec, const Vector2& u_prev);

// The input closest to `target` that one rate-limited move from u(k-1) can
// reach, moving toward the deflection limits when u(k-1) is outside them.
Vector2 safe_input(const HorizonSpec& spec, const Vector2& u_prev, const Vector2& target);

// The cost of Eq. 21 without the 1/2 E, F split:
//   output_weight |Y - Y_ref|^2 + input_weight |dU|^2.
double tracking_cost(const HorizonSpec& spec, const Eigen::Ref<const Eigen::VectorXd>& Y,
                     const Eigen::Ref<const Eigen::VectorXd>& y_ref,
                     const Eigen::Ref<const Eigen::VectorXd>& dU);

}  // namespace auvdive
