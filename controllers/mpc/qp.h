// One dense QP interface for the predictive controllers, with
// interchangeable backends (controllers/mpc/hildreth.h,
// controllers/mpc/active_set.h):
//
//   minimize  1/2 x' E x + F' x   subject to   M x <= gamma
//
// E must be symmetric positive definite (n x n), M is m x n (m may be 0).
// Multipliers follow the sign convention E x + F + M' lambda = 0,
// lambda >= 0, lambda_i (gamma_i - M_i x) = 0 at the optimum.
//
// The problem is passed as views (Eigen::Ref), so a caller can keep the
// data in preallocated buffers and solve a sub-block without copying.
// Backends keep their own workspace and do not allocate once it has grown
// to the largest problem seen.
#pragma once

#include <Eigen/Dense>
#include <memory>

namespace auvdive {

using RowMatrixXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The problem, as views into the caller's data (valid while that data is).
struct QpProblem {
  Eigen::Ref<const Eigen::MatrixXd> E;      // n x n Hessian, symmetric positive definite
  Eigen::Ref<const Eigen::VectorXd> F;      // n linear term
  Eigen::Ref<const RowMatrixXd> M;          // m x n constraint matrix
  Eigen::Ref<const Eigen::VectorXd> gamma;  // m right-hand side
  // Optional initial multipliers (size m), e.g. the previous sample's.
  // Dual coordinate methods start from them; the active-set method ignores them.
  const Eigen::VectorXd* dual_start = nullptr;
};

enum class QpStatus {
  kOptimal,      // KKT conditions hold to the backend's tolerance
  kApproximate,  // iteration cap reached; max_violation says how far from feasible
  kInfeasible,   // the constraints contradict each other (or a zero row has gamma < 0)
};
const char* qp_status_name(QpStatus s);

struct QpResult {
  QpStatus status = QpStatus::kOptimal;
  Eigen::VectorXd x;            // n: the solution (always finite)
  Eigen::VectorXd multipliers;  // m: lambda >= 0 (zero for inactive rows)
  int iterations = 0;           // backend-specific count (sweeps or active-set changes)
  double max_violation = 0.0;   // max(0, max_i (M x - gamma)_i) of the returned x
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
// Parses "active-set", "hildreth"; returns false on anything else.
bool parse_qp_backend(const char* name, QpBackend* out);
const char* qp_backend_name(QpBackend backend);

// Settings of each backend, with the defaults of the scenario schema.
struct HildrethSettings {
  int max_iterations = 200;  // sweeps (full or over the working set)
  double tolerance = 1e-8;   // largest move of a sweep, relative to the solution's size
};
struct ActiveSetSettings {
  int max_iterations = 1000;            // additions plus removals of constraints
  double feasibility_tolerance = 1e-9;  // relative to 1 + |gamma_i|
};

std::unique_ptr<QpSolver> make_qp_solver(QpBackend backend, const HildrethSettings& hildreth = {},
                                         const ActiveSetSettings& active_set = {});

// The KKT residuals of a result, each in the problem's own units.
struct KktResiduals {
  double stationarity = 0.0;     // max |E x + F + M' lambda|
  double primal = 0.0;           // max(0, max (M x - gamma))
  double dual = 0.0;             // max(0, -min lambda)
  double complementarity = 0.0;  // max |lambda_i (gamma_i - M_i x)|
};
KktResiduals kkt_residuals(const QpProblem& problem, const QpResult& result);

// Cholesky factorization in place: on return the lower triangle of A holds
// L with L L' = A (the strict upper triangle is left untouched). Returns
// false when A is not (numerically) positive definite.
bool cholesky_in_place(Eigen::Ref<Eigen::MatrixXd> A);

// The dot product of n contiguous values (a row of a row-major M, a column
// of a column-major matrix) with x: the inner loop of the backends, kept
// plain because n is small and Eigen's dynamic-size set-up would dominate.
inline double dot_n(const double* a, const double* x, int n) {
  double s = 0.0;
  for (int k = 0; k < n; ++k) s += a[k] * x[k];
  return s;
}

// Largest violation max(0, max_i (M x - gamma)_i).
double max_constraint_violation(const QpProblem& problem,
                                const Eigen::Ref<const Eigen::VectorXd>& x);

// Throws std::invalid_argument unless the sizes agree and the data are finite.
void check_qp_problem(const QpProblem& problem);

}  // namespace auvdive
