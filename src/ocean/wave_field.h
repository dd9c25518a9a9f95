// One seeded irregular-sea realization: spectra, discretization into
// components, and deep-water linear kinematics at many points.
//
// A WaveField is immutable once built and is shared read-only (through
// std::shared_ptr<const WaveField>) by the plant's wave forces, the
// buoyancy surface and the renderer's sea surface, so what a video shows is
// what the vehicle felt. It is safe to use from several threads.
//
// Frames: earth x is the vehicle's course (the vehicle runs along +x), y to
// starboard, depth d positive down below the mean free surface. Elevation
// eta is positive up. Vertical water velocity and acceleration are positive
// DOWN (SNAME, like the vehicle's heave). The waves travel in the direction
// at `heading` from the course: heading 0 = following sea (waves travel
// along +x with the vehicle), 180 deg = head sea.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace auvdive::ocean {

enum class SpectrumType { kNone, kPiersonMoskowitz, kJonswap };
enum class PeriodConvention { kPeak, kMean, kZeroCrossing };

struct SeaSpec {
  SpectrumType spectrum = SpectrumType::kPiersonMoskowitz;
  double significant_height = 0.88;  // Hs [m]
  double period = 7.5;               // [s], the period named by `convention`
  PeriodConvention convention = PeriodConvention::kPeak;
  double jonswap_gamma = 3.3;           // peak enhancement (JONSWAP only)
  double heading = 0.7853981633974483;  // [rad], 0 = following sea
  int components = 271;
  double omega_min = 0.3;  // band of the components [rad/s]
  double omega_max = 3.0;
  std::uint64_t seed = 1;
};

// The one-sided target spectrum S(omega) [m^2 s / rad] of the spec.
// (Builds a TargetSpectrum each call; use TargetSpectrum in loops.)
double spectral_density(const SeaSpec& spec, double omega);

// Checks a spec; throws std::invalid_argument naming the bad field.
void validate_sea_spec(const SeaSpec& spec);

// The target spectrum of a spec with its constants resolved once:
//
//   Pierson-Moskowitz (two-parameter, Bretschneider / ITTC):
//     S(w) = 5/16 Hs^2 w0^4 w^-5 exp(-5/4 (w0/w)^4),  m0 = Hs^2/16
//   JONSWAP: the same shape times gamma^r, r = exp(-(w - w0)^2 / (2 s^2 w0^2)),
//     s = 0.07 below the peak and 0.09 above, times a normalization factor
//     computed so that m0 = Hs^2/16 exactly (not the 1 - 0.287 ln gamma fit).
//
// The peak frequency w0 follows from spec.period through the named
// convention, with the moments of the spectrum over (0, inf):
// T1 = 2 pi m0/m1 (mean), Tz = 2 pi sqrt(m0/m2) (zero-crossing). For PM,
// T0 = 1.2957 T1 = 1.4077 Tz.
class TargetSpectrum {
 public:
  explicit TargetSpectrum(const SeaSpec& spec);
  // S(omega) [m^2 s / rad]; 0 for omega <= 0 and for SpectrumType::kNone.
  double density(double omega) const;
  double peak_frequency() const { return omega_peak_; }  // w0 [rad/s]
  double peak_period() const;                            // T0 = 2 pi / w0 [s]
  // The spectral moment m_n = int_lo^hi S(w) w^n dw, by quadrature
  // (hi = infinity allowed).
  double moment(int order, double omega_lo, double omega_hi) const;
  // The same over (0, inf), from the closed form (PM) or quadrature.
  double moment(int order) const;
  // JONSWAP normalization factor (1 for PM).
  double normalization() const { return norm_; }

 private:
  SpectrumType type_;
  double hs_;
  double omega_peak_ = 0.0;
  double gamma_ = 1.0;
  double norm_ = 1.0;
};

// The ratio m_n / m0 of the unit spectrum shape (w0 = 1, Hs = 1) over
// (0, inf) for PM (gamma = 1) or JONSWAP with peak factor gamma.
double shape_moment_ratio(double gamma, int order);

struct WaveComponent {
  double omega;      // [rad/s]
  double k;          // deep-water wavenumber omega^2 / g [rad/m]
  double amplitude;  // sqrt(2 S(omega) d_omega) [m]
  double phase;      // [rad]
};

// Water motion at one point.
struct PointKinematics {
  double eta = 0;  // free-surface elevation above the point's (x, y), up + [m]
  double u = 0;    // horizontal orbital velocity along the course (+x) [m/s]
  double w = 0;    // vertical orbital velocity, DOWN + [m/s]
  double du = 0;   // horizontal orbital acceleration along +x [m/s^2]
  double dw = 0;   // vertical orbital acceleration, DOWN + [m/s^2]
  // Across the course (y, starboard +): sin(heading) times the velocity and
  // acceleration along the travel direction (the 6-DOF loads use them).
  double v = 0;   // [m/s]
  double dv = 0;  // [m/s^2]
};

// The discretization of a WaveField from spec.seed: N equal bins over
// [omega_min, omega_max]; std::mt19937_64 seeded with the seed; for each
// component i in order, first the frequency's position in its bin, then
// the phase, each from one 64-bit draw mapped to [0, 1) as
// (draw >> 11) * 2^-53 (no std::uniform_real_distribution, so a seed gives
// the same sea on every platform). a_i = sqrt(2 S(omega_i) d_omega).
class WaveField {
 public:
  // Draws the components of `spec` from its seed. Throws
  // std::invalid_argument on a bad spec.
  explicit WaveField(const SeaSpec& spec);
  // Given components (for regular waves and tests); spec.heading is used,
  // the rest of spec is kept for reference only.
  WaveField(const SeaSpec& spec, std::vector<WaveComponent> components);
  // A flat, still sea.
  static std::shared_ptr<const WaveField> calm();
  // One regular wave eta = amplitude cos(omega t - k x_heading + phase).
  static std::shared_ptr<const WaveField> regular(double amplitude, double omega, double heading,
                                                  double phase = 0.0);

  // The moment sum_i a_i^2 / 2 omega_i^n of the components (n = 0: the
  // variance of the elevation at a fixed point).
  double spectral_moment(int order) const;

  const SeaSpec& spec() const { return spec_; }
  bool is_calm() const { return components_.empty(); }
  const std::vector<WaveComponent>& components() const { return components_; }

  // Elevation (up +) at earth (x, y) and time t.
  double elevation(double t, double x, double y = 0.0) const;
  // Kinematics at n points at time t; depth is below the mean surface (down +).
  // y or depth may be null (all zero).
  // Above the mean surface (depth < 0) the velocities and accelerations
  // are those at depth 0 (no exponential growth). Points equally spaced on
  // a straight line (strips on a hull) take the faster kinematics_on_line.
  void kinematics(double t, const double* x, const double* y, const double* depth, int n,
                  PointKinematics* out) const;
  // Kinematics at n equally spaced points on a line:
  // point p at (x0 + p sx, y0 + p sy, depth0 + p sdepth). Advances each
  // component's phasor from point to point with one complex product
  // instead of trigonometric calls per point.
  void kinematics_on_line(double t, double x0, double y0, double depth0, double sx, double sy,
                          double sdepth, int n, PointKinematics* out) const;
  // The direction cosine of the waves' travel on the course, cos(heading):
  // u = cos(heading) * (orbital velocity along the travel direction).
  double course_cosine() const { return cos_heading_; }
  // sin(heading): v = sin(heading) * (that velocity), across the course.
  double course_sine() const { return sin_heading_; }
  // Elevation on a grid: out[j * nx + i] at (x0 + i dx, y0 + j dy), for the
  // renderer's sea surface.
  void elevation_grid(double t, double x0, double y0, double dx, double dy, int nx, int ny,
                      float* out) const;

 private:
  SeaSpec spec_;
  std::vector<WaveComponent> components_;
  void precompute();

  // Precomputed per component: k cos(heading), k sin(heading).
  std::vector<double> kx_, ky_;
  // The components again as arrays padded with zero-amplitude components
  // to a multiple of the kernels' lane count.
  std::vector<double> omega_, k_, amp_, phase_;
  double cos_heading_ = 1.0, sin_heading_ = 0.0;
};

}  // namespace auvdive::ocean
