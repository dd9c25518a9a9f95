#include "controllers/observer/lmi.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include "controllers/observer/hinf_norm.h"
#include "controllers/observer/sdp.h"

namespace auvdive {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

bool model_is_finite(const DiveModel& m) {
  return m.A.allFinite() && m.B.allFinite() && m.C.allFinite() && m.D.allFinite() &&
         m.g_coef.allFinite() && std::isfinite(m.Ts);
}

std::string check_options(const LmiDesignOptions& o) {
  std::ostringstream err;
  if (!std::isfinite(o.lipschitz) || o.lipschitz < 0.0) {
    err << "the Lipschitz constant must be finite and >= 0, got " << o.lipschitz;
  } else if (!std::isfinite(o.fixed_gamma) || o.fixed_gamma < 0.0) {
    err << "fixed_gamma must be finite and >= 0 (0: minimize), got " << o.fixed_gamma;
  } else if (!std::isfinite(o.margin) || o.margin <= 0.0 || o.margin >= 1.0) {
    err << "the strictness margin must be in (0, 1), got " << o.margin;
  } else if (!std::isfinite(o.p_bound) || o.p_bound <= 0.0) {
    err << "the P bound must be finite and > 0, got " << o.p_bound;
  }
  return err.str();
}

// The disturbance scale s = ||D||_2 (1 if D = 0).
double disturbance_scale(const Matrix42& D) {
  const double s = Eigen::JacobiSVD<Matrix42>(D).singularValues()(0);
  return s > 0.0 ? s : 1.0;
}

// The largest eigenvalue of the symmetric M after the diagonal congruence
// S M S, S = diag(1/sqrt|M_ii|), which keeps the signs of the eigenvalues
// (Sylvester) and makes them comparable whatever the scale of each block.
double equilibrated_max_eigenvalue(const MatrixXd& M) {
  Eigen::VectorXd s(M.rows());
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const double d = std::abs(M(i, i));
    s[i] = d > 0.0 ? 1.0 / std::sqrt(d) : 1.0;
  }
  const MatrixXd E = s.asDiagonal() * M * s.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<MatrixXd>(E, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

// A symmetric n x n matrix from its upper triangle, column by column,
// starting at v[offset].
MatrixXd symmetric_from(const VectorXd& v, int offset, int n) {
  MatrixXd P(n, n);
  int k = offset;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      P(i, j) = v[k];
      P(j, i) = v[k];
      ++k;
    }
  }
  return P;
}

MatrixXd matrix_from(const VectorXd& v, int offset, int rows, int cols) {
  return Eigen::Map<const MatrixXd>(v.data() + offset, rows, cols);
}

// The outcome of one design SDP, in the scaled variables.
struct ScaledSolution {
  LmiDesignStatus status = LmiDesignStatus::kInvalidInput;
  std::string message;
  VectorXd v;
};

// Where the scalar variables sit in the design vector.
struct DesignLayout {
  int nvars = 0;  // design variables (P, Y, eps[, gamma])
  int eps_index = 0;
  int gamma_index = -1;  // -1: gamma fixed
};

// The design in two SDPs. lmi_at(v) and P_at(v) are affine in v; their
// coefficients are read off by evaluating at the unit vectors.
//
// Phase 1 (always): minimize t subject to lmi_at(v) <= t I, P <= p_bound I,
// eps <= eps_max, gamma <= gamma_max, t >= -2 p_bound. This program is
// always strictly feasible and bounded, so CSDP answers it reliably; the LMI
// has a solution with the margin iff t* < -margin. It is the whole answer of
// the fixed-gamma form.
//
// Phase 2 (gamma free): minimize gamma subject to lmi_at(v) <= -margin I and
// the same bounds.
ScaledSolution solve_design(const std::function<MatrixXd(const VectorXd&)>& lmi_at,
                            const std::function<MatrixXd(const VectorXd&)>& P_at,
                            const DesignLayout& lay, const LmiDesignOptions& o) {
  const int nv = lay.nvars;
  const VectorXd zero = VectorXd::Zero(nv);
  const MatrixXd M0 = lmi_at(zero);
  const MatrixXd P0 = P_at(zero);
  const Eigen::Index nm = M0.rows(), np = P0.rows();
  const double eps_max = o.p_bound / std::max(o.lipschitz * o.lipschitz, 1e-8);
  const double gamma_max = 1e6;

  // the blocks shared by both phases, each bound divided by its size so that
  // CSDP's tolerances (relative to the norm of the constant terms) stay
  // tight; variable nv (phase 1 only) is t
  LmiBlock lmi{M0, {}};
  LmiBlock bound{P0 / o.p_bound - MatrixXd::Identity(np, np), {}};
  LmiBlock eps_bound{MatrixXd::Constant(1, 1, -1.0),
                     {{lay.eps_index, MatrixXd::Constant(1, 1, 1.0 / eps_max)}}};
  for (int i = 0; i < nv; ++i) {
    VectorXd e = zero;
    e[i] = 1.0;
    const MatrixXd Fm = lmi_at(e) - M0;
    const MatrixXd Fp = (P_at(e) - P0) / o.p_bound;
    if ((Fm.array() != 0.0).any()) lmi.terms.emplace_back(i, Fm);
    if ((Fp.array() != 0.0).any()) bound.terms.emplace_back(i, Fp);
  }
  std::vector<LmiBlock> common = {bound, eps_bound};
  if (lay.gamma_index >= 0) {
    common.push_back({MatrixXd::Constant(1, 1, -1.0),
                      {{lay.gamma_index, MatrixXd::Constant(1, 1, 1.0 / gamma_max)}}});
  }

  ScaledSolution out;
  auto fail = [&](const SdpSolution& sol, const char* phase) {
    out.status = sol.status == SdpStatus::kInvalidInput ? LmiDesignStatus::kInvalidInput
                                                        : LmiDesignStatus::kInaccurate;
    out.message = std::string(phase) + ": " + sol.message;
    return out;
  };

  // phase 1: the largest feasibility margin
  LmiProgram p1;
  p1.num_variables = nv + 1;
  p1.objective = VectorXd::Zero(nv + 1);
  p1.objective[nv] = 1.0;
  LmiBlock lmi1 = lmi;
  lmi1.terms.emplace_back(nv, -MatrixXd::Identity(nm, nm));
  p1.blocks = {lmi1};
  p1.blocks.insert(p1.blocks.end(), common.begin(), common.end());
  p1.blocks.push_back(
      {MatrixXd::Constant(1, 1, -1.0), {{nv, MatrixXd::Constant(1, 1, -0.5 / o.p_bound)}}});
  const SdpSolution s1 = solve_lmi_program(p1);
  if (s1.status != SdpStatus::kSolved) return fail(s1, "feasibility phase");
  const double t_star = s1.y[nv];
  if (!(t_star < -o.margin)) {
    std::ostringstream msg;
    msg << "the best margin found is t* = " << t_star << " (needs < -" << o.margin << ")";
    out.status = LmiDesignStatus::kInfeasible;
    out.message = msg.str();
    return out;
  }
  if (lay.gamma_index < 0) {
    out.status = LmiDesignStatus::kFeasible;
    out.v = s1.y.head(nv);
    return out;
  }

  // phase 2: the smallest gamma with the margin
  LmiProgram p2;
  p2.num_variables = nv;
  p2.objective = VectorXd::Zero(nv);
  p2.objective[lay.gamma_index] = 1.0;
  LmiBlock lmi2 = lmi;
  lmi2.constant += o.margin * MatrixXd::Identity(nm, nm);
  p2.blocks = {lmi2};
  p2.blocks.insert(p2.blocks.end(), common.begin(), common.end());
  const SdpSolution s2 = solve_lmi_program(p2);
  if (s2.status != SdpStatus::kSolved) return fail(s2, "minimization phase");
  out.status = LmiDesignStatus::kOptimal;
  out.v = s2.y;
  return out;
}

template <int N>
using SquareOf = Eigen::Matrix<double, N, N>;
template <int N>
using GainOf = Eigen::Matrix<double, N, 2>;

// The LMI's matrix at (P, Y, eps, gamma), of the problem scaled by s (scaled
// true) or of the design's own.
template <int N>
using LmiOf = std::function<MatrixXd(const SquareOf<N>& P, const GainOf<N>& Y, double epsilon,
                                     double gamma, bool scaled)>;

// What design_roso and design_foso share. prepare() checks the model (it
// throws with the reason) and returns the disturbance scale s; then the
// options are checked, the scaled SDP is solved over P (N x N, upper
// triangle), Y (N x 2, column major), eps[, gamma], and the answer is mapped
// back, its gain (*gain) computed and checked on the unscaled LMI (named
// lmi_name in messages) and by figures(gain). bound_note ends the message of
// an active P bound. Design is RosoDesign or FosoDesign.
template <int N, class Design>
void design_gain(const char* which, const std::function<double()>& prepare,
                 const LmiDesignOptions& o, const LmiOf<N>& lmi,
                 const std::function<ErrorFigures(const GainOf<N>&)>& figures, const char* lmi_name,
                 const char* bound_note, Design* d, GainOf<N>* gain) {
  const std::string head = std::string(which) + ": ";
  d->lipschitz = o.lipschitz;
  double s = 1.0;
  std::string err;
  try {
    s = prepare();
  } catch (const std::exception& e) {
    err = e.what();
  }
  if (err.empty()) err = check_options(o);
  if (!err.empty()) {
    d->status = LmiDesignStatus::kInvalidInput;
    d->message = head + err;
    return;
  }
  const bool gamma_free = (o.fixed_gamma == 0.0);
  const double gamma_s_fixed = o.fixed_gamma / s;

  // variables: P (N (N + 1) / 2), Y (2 N), eps, [gamma]
  constexpr int kY = N * (N + 1) / 2, kEps = kY + 2 * N;
  const DesignLayout layout{gamma_free ? kEps + 2 : kEps + 1, kEps, gamma_free ? kEps + 1 : -1};
  auto P_at = [](const VectorXd& v) -> MatrixXd { return symmetric_from(v, 0, N); };
  auto lmi_at = [&](const VectorXd& v) -> MatrixXd {
    const SquareOf<N> P = symmetric_from(v, 0, N);
    const GainOf<N> Y = matrix_from(v, kY, N, 2);
    return lmi(P, Y, v[kEps], gamma_free ? v[kEps + 1] : gamma_s_fixed, true);
  };
  const ScaledSolution sol = solve_design(lmi_at, P_at, layout, o);
  d->status = sol.status;
  if (sol.status == LmiDesignStatus::kInfeasible) {
    std::ostringstream msg;
    msg << head
        << "infeasible: no gain satisfies the LMI with Lipschitz constant Lg = " << o.lipschitz;
    if (o.fixed_gamma > 0.0) msg << " and gamma1 = " << o.fixed_gamma;
    msg << " (strictness margin " << o.margin << ", scaled P <= " << o.p_bound
        << " I); the Lipschitz constant is too large for this model (try a smaller "
           "observer.lipschitz) ["
        << sol.message << "]";
    d->message = msg.str();
    return;
  }
  if (!d->ok()) {
    d->message = head + sol.message;
    return;
  }

  // back to the paper's variables, and the gain
  const SquareOf<N> P_s = symmetric_from(sol.v, 0, N);
  d->P = P_s / s;
  d->Y = matrix_from(sol.v, kY, N, 2) / s;
  d->epsilon = sol.v[kEps] / s;
  d->gamma = gamma_free ? sol.v[kEps + 1] * s : o.fixed_gamma;
  *gain = d->P.ldlt().solve(d->Y);
  d->p_bound_active = Eigen::SelfAdjointEigenSolver<SquareOf<N>>(P_s).eigenvalues().maxCoeff() >=
                      o.p_bound * (1 - 1e-3);

  // independent check of the unscaled LMI, then the error figures
  d->lmi_max_eigenvalue = equilibrated_max_eigenvalue(lmi(d->P, d->Y, d->epsilon, d->gamma, false));
  const ErrorFigures f = figures(*gain);
  d->spectral_radius = f.spectral_radius;
  d->hinf_norm = f.hinf_norm;
  if (!(d->lmi_max_eigenvalue < 0.0) || !gain->allFinite() || !(d->spectral_radius < 1.0)) {
    std::ostringstream msg;
    msg << head << "the solver's answer fails the check of " << lmi_name << " (largest eigenvalue "
        << d->lmi_max_eigenvalue << ", spectral radius " << d->spectral_radius << ")";
    d->status = LmiDesignStatus::kInaccurate;
    d->message = msg.str();
    return;
  }
  if (d->p_bound_active)
    d->message = head + "the normalization bound on P is active; " + bound_note;
}

}  // namespace

const char* lmi_design_status_name(LmiDesignStatus s) {
  switch (s) {
    case LmiDesignStatus::kOptimal:
      return "optimal";
    case LmiDesignStatus::kFeasible:
      return "feasible";
    case LmiDesignStatus::kInfeasible:
      return "infeasible";
    case LmiDesignStatus::kInaccurate:
      return "inaccurate";
    case LmiDesignStatus::kInvalidInput:
      return "invalid-input";
  }
  return "?";
}

Matrix24 orthonormal_complement(const Matrix24& C) {
  if (!C.allFinite()) throw std::invalid_argument("C has a non-finite entry");
  // orthonormal basis of C's row space, then of its complement, both by
  // Gram-Schmidt (the second pass over e1..e4 in order)
  std::vector<Vector4> basis;
  auto add_if_independent = [&basis](Vector4 v) {
    for (int pass = 0; pass < 2; ++pass) {
      for (const Vector4& b : basis) v -= b.dot(v) * b;
    }
    if (v.norm() < 1e-9) return false;
    basis.push_back(v.normalized());
    return true;
  };
  for (int i = 0; i < 2; ++i) {
    if (!add_if_independent(C.row(i).transpose())) {
      throw std::invalid_argument("C does not have full row rank");
    }
  }
  Matrix24 Cp;
  int found = 0;
  for (int i = 0; i < 4 && found < 2; ++i) {
    if (add_if_independent(Vector4::Unit(i))) {
      Cp.row(found++) = basis.back().transpose();
    }
  }
  return Cp;
}

Matrix4 default_transform(const DiveModel& model) {
  Matrix4 T;
  T.topRows<2>() = orthonormal_complement(model.C);
  T.bottomRows<2>() = model.C;
  return T;
}

RosoPartition partition_model(const DiveModel& model, const Matrix4& T) {
  if (!model_is_finite(model)) throw std::invalid_argument("the model has a non-finite entry");
  if (!T.allFinite()) throw std::invalid_argument("T has a non-finite entry");
  const double c_scale = std::max(1.0, model.C.cwiseAbs().maxCoeff());
  if ((T.bottomRows<2>() - model.C).cwiseAbs().maxCoeff() > 1e-9 * c_scale) {
    throw std::invalid_argument("the last two rows of T must be the model's C (z2 = y)");
  }
  const Eigen::JacobiSVD<Matrix4> svd(T);
  const Vector4 sv = svd.singularValues();
  if (!(sv(3) > 1e-10 * sv(0))) throw std::invalid_argument("T is singular");

  RosoPartition p;
  p.T = T;
  p.T_inv = T.inverse();
  p.C_perp = T.topRows<2>();
  p.C = T.bottomRows<2>();
  const Matrix4 Az = T * model.A * p.T_inv;
  const Matrix42 Bz = T * model.B;
  const Matrix42 Dz = T * model.D;
  p.A11 = Az.topLeftCorner<2, 2>();
  p.A12 = Az.topRightCorner<2, 2>();
  p.A21 = Az.bottomLeftCorner<2, 2>();
  p.A22 = Az.bottomRightCorner<2, 2>();
  p.B1 = Bz.topRows<2>();
  p.B2 = Bz.bottomRows<2>();
  p.D1 = Dz.topRows<2>();
  p.D2 = Dz.bottomRows<2>();
  p.lambda_min_TtT = sv(3) * sv(3);
  return p;
}

Matrix2 roso_error_matrix(const RosoPartition& part, const Matrix2& G) {
  return part.A11 - G * part.A21;
}
Matrix24 roso_nonlinearity_matrix(const RosoPartition& part, const Matrix2& G) {
  return part.C_perp - G * part.C;
}
Matrix2 roso_disturbance_matrix(const RosoPartition& part, const Matrix2& G) {
  return G * part.D2 - part.D1;
}

MatrixXd roso_lmi_matrix(const RosoPartition& part, const Matrix2& P, const Matrix2& Y,
                         double epsilon, double gamma, double lipschitz) {
  // block offsets 0, 2, 4, 8, 10 (sizes 2, 2, 4, 2, 2)
  const Matrix2 A1 = part.A11, A2 = part.A21;
  const Matrix24 C1 = -part.C_perp, C2 = -part.C;
  const Matrix2 I2 = Matrix2::Identity();
  MatrixXd M = MatrixXd::Zero(12, 12);
  M.block<2, 2>(0, 0) = -P;
  M.block<2, 2>(0, 2) = P * A1 - Y * A2;
  M.block<2, 4>(0, 4) = Y * C2 - P * C1;
  M.block<2, 2>(0, 8) = Y * part.D2 - P * part.D1;
  M.block<2, 2>(2, 2) = -P + epsilon * lipschitz * lipschitz * I2;
  M.block<2, 2>(2, 10) = I2;
  M.block<4, 4>(4, 4) = -epsilon * part.lambda_min_TtT * Matrix4::Identity();
  M.block<2, 2>(8, 8) = -gamma * I2;
  M.block<2, 2>(10, 10) = -gamma * I2;
  // the lower triangle mirrors the upper
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
  return M;
}

MatrixXd foso_lmi_matrix(const DiveModel& model, const Matrix4& P, const Matrix42& Y,
                         double epsilon, double gamma, double lipschitz) {
  // block offsets 0, 4, 8, 12, 14 (sizes 4, 4, 4, 2, 4)
  const Matrix4 I4 = Matrix4::Identity();
  MatrixXd M = MatrixXd::Zero(18, 18);
  M.block<4, 4>(0, 0) = -P;
  M.block<4, 4>(0, 4) = P * model.A - Y * model.C;
  M.block<4, 4>(0, 8) = P;
  M.block<4, 2>(0, 12) = -P * model.D;
  M.block<4, 4>(4, 4) = -P + epsilon * lipschitz * lipschitz * I4;
  M.block<4, 4>(4, 14) = I4;
  M.block<4, 4>(8, 8) = -epsilon * I4;
  M.block<2, 2>(12, 12) = -gamma * Matrix2::Identity();
  M.block<4, 4>(14, 14) = -gamma * I4;
  M.triangularView<Eigen::StrictlyLower>() = M.transpose();
  return M;
}

ErrorFigures roso_error_figures(const RosoPartition& part, const Matrix2& G) {
  const Matrix2 Acl = roso_error_matrix(part, G);
  ErrorFigures f;
  f.spectral_radius = spectral_radius(Acl);
  f.hinf_norm = discrete_hinf_norm(Acl, roso_disturbance_matrix(part, G)).norm;
  return f;
}

ErrorFigures foso_error_figures(const DiveModel& model, const Matrix42& L) {
  const Matrix4 Acl = model.A - L * model.C;
  ErrorFigures f;
  f.spectral_radius = spectral_radius(Acl);
  f.hinf_norm = discrete_hinf_norm(Acl, -model.D).norm;
  return f;
}

RosoDesign design_roso(const DiveModel& model, const LmiDesignOptions& options) {
  RosoDesign d;
  d.lipschitz = options.lipschitz;
  try {
    return design_roso(model, default_transform(model), options);
  } catch (const std::exception& e) {
    d.status = LmiDesignStatus::kInvalidInput;
    d.message = std::string("ROSO: ") + e.what();
  }
  return d;
}

RosoDesign design_roso(const DiveModel& model, const Matrix4& T, const LmiDesignOptions& o) {
  RosoDesign d;
  RosoPartition part, scaled;
  auto prepare = [&] {
    part = partition_model(model, T);
    const double s = disturbance_scale(T * model.D);  // the scaled problem: D / s
    scaled = part;
    scaled.D1 /= s;
    scaled.D2 /= s;
    return s;
  };
  auto lmi = [&](const Matrix2& P, const Matrix2& Y, double eps, double gamma, bool is_scaled) {
    return roso_lmi_matrix(is_scaled ? scaled : part, P, Y, eps, gamma, o.lipschitz);
  };
  auto figures = [&](const Matrix2& G) { return roso_error_figures(part, G); };
  design_gain<2, RosoDesign>(
      "ROSO", prepare, o, lmi, figures, "LMI (5)",
      "gamma1 has no attained minimum for this model (the disturbance can be "
      "cancelled by G D2 = D1) and reflects the bound",
      &d, &d.G);
  return d;
}

FosoDesign design_foso(const DiveModel& model, const LmiDesignOptions& o) {
  FosoDesign d;
  DiveModel scaled = model;
  auto prepare = [&] {
    if (!model_is_finite(model)) throw std::invalid_argument("the model has a non-finite entry");
    const double s = disturbance_scale(model.D);  // the scaled problem: D / s
    scaled.D /= s;
    return s;
  };
  auto lmi = [&](const Matrix4& P, const Matrix42& Y, double eps, double gamma, bool is_scaled) {
    return foso_lmi_matrix(is_scaled ? scaled : model, P, Y, eps, gamma, o.lipschitz);
  };
  auto figures = [&](const Matrix42& L) { return foso_error_figures(model, L); };
  design_gain<4, FosoDesign>("FOSO", prepare, o, lmi, figures, "the full-order LMI",
                             "gamma1 reflects the bound", &d, &d.L);
  return d;
}

Matrix2 paper_roso_gain() {
  Matrix2 G;
  G << 0.7880, 1.2135,  //
      1.3007, 3.2259;
  return G;
}

PaperRosoCertificate paper_roso_certificate() {
  PaperRosoCertificate c;
  c.P << 11.2513, -1.8117,  //
      -1.8117, 11.7637;
  c.Y << 10.2026, 0.3465,  //
      -0.1909, 10.0959;
  return c;
}

}  // namespace auvdive
