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

// Parsers for the scenario's names ("none", "pierson-moskowitz", "jonswap";
// "peak", "mean", "zero-crossing"). Return false on anything else.
bool parse_spectrum(const std::string& name, SpectrumType* out);
bool parse_period_convention(const std::string& name, PeriodConvention* out);

struct SeaSpec {
  SpectrumType spectrum = SpectrumType::kPiersonMoskowitz;
  double significant_height = 0.88;  // Hs [m]
  double period = 7.5;               // [s], the period named by `convention`
  PeriodConvention convention = PeriodConvention::kPeak;
  double jonswap_gamma = 3.3;        // peak enhancement (JONSWAP only)
  double heading = 0.7853981633974483;  // [rad], 0 = following sea
  int components = 271;
  double omega_min = 0.3;  // band of the components [rad/s]
  double omega_max = 3.0;
  std::uint64_t seed = 1;
};

// The one-sided target spectrum S(omega) [m^2 s / rad] of the spec.
double spectral_density(const SeaSpec& spec, double omega);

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
};

class WaveField {
 public:
  // Draws the components of `spec` from its seed.
  explicit WaveField(const SeaSpec& spec);
  // A flat, still sea.
  static std::shared_ptr<const WaveField> calm();

  const SeaSpec& spec() const { return spec_; }
  bool is_calm() const { return components_.empty(); }
  const std::vector<WaveComponent>& components() const { return components_; }

  // Elevation (up +) at earth (x, y) and time t.
  double elevation(double t, double x, double y = 0.0) const;
  // Kinematics at n points at time t; depth is below the mean surface (down +).
  void kinematics(double t, const double* x, const double* y, const double* depth, int n,
                  PointKinematics* out) const;
  // Elevation on a grid: out[j * nx + i] at (x0 + i dx, y0 + j dy), for the
  // renderer's sea surface.
  void elevation_grid(double t, double x0, double y0, double dx, double dy, int nx, int ny,
                      float* out) const;

 private:
  SeaSpec spec_;
  std::vector<WaveComponent> components_;
  // Precomputed per component: k cos(heading), k sin(heading).
  std::vector<double> kx_, ky_;
};

}  // namespace auvdive::ocean
