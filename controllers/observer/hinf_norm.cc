#include "controllers/observer/hinf_norm.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

namespace auvdive {
namespace {

constexpr int kGridPoints = 1024;
constexpr int kRefinedPeaks = 8;
constexpr double kFrequencyTolerance = 1e-10;

// Golden-section search for the maximum of f on [lo, hi].
template <typename F>
std::pair<double, double> golden_section_max(F f, double lo, double hi) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > kFrequencyTolerance) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - r * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + r * (b - a);
      fd = f(d);
    }
  }
  const double t = 0.5 * (a + b);
  return {t, f(t)};
}

}  // namespace

double spectral_radius(const Eigen::MatrixXd& A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("spectral_radius: A is not square");
  if (A.size() == 0) return 0.0;
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues().cwiseAbs().maxCoeff();
}

double frequency_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                      double theta) {
  const Eigen::Index n = A.rows();
  const std::complex<double> z = std::polar(1.0, theta);
  const Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
  const Eigen::MatrixXcd H =
      C.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>());
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(H).singularValues()(0);
}

HinfNorm discrete_hinf_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& C) {
  if (A.rows() != A.cols() || B.rows() != A.rows() || C.cols() != A.rows() || A.size() == 0 ||
      B.cols() == 0 || C.rows() == 0) {
    throw std::invalid_argument("discrete_hinf_norm: A must be n x n, B n x m and C p x n");
  }
  if (!A.allFinite() || !B.allFinite() || !C.allFinite()) {
    throw std::invalid_argument("discrete_hinf_norm: non-finite matrix entry");
  }
  HinfNorm out;
  const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  if (eig.cwiseAbs().maxCoeff() >= 1.0) {
    out.norm = std::numeric_limits<double>::infinity();
    return out;
  }

  // the grid: uniform on [0, pi] plus the angles of the poles
  std::vector<double> grid;
  for (int i = 0; i <= kGridPoints; ++i) grid.push_back(M_PI * i / kGridPoints);
  for (Eigen::Index i = 0; i < eig.size(); ++i) grid.push_back(std::abs(std::arg(eig[i])));
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  std::vector<double> gain(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) gain[i] = frequency_gain(A, B, C, grid[i]);

  // local maxima of the grid, best first
  std::vector<std::size_t> peaks;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const bool left = (i == 0) || gain[i] >= gain[i - 1];
    const bool right = (i + 1 == grid.size()) || gain[i] >= gain[i + 1];
    if (left && right) peaks.push_back(i);
  }
  std::sort(peaks.begin(), peaks.end(),
            [&](std::size_t a, std::size_t b) { return gain[a] > gain[b]; });
  if (peaks.size() > kRefinedPeaks) peaks.resize(kRefinedPeaks);

  // refine each peak between its grid neighbours
  out.norm = -1.0;
  auto f = [&](double t) { return frequency_gain(A, B, C, t); };
  for (std::size_t i : peaks) {
    const double lo = grid[i == 0 ? 0 : i - 1];
    const double hi = grid[i + 1 == grid.size() ? i : i + 1];
    auto [t, g] = golden_section_max(f, lo, hi);
    if (gain[i] > g) {  // the grid point itself may be the maximum (an end point)
      t = grid[i];
      g = gain[i];
    }
    if (g > out.norm) {
      out.norm = g;
      out.frequency = t;
    }
  }
  return out;
}

HinfNorm discrete_hinf_norm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return discrete_hinf_norm(A, B, Eigen::MatrixXd::Identity(A.rows(), A.rows()));
}

}  // namespace auvdive
