// Riccati and Lyapunov solvers, the shaping filter and the LQG closed loop.
#include "controllers/dive_model/lqg_bound.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace auvdive {
namespace {

using Eigen::MatrixXd;

double max_abs(const MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff();
}

MatrixXd symmetric(const MatrixXd& m) {
  return 0.5 * (m + m.transpose());
}

double spectral_radius(const MatrixXd& A) {
  return A.size() == 0 ? 0.0 : A.eigenvalues().cwiseAbs().maxCoeff();
}

void check_size(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("solve_lqg: ") + what);
}

}  // namespace

RiccatiSolution solve_dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                           const MatrixXd& R, double tol, int max_iterations) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != B.cols() ||
      R.cols() != B.cols()) {
    throw std::invalid_argument("solve_dare: inconsistent matrix sizes");
  }
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd Ak = A;
  MatrixXd Gk = symmetric(B * R.llt().solve(B.transpose()));
  MatrixXd Hk = Q;
  RiccatiSolution s;
  bool converged = false;
  for (s.iterations = 1; s.iterations <= max_iterations; ++s.iterations) {
    const Eigen::PartialPivLU<MatrixXd> lu(I + Gk * Hk);
    const MatrixXd inv_A = lu.solve(Ak);
    const MatrixXd inv_G = lu.solve(Gk);
    const MatrixXd H1 = symmetric(Hk + Ak.transpose() * Hk * inv_A);
    const MatrixXd G1 = symmetric(Gk + Ak * inv_G * Ak.transpose());
    Ak = Ak * inv_A;
    const double change = max_abs(H1 - Hk);
    Hk = H1;
    Gk = G1;
    if (!Hk.allFinite()) break;
    if (change <= tol * std::max(1.0, max_abs(Hk))) {
      converged = true;
      break;
    }
  }
  if (!converged) {
    throw std::runtime_error("solve_dare: the doubling iteration did not converge in " +
                             std::to_string(max_iterations) + " steps");
  }
  s.X = Hk;
  const MatrixXd BtX = B.transpose() * s.X;
  const MatrixXd res = A.transpose() * s.X * A -
                       (BtX * A).transpose() * (R + BtX * B).ldlt().solve(BtX * A) + Q - s.X;
  s.residual = max_abs(res) / std::max(1e-300, max_abs(s.X));
  if (!(s.residual <= 1e-6)) {
    throw std::runtime_error("solve_dare: residual " + std::to_string(s.residual) +
                             " (no stabilizing solution)");
  }
  return s;
}

MatrixXd solve_discrete_lyapunov(const MatrixXd& A, const MatrixXd& Q, double tol,
                                 int max_iterations) {
  const double radius = spectral_radius(A);
  if (!(radius < 1.0)) {
    throw std::runtime_error("solve_discrete_lyapunov: A is not stable (spectral radius " +
                             std::to_string(radius) + ")");
  }
  MatrixXd S = Q;
  MatrixXd Ak = A;
  for (int i = 0; i < max_iterations; ++i) {
    const MatrixXd add = Ak * S * Ak.transpose();
    S = symmetric(S + add);
    Ak = Ak * Ak;
    if (max_abs(add) <= tol * std::max(1e-300, max_abs(S))) return S;
  }
  throw std::runtime_error("solve_discrete_lyapunov: no convergence");
}

LqgSolution solve_lqg(const LqgProblem& p) {
  const Eigen::Index n = p.A.rows(), m = p.B.cols(), r = p.C.rows();
  check_size(p.A.cols() == n && p.B.rows() == n, "A and B");
  check_size(p.G.rows() == n && p.W.rows() == p.G.cols() && p.W.cols() == p.G.cols(), "G and W");
  check_size(p.C.cols() == n && p.V.rows() == r && p.V.cols() == r, "C and V");
  check_size(p.Cz.size() == n, "Cz");
  check_size(p.rho > 0, "rho must be > 0");

  LqgSolution s;
  const MatrixXd Qc = p.Cz.transpose() * p.Cz;
  const MatrixXd Rc = p.rho * MatrixXd::Identity(m, m);
  const RiccatiSolution ctrl = solve_dare(p.A, p.B, Qc, Rc);
  s.X = ctrl.X;
  s.control_iterations = ctrl.iterations;
  s.K = (Rc + p.B.transpose() * s.X * p.B).ldlt().solve(p.B.transpose() * s.X * p.A);

  // the filter: the dual equation
  const MatrixXd Wn = symmetric(p.G * p.W * p.G.transpose());
  const RiccatiSolution filt = solve_dare(p.A.transpose(), p.C.transpose(), Wn, p.V);
  s.P = filt.X;
  s.filter_iterations = filt.iterations;
  s.L = (p.C * s.P * p.C.transpose() + p.V).ldlt().solve(p.C * s.P).transpose();

  // the closed loop of [x; xp], driven by n and v
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd BK = p.B * s.K;
  const MatrixXd ImLC = I - s.L * p.C;
  const MatrixXd AmBK = p.A - BK;
  MatrixXd Acl(2 * n, 2 * n);
  Acl << p.A - BK * s.L * p.C, -BK * ImLC, AmBK * s.L * p.C, AmBK * ImLC;
  MatrixXd Bn = MatrixXd::Zero(2 * n, p.G.cols());
  Bn.topRows(n) = p.G;
  MatrixXd Bv(2 * n, r);
  Bv << -BK * s.L, AmBK * s.L;
  const MatrixXd Qcl = Bn * p.W * Bn.transpose() + Bv * p.V * Bv.transpose();
  s.spectral_radius = spectral_radius(Acl);
  s.covariance = solve_discrete_lyapunov(Acl, symmetric(Qcl));
  s.output_variance = (p.Cz * s.covariance.topLeftCorner(n, n) * p.Cz.transpose())(0, 0);

  // u = -K (L C x + (I - L C) xp + L v)
  MatrixXd Ux(m, 2 * n);
  Ux << -s.K * s.L * p.C, -s.K * ImLC;
  const MatrixXd Uv = -s.K * s.L;
  s.input_variance = (Ux * s.covariance * Ux.transpose() + Uv * p.V * Uv.transpose()).trace();
  return s;
}

RateLqgSolution solve_rate_lqg(const LqgProblem& p, const Eigen::VectorXd& mu,
                               const Eigen::VectorXd& lambda) {
  const Eigen::Index n = p.A.rows(), m = p.B.cols(), r = p.C.rows();
  check_size(p.A.cols() == n && p.B.rows() == n, "A and B");
  check_size(p.G.rows() == n && p.W.rows() == p.G.cols() && p.W.cols() == p.G.cols(), "G and W");
  check_size(p.C.cols() == n && p.V.rows() == r && p.V.cols() == r, "C and V");
  check_size(p.Cz.size() == n, "Cz");
  check_size(mu.size() == m && lambda.size() == m, "one multiplier of each kind per input");
  check_size((mu.array() >= 0).all() && (lambda.array() > 0).all(),
             "deflection multipliers must be >= 0, rate multipliers > 0");

  // the control equation of [x; u(k-1)], input du
  const Eigen::Index na = n + m;
  MatrixXd Aa = MatrixXd::Zero(na, na);
  Aa.topLeftCorner(n, n) = p.A;
  Aa.topRightCorner(n, m) = p.B;
  Aa.bottomRightCorner(m, m).setIdentity();
  MatrixXd Ba(na, m);
  Ba << p.B, MatrixXd::Identity(m, m);
  MatrixXd Qa = MatrixXd::Zero(na, na);
  Qa.topLeftCorner(n, n) = p.Cz.transpose() * p.Cz;
  Qa.bottomRightCorner(m, m) = mu.asDiagonal();
  const MatrixXd Ra = lambda.asDiagonal();
  const RiccatiSolution ctrl = solve_dare(Aa, Ba, Qa, Ra);
  RateLqgSolution s;
  s.K = (Ra + Ba.transpose() * ctrl.X * Ba).ldlt().solve(Ba.transpose() * ctrl.X * Aa);
  const MatrixXd Kx = s.K.leftCols(n), Ku = s.K.rightCols(m);

  // the filter of the original plant (u is known)
  const MatrixXd Wn = symmetric(p.G * p.W * p.G.transpose());
  const MatrixXd P = solve_dare(p.A.transpose(), p.C.transpose(), Wn, p.V).X;
  s.L = (p.C * P * p.C.transpose() + p.V).ldlt().solve(p.C * P).transpose();

  // the closed loop of [x; xp; u(k-1)], driven by n and v:
  // xf = L C x + (I - L C) xp + L v, du = -Kx xf - Ku u(k-1), u = u(k-1) + du
  const Eigen::Index nc = 2 * n + m;
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd Xf = MatrixXd::Zero(n, nc);
  Xf.leftCols(n) = s.L * p.C;
  Xf.middleCols(n, n) = I - s.L * p.C;
  MatrixXd D = -Kx * Xf;  // du
  D.rightCols(m) -= Ku;
  const MatrixXd Dv = -Kx * s.L;
  MatrixXd U = D;  // u
  U.rightCols(m) += MatrixXd::Identity(m, m);
  MatrixXd Acl(nc, nc);
  Acl.topRows(n) = p.B * U;
  Acl.topLeftCorner(n, n) += p.A;
  Acl.middleRows(n, n) = p.A * Xf + p.B * U;
  Acl.bottomRows(m) = U;
  MatrixXd Bn = MatrixXd::Zero(nc, p.G.cols());
  Bn.topRows(n) = p.G;
  MatrixXd Bv(nc, r);
  Bv << p.B * Dv, p.A * s.L + p.B * Dv, Dv;
  s.spectral_radius = spectral_radius(Acl);
  s.covariance = solve_discrete_lyapunov(
      Acl, symmetric(Bn * p.W * Bn.transpose() + Bv * p.V * Bv.transpose()));
  s.output_variance = (p.Cz * s.covariance.topLeftCorner(n, n) * p.Cz.transpose())(0, 0);
  s.input_variance = (U * s.covariance * U.transpose() + Dv * p.V * Dv.transpose()).diagonal();
  s.step_variance = (D * s.covariance * D.transpose() + Dv * p.V * Dv.transpose()).diagonal();
  return s;
}

namespace {

// value / cap - 1 of constraint j (deflections first, then rates)
double excess(const RateLqgSolution& s, const VarianceCaps& caps, Eigen::Index j) {
  const Eigen::Index m = caps.input_cap.size();
  return j < m ? s.input_variance(j) / caps.input_cap(j) - 1.0
               : s.step_variance(j - m) / caps.step_cap(j - m) - 1.0;
}

double kkt_residual(const RateLqgSolution& s, const VarianceCaps& caps, const Eigen::VectorXd& mu,
                    const Eigen::VectorXd& lambda, double floor) {
  const Eigen::Index m = mu.size();
  double worst = 0;
  for (Eigen::Index j = 0; j < 2 * m; ++j) {
    if (j < m && !std::isfinite(caps.input_cap(j))) continue;
    const double e = excess(s, caps, j);
    const bool zero = (j < m ? mu(j) : lambda(j - m)) <= floor * (1 + 1e-9);
    worst = std::max(worst, zero ? std::max(0.0, e) : std::abs(e));
  }
  return worst;
}

}  // namespace

ConstrainedLqgSolution solve_rate_limited_lqg(const LqgProblem& p, const VarianceCaps& caps,
                                              double tol, int max_sweeps) {
  const Eigen::Index m = p.B.cols();
  if (caps.input_cap.size() != m || caps.step_cap.size() != m) {
    throw std::invalid_argument("solve_rate_limited_lqg: one input and one step cap per input");
  }
  if (!(caps.input_cap.array() > 0).all() || !(caps.step_cap.array() > 0).all() ||
      !caps.step_cap.allFinite()) {
    throw std::invalid_argument("solve_rate_limited_lqg: the caps must be > 0 (step caps finite)");
  }
  const double start = 1.0, floor = kMultiplierFloor;
  const double decade = std::log(10.0);
  ConstrainedLqgSolution out;
  out.mu = (caps.input_cap.array().isFinite()).select(floor, Eigen::VectorXd::Zero(m));
  out.lambda = Eigen::VectorXd::Constant(m, start);
  out.lqg = solve_rate_lqg(p, out.mu, out.lambda);
  out.solves = 1;

  // the multiplier of constraint j, and the solution with it set to w
  auto multiplier = [&](Eigen::Index j) -> double& {
    return j < m ? out.mu(j) : out.lambda(j - m);
  };
  auto solve_at = [&](Eigen::Index j, double w) {
    Eigen::VectorXd mu = out.mu, lambda = out.lambda;
    (j < m ? mu(j) : lambda(j - m)) = w;
    ++out.solves;
    return solve_rate_lqg(p, mu, lambda);
  };
  // one coordinate step: constraint j with equality, or its multiplier at its least
  auto coordinate = [&](Eigen::Index j) {
    const bool deflection = j < m;
    if (deflection && !std::isfinite(caps.input_cap(j))) return;
    const double w = multiplier(j);
    const double e = excess(out.lqg, caps, j);
    if (std::abs(e) <= 0.1 * tol || (e < 0 && w <= floor * (1 + 1e-9))) return;
    // bracket the root of f(t) = log(value / cap), t = log w
    auto f_of = [&](const RateLqgSolution& s) { return std::log1p(excess(s, caps, j)); };
    double ta = std::log(w), fa = f_of(out.lqg);
    RateLqgSolution sa = out.lqg;
    double tb = ta, fb = fa;
    RateLqgSolution sb = sa;
    bool at_floor = false;
    for (int i = 0; i < 60 && (fa > 0) == (fb > 0); ++i) {
      ta = tb;
      fa = fb;
      sa = std::move(sb);
      tb = ta + (fa > 0 ? decade : -decade);
      at_floor = tb <= std::log(floor);
      if (at_floor) tb = std::log(floor);
      try {
        sb = solve_at(j, at_floor ? floor : std::exp(tb));
      } catch (const std::runtime_error&) {
        if (fa > 0) throw;  // cannot raise the weight: the problem is broken
        sb = sa;            // the cheap end failed: stay at the last solvable weight
        tb = ta;
        at_floor = false;
        break;
      }
      fb = f_of(sb);
      if (at_floor && fb < 0) break;
    }
    if ((fa > 0) == (fb > 0)) {  // no sign change: the least weight is still slack
      multiplier(j) = at_floor ? floor : std::exp(tb);
      out.lqg = std::move(sb);
      return;
    }
    // Illinois (regula falsi with halving of the retained end's value)
    int side = 0;
    for (int i = 0; i < 100; ++i) {
      const double t = (ta * fb - tb * fa) / (fb - fa);
      RateLqgSolution st = solve_at(j, std::exp(t));
      const double ft = f_of(st);
      if (std::abs(std::expm1(ft)) <= 0.1 * tol || std::abs(tb - ta) < 1e-13) {
        multiplier(j) = std::exp(t);
        out.lqg = std::move(st);
        return;
      }
      if ((ft > 0) == (fa > 0)) {
        ta = t;
        fa = ft;
        if (side == -1) fb *= 0.5;
        side = -1;
      } else {
        tb = t;
        fb = ft;
        if (side == 1) fa *= 0.5;
        side = 1;
      }
    }
    const double t = 0.5 * (ta + tb);
    multiplier(j) = std::exp(t);
    out.lqg = solve_at(j, std::exp(t));
  };

  for (out.sweeps = 0; out.sweeps < max_sweeps; ++out.sweeps) {
    out.kkt_residual = kkt_residual(out.lqg, caps, out.mu, out.lambda, floor);
    if (out.kkt_residual <= tol) {
      out.converged = true;
      break;
    }
    for (Eigen::Index j = 0; j < 2 * m; ++j) coordinate(j);
  }
  out.kkt_residual = kkt_residual(out.lqg, caps, out.mu, out.lambda, floor);
  out.converged = out.kkt_residual <= tol;
  double g = out.lqg.output_variance;
  for (Eigen::Index i = 0; i < m; ++i) {
    if (std::isfinite(caps.input_cap(i))) {
      g += out.mu(i) * (out.lqg.input_variance(i) - caps.input_cap(i));
    }
    g += out.lambda(i) * (out.lqg.step_variance(i) - caps.step_cap(i));
  }
  out.bound_variance = g;
  return out;
}

double ShapingFilter::density(double omega) const {
  const double a = omega0 * omega0 - omega * omega;
  const double b = 2.0 * zeta * omega0 * omega;
  return gain * gain * omega * omega / (a * a + b * b) / M_PI;
}

double ShapingFilter::variance() const {
  return gain * gain / (4.0 * zeta * omega0);
}

ShapingFilter fit_shaping_filter(const std::vector<double>& omega,
                                 const std::vector<double>& density) {
  if (omega.size() < 3 || omega.size() != density.size()) {
    throw std::invalid_argument("fit_shaping_filter: need at least 3 samples of the spectrum");
  }
  const double d_omega = omega[1] - omega[0];
  double variance = 0, peak = 0;
  size_t at = 0;
  for (size_t i = 0; i < density.size(); ++i) {
    variance += density[i] * d_omega;
    if (density[i] > peak) {
      peak = density[i];
      at = i;
    }
  }
  if (!(peak > 0) || !(omega[at] > 0)) {
    throw std::invalid_argument("fit_shaping_filter: the spectrum is zero");
  }
  ShapingFilter f;
  f.omega0 = omega[at];
  auto error = [&](double log_zeta) {
    ShapingFilter t = f;
    t.zeta = std::exp(log_zeta);
    t.gain = std::sqrt(4.0 * t.zeta * t.omega0 * variance);
    double e = 0;
    for (size_t i = 0; i < density.size(); ++i) {
      if (density[i] < 1e-3 * peak || omega[i] <= 0) continue;
      const double d = std::log(t.density(omega[i])) - std::log(density[i]);
      e += d * d;
    }
    return e;
  };
  double lo = std::log(0.01), hi = std::log(2.0);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double ea = error(a), eb = error(b);
  for (int i = 0; i < 100 && hi - lo > 1e-10; ++i) {
    if (ea < eb) {
      hi = b;
      b = a;
      eb = ea;
      a = hi - g * (hi - lo);
      ea = error(a);
    } else {
      lo = a;
      a = b;
      ea = eb;
      b = lo + g * (hi - lo);
      eb = error(b);
    }
  }
  f.zeta = std::exp(0.5 * (lo + hi));
  f.gain = std::sqrt(4.0 * f.zeta * f.omega0 * variance);
  return f;
}

SampledFilter sample_filter(const ShapingFilter& f, double Ts) {
  Eigen::Matrix2d F;
  F << 0, 1, -f.omega0 * f.omega0, -2.0 * f.zeta * f.omega0;
  Eigen::Matrix2d BBt = Eigen::Matrix2d::Zero();
  BBt(1, 1) = 1.0;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M.topLeftCorner<2, 2>() = -F * Ts;
  M.topRightCorner<2, 2>() = BBt * Ts;
  M.bottomRightCorner<2, 2>() = F.transpose() * Ts;
  const Eigen::Matrix4d E = M.exp();
  SampledFilter s;
  s.Phi = E.bottomRightCorner<2, 2>().transpose();
  s.Qd = s.Phi * E.topRightCorner<2, 2>();
  s.Qd = 0.5 * (s.Qd + s.Qd.transpose()).eval();
  s.C << 0, f.gain;
  return s;
}

}  // namespace auvdive
