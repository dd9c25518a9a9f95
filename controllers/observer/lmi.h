// Observer gains from the LMI of Theorem 1 (Yao, Yang & Peng 2017, Eq. 5),
// solved as semidefinite programs with CSDP (controllers/observer/sdp.h).
//
// ROSO (reduced order). With z = T x, T = [C_perp; C], the error of the
// unmeasured coordinates e = z1_hat - z1 obeys (paper Eq. 4)
//
//   e(k+1) = (A11 - G A21) e + (C_perp - G C) dg + (G D2 - D1) w,
//
// dg = g(x_hat) - g(x), |dg| <= Lg |x_hat - x|. If P > 0, Y = P G, eps > 0
// and gamma satisfy the 12 x 12 LMI (5) (blocks 2, 2, 4, 2, 2)
//
//   [ -P  P A1 - Y A2       Y C2 - P C1     Y D2 - P D1  0 ]
//   [  *  -P + eps Lg^2 I   0               0            I ]
//   [  *   *               -eps lmin(T'T) I 0            0 ]  <= 0
//   [  *   *                *              -gamma I      0 ]
//   [  *   *                *               *      -gamma I]
//
// (A1 = A11, A2 = A21, C1 = -C_perp, C2 = -C), then ||e||_2 <= gamma ||w||_2
// from a zero initial error, and G = P^-1 Y.
//
// FOSO (full order, Sundarapandian 2002): x_hat(k+1) = A x_hat + g(x_hat)
// + B u + L (y - C x_hat), error e = x_hat - x (all four states),
// e(k+1) = (A - L C) e + dg - D w, |dg| <= Lg |e|. The same argument with
// Y = P L gives the analogous 18 x 18 LMI (blocks 4, 4, 4, 2, 4)
//
//   [ -P  P A - Y C         P      -P D     0 ]
//   [  *  -P + eps Lg^2 I   0       0       I ]
//   [  *   *               -eps I   0       0 ]  <= 0
//   [  *   *                *      -gamma I 0 ]
//   [  *   *                *       *  -gamma I]
//
// Numerics (documented decisions):
// - The disturbance is scaled internally by s = ||D||_2 (the paper's D is
//   1e-4): the SDP is solved for D/s and mapped back exactly by the
//   congruence diag(I, I, I, s I, s I) / s, i.e. P = P_s / s, Y = Y_s / s,
//   eps = eps_s / s, gamma = s gamma_s. Every returned design is checked
//   afterwards on the unscaled LMI with Eigen.
// - Strictness: the scaled LMI is required to be <= -margin I.
// - Two SDPs: first the largest feasibility margin t (min t, LMI <= t I,
//   with P, eps and gamma bounded), which is always strictly feasible and so
//   decides feasibility reliably (infeasible iff t* >= -margin) and is the
//   answer of the fixed-gamma form; then, when gamma is free, min gamma with
//   LMI <= -margin I.
// - The check: the returned unscaled LMI matrix M is equilibrated by the
//   diagonal congruence S M S, S = diag(1/sqrt|M_ii|) (same inertia), and its
//   largest eigenvalue must be negative (lmi_max_eigenvalue).
// - Search box (scaled units): eps <= p_bound / Lg^2 (implied anyway by
//   -P + eps Lg^2 I < 0) and gamma <= 1e6; t >= -2 p_bound.
// - Normalization: the scaled P is bounded, P_s <= p_bound I. With the
//   paper's D (D1 = D2) the ROSO gain G = I cancels the disturbance
//   exactly, so the infimum of gamma is 0 and is approached only as P grows
//   without bound; the bound makes the minimization well posed. When it is
//   active the design says so (p_bound_active) and gamma is then a
//   property of the bound, not of the observer.
#pragma once

#include <string>

#include "controllers/dive_model/dive_model.h"

namespace auvdive {

// The model in the coordinates z = T x (paper Sec. 2.1): z1 unmeasured (2),
// z2 = y (2).
struct RosoPartition {
  Matrix4 T = Matrix4::Identity();
  Matrix4 T_inv = Matrix4::Identity();
  Matrix24 C_perp = Matrix24::Zero();  // first two rows of T
  Matrix24 C = Matrix24::Zero();       // last two rows of T (the model's C)
  Matrix2 A11, A12, A21, A22;          // blocks of T A T^-1
  Matrix2 B1, B2;                      // blocks of T B (columns [bow, stern])
  Matrix2 D1, D2;                      // blocks of T D
  double lambda_min_TtT = 1.0;         // smallest eigenvalue of T'T
};

// An orthonormal basis of the complement of C's rows, by Gram-Schmidt over
// the unit vectors e1..e4 in order (for the paper's C this is [I2 0]).
// Throws std::invalid_argument if C does not have full row rank.
Matrix24 orthonormal_complement(const Matrix24& C);
// T = [C_perp; C] (the identity for the paper's model).
Matrix4 default_transform(const DiveModel& model);
// The partition for a given T. Throws std::invalid_argument if T is
// singular or not finite, or its last two rows are not the model's C.
RosoPartition partition_model(const DiveModel& model, const Matrix4& T);

enum class LmiDesignStatus {
  kOptimal,       // gamma minimized (possibly at the P normalization bound)
  kFeasible,      // the fixed-gamma feasibility form found a solution
  kInfeasible,    // no (P, Y, eps[, gamma]) satisfies the LMI
  kInaccurate,    // the solver did not converge, or its answer failed the check
  kInvalidInput,  // the model or the options were rejected
};
const char* lmi_design_status_name(LmiDesignStatus s);

struct LmiDesignOptions {
  double lipschitz = 0.01;  // Lg, the paper's value
  // > 0: the feasibility form with gamma1 fixed to this value; 0: minimize gamma1.
  double fixed_gamma = 0.0;
  double margin = 1e-6;  // the scaled LMI must be <= -margin I
  double p_bound = 1e3;  // scaled P <= p_bound I
};

// The spectral radius and H-infinity norm (w to e) of an observer's linear
// error dynamics.
struct ErrorFigures {
  double spectral_radius = 0.0;
  double hinf_norm = 0.0;
};

struct RosoDesign {
  Matrix2 P = Matrix2::Zero();
  Matrix2 Y = Matrix2::Zero();
  Matrix2 G = Matrix2::Zero();  // P^-1 Y
  double epsilon = 0.0;
  double gamma = 0.0;
  double lipschitz = 0.0;
  double spectral_radius = 0.0;     // of A11 - G A21
  double hinf_norm = 0.0;           // of (A11 - G A21, G D2 - D1), w to e
  double lmi_max_eigenvalue = 0.0;  // of the unscaled 12x12 LMI, equilibrated (< 0)
  bool p_bound_active = false;
  LmiDesignStatus status = LmiDesignStatus::kInvalidInput;
  std::string message;
  bool ok() const {
    return status == LmiDesignStatus::kOptimal || status == LmiDesignStatus::kFeasible;
  }
};

struct FosoDesign {
  Matrix4 P = Matrix4::Zero();
  Matrix42 Y = Matrix42::Zero();
  Matrix42 L = Matrix42::Zero();  // P^-1 Y
  double epsilon = 0.0;
  double gamma = 0.0;
  double lipschitz = 0.0;
  double spectral_radius = 0.0;     // of A - L C
  double hinf_norm = 0.0;           // of (A - L C, -D), w to e
  double lmi_max_eigenvalue = 0.0;  // of the unscaled 18x18 LMI, equilibrated (< 0)
  bool p_bound_active = false;
  LmiDesignStatus status = LmiDesignStatus::kInvalidInput;
  std::string message;
  bool ok() const {
    return status == LmiDesignStatus::kOptimal || status == LmiDesignStatus::kFeasible;
  }
};

// The matrices of the ROSO error dynamics (Eq. 4) for a gain G.
Matrix2 roso_error_matrix(const RosoPartition& part, const Matrix2& G);          // A11 - G A21
Matrix24 roso_nonlinearity_matrix(const RosoPartition& part, const Matrix2& G);  // C_perp - G C
Matrix2 roso_disturbance_matrix(const RosoPartition& part, const Matrix2& G);    // G D2 - D1

// The 12x12 matrix of LMI (5) at given values.
Eigen::MatrixXd roso_lmi_matrix(const RosoPartition& part, const Matrix2& P, const Matrix2& Y,
                                double epsilon, double gamma, double lipschitz);
// The 18x18 matrix of the full-order LMI at given values.
Eigen::MatrixXd foso_lmi_matrix(const DiveModel& model, const Matrix4& P, const Matrix42& Y,
                                double epsilon, double gamma, double lipschitz);

// Designs G by LMI (5). Never throws; problems come back in status/message.
RosoDesign design_roso(const DiveModel& model, const Matrix4& T, const LmiDesignOptions& options);
RosoDesign design_roso(const DiveModel& model, const LmiDesignOptions& options = {});
// Designs L by the full-order LMI. Never throws.
FosoDesign design_foso(const DiveModel& model, const LmiDesignOptions& options = {});

// Spectral radius and H-infinity norm for any ROSO gain G or FOSO gain L.
ErrorFigures roso_error_figures(const RosoPartition& part, const Matrix2& G);
ErrorFigures foso_error_figures(const DiveModel& model, const Matrix42& L);

// The paper's printed numbers (Sec. 3.1): the gain as printed, and the
// printed P, Y, gamma1, eps1 (whose P^-1 Y is not the printed gain).
Matrix2 paper_roso_gain();
struct PaperRosoCertificate {
  Matrix2 P, Y;
  double gamma = 65.8062;
  double epsilon = 108.4271;
  double lipschitz = 0.01;
};
PaperRosoCertificate paper_roso_certificate();

}  // namespace auvdive
