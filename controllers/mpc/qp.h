// One dense QP interface for the predictive controllers, with
// interchangeable backends (controllers/mpc/hildreth.h,
// controllers/mpc/active_set.h):
//
//   minimize  1/2 x' E x + F' x + rho * sum_{i in S} max(0, M_i x - gamma_i)
//   subject to  M_i x <= gamma_i  for the rows i not in S
//
// E must be symmetric positive definite (n x n), M is m x n (m may be 0).
// S = [soft_begin, soft_end) are soft rows with the exact (L1) penalty rho:
// the same as giving each of them a slack s_i >= 0, M_i x - s_i <= gamma_i,
// at the cost rho s_i, with the slacks eliminated. Its dual is the hard
// problem's dual with the soft multipliers capped at rho, so both backends
// handle it without extra variables, and the soft solution is the hard one
// whenever the hard problem is feasible with multipliers below rho.
//
// Multipliers follow the sign convention E x + F + M' lambda = 0 with
// lambda >= 0 and lambda_i (gamma_i - M_i x) = 0 for hard rows, and for soft
// rows 0 <= lambda_i <= rho, lambda_i = 0 where M_i x < gamma_i and
// lambda_i = rho where M_i x > gamma_i.
//
// The problem is passed as views (Eigen::Ref), so a caller can keep the
// data in preallocated buffers and solve a sub-block without copying.
// Backends keep their own workspace and do not allocate once it has grown
// to the largest problem seen; QpResult's vectors are resized (allocated)
// only when n or m change.
#pragma once

#include <Eigen/Dense>
#include <memory>

namespace auvdive {

// The problem, as views into the caller's data (valid while that data is).
struct QpProblem {
  Eigen::Ref<const Eigen::MatrixXd> E;      // n x n Hessian, symmetric positive definite
  Eigen::Ref<const Eigen::VectorXd> F;      // n linear term
  Eigen::Ref<const Eigen::MatrixXd> M;      // m x n constraint matrix (column-major: the
                                            // products M x over all rows are what costs)
  Eigen::Ref<const Eigen::VectorXd> gamma;  // m right-hand side
  int soft_begin = 0;                       // first soft row
  int soft_end = 0;           // one past the last soft row (empty range: all rows hard)
  double soft_penalty = 0.0;  // rho > 0 when there are soft rows
  // Optional initial multipliers (size m, or more: the first m are used, so
  // that a caller can keep them in a buffer sized for its largest problem),
  // e.g. the previous sample's. Dual coordinate methods start from them;
  // the active-set method ignores them.
  const Eigen::VectorXd* dual_start = nullptr;
};

enum class QpStatus {
  kOptimal,      // KKT conditions hold to the backend's tolerance
  kApproximate,  // iteration cap reached; max_violation says how far from feasible
  kInfeasible,   // the hard rows contradict each other (or a hard zero row has gamma < 0)
};
const char* qp_status_name(QpStatus s);

struct QpResult {
  QpStatus status = QpStatus::kOptimal;
  Eigen::VectorXd x;            // n: the solution (always finite)
  Eigen::VectorXd multipliers;  // m: lambda >= 0 (zero for inactive rows)
  int iterations = 0;           // backend-specific count (sweeps or active-set changes)
  double max_violation = 0.0;   // max(0, max (M_i x - gamma_i)) over the hard rows
  double soft_violation = 0.0;  // the same over the soft rows (the relaxation used)
};

// A QP backend. solve() throws std::invalid_argument on inconsistent sizes,
// a non-finite problem or an E that is not positive definite; every other
// outcome is a status.
class QpSolver {
 public:
  virtual ~QpSolver() = default;
  virtual const char* name() const = 0;
  virtual void solve(const QpProblem& problem, QpResult* result) = 0;
};

// The backends the controllers can choose from.
enum class QpBackend {
  kActiveSet,  // Goldfarb-Idnani dual active-set method: exact, the reference
  kHildreth,   // the paper's dual coordinate method (Hildreth's procedure)
};
// The name scenario files use ("active-set", "hildreth").
const char* qp_backend_name(QpBackend backend);

// Settings of each backend, with the defaults of the scenario schema.
struct HildrethSettings {
  int max_iterations = 200;  // sweeps (full or over the working set)
  double tolerance = 1e-8;   // largest move of a sweep, relative to the solution's size
  // Over-relaxation omega in (0, 2) of each coordinate step (projected SOR;
  // 1 is the paper's plain Hildreth / projected Gauss-Seidel step).
  double relaxation = 1.0;
  // Finish with the active-set polish of hildreth.h: the equality problem
  // on the sweeps' active set, accepted only when every KKT condition holds
  // (false: the paper's sweeps alone).
  bool polish = true;
};
struct ActiveSetSettings {
  int max_iterations = 1000;            // additions plus removals of constraints
  double feasibility_tolerance = 1e-9;  // relative to 1 + |gamma_i|
};

std::unique_ptr<QpSolver> make_qp_solver(QpBackend backend, const HildrethSettings& hildreth = {},
                                         const ActiveSetSettings& active_set = {});

// The KKT residuals of a result, each in the problem's own units.
struct KktResiduals {
  double stationarity = 0.0;  // max |E x + F + M' lambda|
  double primal = 0.0;        // max(0, max (M_i x - gamma_i)) over the hard rows
  double dual = 0.0;          // how far some lambda_i lies outside [0, rho_i]
  // max |lambda_i (gamma_i - M_i x)| over the hard rows; over the soft rows
  // lambda_i (gamma_i - M_i x)+ and (rho - lambda_i) (M_i x - gamma_i)+.
  double complementarity = 0.0;
};
KktResiduals kkt_residuals(const QpProblem& problem, const QpResult& result);

// Cholesky factorization in place: on return the lower triangle of A holds
// L with L L' = A (the strict upper triangle is left untouched). Returns
// false when A is not (numerically) positive definite.
bool cholesky_in_place(Eigen::Ref<Eigen::MatrixXd> A);

// The dot product of n values a[0], a[stride], ... with x: the inner loop
// of the backends (a column of a column-major matrix with stride 1, a row
// with its outer stride), kept plain because n is small and Eigen's
// dynamic-size set-up would dominate.
inline double dot_n(const double* a, const double* x, int n, Eigen::Index stride = 1) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += a[k * stride] * x[k];
  return s;
}
// out = M x - gamma, as one axpy per column of M (M is tall and narrow:
// this is what Eigen's general product does slowest at these sizes).
inline void constraint_residual(const Eigen::Ref<const Eigen::MatrixXd>& M, const double* x,
                                const Eigen::Ref<const Eigen::VectorXd>& gamma,
                                Eigen::Ref<Eigen::VectorXd> out) {
  out = -gamma;
  for (Eigen::Index j = 0; j < M.cols(); ++j) out += x[j] * M.col(j);
}
// Row i of M times x.
inline double row_dot(const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index i, const double* x) {
  return dot_n(M.data() + i, x, static_cast<int>(M.cols()), M.outerStride());
}

// Largest violation max(0, max (M_i x - gamma_i)) over the hard rows, and
// (if soft_violation is given) over the soft rows.
double max_constraint_violation(const QpProblem& problem,
                                const Eigen::Ref<const Eigen::VectorXd>& x,
                                double* soft_violation = nullptr);

// Whether row i is soft.
inline bool is_soft_row(const QpProblem& p, int i) {
  return i >= p.soft_begin && i < p.soft_end;
}

// Throws std::invalid_argument unless the sizes agree, the data are finite
// and the soft range and penalty make sense.
void check_qp_problem(const QpProblem& problem);
// The same without the finiteness of the data, which the backends check
// on the way (a non-finite E fails its factorization, a non-finite F, M or
// gamma shows in the first iterate) instead of reading every entry twice.
void check_qp_shape(const QpProblem& problem);

}  // namespace auvdive
