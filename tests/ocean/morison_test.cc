// Morison strip loads: the strip formula, the hull profile, and a fixed
// horizontal cylinder in a regular wave against the closed-form amplitude.
#include "src/ocean/morison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace auvdive::ocean {
namespace {

constexpr double kRho = kWaterDensity;

TEST(MorisonTest, StripForceIsInertiaOnFluidAccelerationPlusRelativeDrag) {
  const MorisonCoefficients c{0.65, 1.95};
  const double D = 0.99, dx = 0.5, A = M_PI / 4 * D * D;
  EXPECT_NEAR(morison_strip_force(D, dx, 0.0, 0.2, c), kRho * 1.95 * A * 0.2 * dx, 1e-9);
  EXPECT_NEAR(morison_strip_force(D, dx, 0.3, 0.0, c), 0.5 * kRho * 0.65 * D * 0.09 * dx, 1e-9);
  // drag follows the sign of the relative velocity (down +)
  EXPECT_NEAR(morison_strip_force(D, dx, -0.3, 0.0, c), -0.5 * kRho * 0.65 * D * 0.09 * dx, 1e-9);
}

TEST(MorisonTest, HullStripsCoverTheHull) {
  const HullStrips cyl = make_hull_strips(5.94, 0.99, 16);
  ASSERT_EQ(cyl.x.size(), 16u);
  EXPECT_NEAR(std::accumulate(cyl.dx.begin(), cyl.dx.end(), 0.0), 5.94, 1e-12);
  EXPECT_NEAR(std::accumulate(cyl.x.begin(), cyl.x.end(), 0.0), 0.0, 1e-12);  // centred
  EXPECT_NEAR(cyl.x.front(), -5.94 / 2 + 5.94 / 32, 1e-12);
  for (double d : cyl.diameter) EXPECT_EQ(d, 0.99);
  // a shaped hull: an elliptic nose and conical tail, full diameter between;
  // its volume tends to the solid's, (1 - 1/3 f_nose - 2/3 f_tail) pi D^2/4 L
  const HullStrips shaped = make_hull_strips(6.0, 1.0, 3000, 0.2, 0.3);
  double volume = 0;
  for (std::size_t j = 0; j < shaped.x.size(); ++j) {
    volume += M_PI / 4 * shaped.diameter[j] * shaped.diameter[j] * shaped.dx[j];
  }
  EXPECT_NEAR(volume / (M_PI / 4 * 6.0), 1.0 - 0.2 / 3 - 0.3 * 2 / 3, 1e-4);
  EXPECT_LT(shaped.diameter.back(), 0.1);    // nose tip (forward, x > 0)
  EXPECT_LT(shaped.diameter.front(), 0.01);  // tail tip
  EXPECT_EQ(shaped.diameter[1500], 1.0);
  EXPECT_THROW(make_hull_strips(0.0, 1.0, 4), std::invalid_argument);
  EXPECT_THROW(make_hull_strips(1.0, 1.0, 0), std::invalid_argument);
  EXPECT_THROW(make_hull_strips(1.0, 1.0, 4, 0.7, 0.6), std::invalid_argument);
}

// The load's amplitude from two samples a quarter period apart.
HullLoad amplitude(const WaveField& f, const HullStrips& s, const MorisonCoefficients& c,
                   const HullMotion& m, double omega) {
  const HullLoad a = morison_hull_load(f, s, c, m, 2.0);
  const HullLoad b = morison_hull_load(f, s, c, m, 2.0 + M_PI / 2 / omega);
  return {std::hypot(a.heave_force, b.heave_force), std::hypot(a.pitch_moment, b.pitch_moment)};
}

// Beam sea (crests parallel to the hull): every strip in phase, so
// Z = rho Cm A L a w^2 e^{-kd} cos(psi) and no moment.
TEST(MorisonTest, FixedCylinderInABeamSeaInertia) {
  const double a = 0.44, omega = 0.838, k = omega * omega / kGravity, d = 3.5;
  const double L = 5.94, D = 0.99, A = M_PI / 4 * D * D;
  const auto f = WaveField::regular(a, omega, M_PI / 2, 0.4);
  const HullStrips s = make_hull_strips(L, D, 16);
  HullMotion m;
  m.depth = d;
  const HullLoad amp = amplitude(*f, s, {0.0, 1.95}, m, omega);
  EXPECT_NEAR(amp.heave_force / (kRho * 1.95 * A * L * a * omega * omega * std::exp(-k * d)), 1.0,
              1e-9);
  EXPECT_NEAR(amp.pitch_moment, 0.0, 1e-6);
}

// Drag only: Z = 1/2 rho Cd D L (a w e^{-kd})^2 sin|sin| at its peak.
TEST(MorisonTest, FixedCylinderInABeamSeaDrag) {
  const double a = 0.44, omega = 0.838, k = omega * omega / kGravity, d = 3.5;
  const double L = 5.94, D = 0.99;
  const auto f = WaveField::regular(a, omega, M_PI / 2, 0.0);
  const HullStrips s = make_hull_strips(L, D, 16);
  HullMotion m;
  m.depth = d;
  // w = a w e^{-kd} sin(psi) peaks where psi = pi/2: t = pi/2 / omega at x = 0.
  const HullLoad peak = morison_hull_load(*f, s, {0.65, 0.0}, m, M_PI / 2 / omega);
  const double w_amp = a * omega * std::exp(-k * d);
  EXPECT_NEAR(peak.heave_force / (0.5 * kRho * 0.65 * D * L * w_amp * w_amp), 1.0, 1e-9);
  // The body moving with the water feels no drag.
  m.w = w_amp;
  EXPECT_NEAR(morison_hull_load(*f, s, {0.65, 0.0}, m, M_PI / 2 / omega).heave_force, 0.0, 1e-6);
}

// Head or following sea: the strips sample the wave along the hull, and the
// midpoint rule on 400 strips converges to the integrals
//   Z = rho Cm A a w^2 e^{-kd} int cos(psi0 - kx) dx  -> amplitude (2/k) sin(kh)
//   M = -rho Cm A a w^2 e^{-kd} int x cos(psi0 - kx) dx
//       -> amplitude 2 (sin(kh)/k^2 - h cos(kh)/k), h = L/2.
TEST(MorisonTest, FixedCylinderInAFollowingSeaMatchesTheClosedForm) {
  const double a = 0.3, omega = 2.0, k = omega * omega / kGravity, d = 1.0;
  const double L = 5.94, D = 0.99, A = M_PI / 4 * D * D, h = L / 2;
  for (double heading : {0.0, M_PI}) {
    const auto f = WaveField::regular(a, omega, heading, 1.1);
    const HullStrips s = make_hull_strips(L, D, 400);
    HullMotion m;
    m.x = 17.0;
    m.depth = d;
    const HullLoad amp = amplitude(*f, s, {0.0, 1.95}, m, omega);
    const double scale = kRho * 1.95 * A * a * omega * omega * std::exp(-k * d);
    EXPECT_NEAR(amp.heave_force / (scale * 2 / k * std::sin(k * h)), 1.0, 1e-5);
    EXPECT_NEAR(
        amp.pitch_moment / (scale * 2 * (std::sin(k * h) / (k * k) - h * std::cos(k * h) / k)), 1.0,
        1e-5);
  }
}

// SNAME signs: downward water acceleration pushes the hull down (Z > 0);
// a downward force on the bow alone pitches the nose down (M < 0).
TEST(MorisonTest, SnameSigns) {
  const auto f = WaveField::regular(0.5, 1.0, M_PI / 2, 0.0);  // dw > 0 at t = 0
  HullStrips bow;
  bow.x = {2.0};
  bow.diameter = {1.0};
  bow.dx = {1.0};
  HullMotion m;
  m.depth = 2.0;
  const HullLoad l = morison_hull_load(*f, bow, {0.0, 2.0}, m, 0.0);
  EXPECT_GT(l.heave_force, 0.0);
  EXPECT_NEAR(l.pitch_moment, -2.0 * l.heave_force, 1e-9);
  // In still water a hull sinking (w > 0) feels drag upward; pitching
  // nose-up (q > 0) the bow rises and the stern sinks: a nose-down moment.
  HullMotion sinking;
  sinking.depth = 3.0;
  sinking.w = 0.2;
  const HullStrips s = make_hull_strips(5.94, 0.99, 16);
  EXPECT_LT(morison_hull_load(*WaveField::calm(), s, {0.65, 1.95}, sinking, 0.0).heave_force, 0.0);
  HullMotion pitching;
  pitching.depth = 3.0;
  pitching.q = 0.1;
  const HullLoad p = morison_hull_load(*WaveField::calm(), s, {0.65, 1.95}, pitching, 0.0);
  EXPECT_LT(p.pitch_moment, 0.0);
  EXPECT_NEAR(p.heave_force, 0.0, 1e-9);
}

// The waves' share of the load: zero in still water whatever the motion,
// and the full load minus the still-water drag in waves.
TEST(MorisonTest, WaveShareExcludesStillWaterDrag) {
  const HullStrips s = make_hull_strips(5.94, 0.99, 16);
  HullMotion m;
  m.depth = 3.5;
  m.w = 0.3;
  m.q = -0.05;
  m.pitch = 0.05;
  const HullLoad calm = morison_wave_load(*WaveField::calm(), s, {0.65, 1.95}, m, 1.0);
  EXPECT_EQ(calm.heave_force, 0.0);
  EXPECT_EQ(calm.pitch_moment, 0.0);
  SeaSpec spec;
  const WaveField sea(spec);
  const HullLoad total = morison_hull_load(sea, s, {0.65, 1.95}, m, 10.0);
  const HullLoad still = morison_hull_load(*WaveField::calm(), s, {0.65, 1.95}, m, 10.0);
  const HullLoad share = morison_wave_load(sea, s, {0.65, 1.95}, m, 10.0);
  EXPECT_NEAR(share.heave_force, total.heave_force - still.heave_force, 1e-9);
  EXPECT_NEAR(share.pitch_moment, total.pitch_moment - still.pitch_moment, 1e-9);
}

// The paper's sea on a 5.94 m x 0.99 m hull at 3.5 m running at 1.832 m/s,
// inertia only: component i gives a force and moment of amplitude
//   rho Cm A a w^2 e^{-kd} (2/kc) sin(kc h)  and
//   rho Cm A a w^2 e^{-kd} 2 (sin(kc h)/kc^2 - h cos(kc h)/kc),
// kc = k cos(heading) the wavenumber along the hull, h = L/2, so the load's
// variance is the sum of their squares over 2. One hour of the strip sum
// (16 strips) agrees within 3 % (the midpoint rule is within 0.3 %; the
// rest is the finite record).
TEST(MorisonTest, IrregularSeaLoadVarianceMatchesTheComponentSum) {
  const SeaSpec spec;  // PM, Hs 0.88 m, T0 7.5 s, 45 deg, 271 components
  const WaveField sea(spec);
  const double L = 5.94, D = 0.99, A = M_PI / 4 * D * D, h = L / 2, d = 3.5, U = 1.832;
  double var_z = 0, var_m = 0;
  for (const WaveComponent& c : sea.components()) {
    const double kc = c.k * std::cos(spec.heading);
    const double amp = kRho * 1.95 * A * c.amplitude * c.omega * c.omega * std::exp(-c.k * d);
    const double z = amp * 2 / kc * std::sin(kc * h);
    const double m = amp * 2 * (std::sin(kc * h) / (kc * kc) - h * std::cos(kc * h) / kc);
    var_z += 0.5 * z * z;
    var_m += 0.5 * m * m;
  }
  const HullStrips strips = make_hull_strips(L, D, 16);
  double sz = 0, sm = 0;
  int n = 0;
  for (double t = 0; t < 3600; t += 0.1, ++n) {
    HullMotion motion;
    motion.x = U * t;
    motion.depth = d;
    const HullLoad l = morison_hull_load(sea, strips, {0.0, 1.95}, motion, t);
    sz += l.heave_force * l.heave_force;
    sm += l.pitch_moment * l.pitch_moment;
  }
  EXPECT_NEAR(std::sqrt(sz / n / var_z), 1.0, 0.03);
  EXPECT_NEAR(std::sqrt(sm / n / var_m), 1.0, 0.03);
  std::printf("inertia-only std: Z %.0f N (components %.0f), M %.0f N m (components %.0f)\n",
              std::sqrt(sz / n), std::sqrt(var_z), std::sqrt(sm / n), std::sqrt(var_m));
}

// The wetted fraction of a circle: half at the centre, the segment area
// r^2 (alpha - sin alpha) / 2 in between, smooth through the surface.
TEST(MorisonTest, SubmergedFractionOfASection) {
  EXPECT_EQ(submerged_fraction(1.0, 0.5), 1.0);
  EXPECT_EQ(submerged_fraction(-0.6, 0.5), 0.0);
  EXPECT_NEAR(submerged_fraction(0.0, 0.5), 0.5, 1e-15);
  EXPECT_NEAR(submerged_fraction(0.25, 0.5) + submerged_fraction(-0.25, 0.5), 1.0, 1e-15);
  // centre half a radius under: the dry cap subtends 2 acos(1/2) = 2 pi / 3
  const double cap = 2 * M_PI / 3;
  EXPECT_NEAR(submerged_fraction(0.25, 0.5), 1 - (cap - std::sin(cap)) / (2 * M_PI), 1e-12);
  EXPECT_NEAR(submerged_fraction(0.5 - 1e-9, 0.5), 1.0, 1e-12);
}

// A hull lifted clear of the water feels nothing; one half out, half.
TEST(MorisonTest, HullAboveTheSurfaceFeelsNoLoad) {
  const HullStrips s = make_hull_strips(5.94, 0.99, 16);
  HullMotion m;
  m.depth = -1.0;
  m.w = 0.5;
  EXPECT_EQ(morison_hull_load(*WaveField::calm(), s, {0.65, 1.95}, m, 0.0).heave_force, 0.0);
  m.depth = 0.0;
  const double half = morison_hull_load(*WaveField::calm(), s, {0.65, 1.95}, m, 0.0).heave_force;
  m.depth = 3.0;
  const double full = morison_hull_load(*WaveField::calm(), s, {0.65, 1.95}, m, 0.0).heave_force;
  EXPECT_NEAR(half / full, 0.5, 1e-12);
}

TEST(MorisonTest, MismatchedStripsAreRejected) {
  HullStrips s = make_hull_strips(5.94, 0.99, 4);
  s.dx.pop_back();
  EXPECT_THROW(morison_hull_load(*WaveField::calm(), s, {}, {}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace auvdive::ocean

namespace auvdive::ocean {
namespace {

TEST(MorisonTest, AxialWaveInertiaOnACylinderMatchesTheClosedForm) {
  // A uniform cylinder of length L at depth d in a regular wave at heading
  // beta: X = rho (1 + Ca) A int du dx with du = -a w^2 e^{-kd} cos(beta)
  // sin(w t - k cos(beta) x + phi), i.e.
  // X = -rho (1 + Ca) A a w^2 e^{-kd} cos(beta) (2 sin(kc L/2) / kc) sin(w t + phi).
  const double L = 5.94, D = 0.99, d = 3.5, a = 0.4, ca = 0.05;
  const HullStrips cyl = make_hull_strips(L, D, 60);
  for (double heading : {0.0, M_PI / 4, M_PI}) {
    for (double omega : {0.6, 1.2, 2.0}) {
      const auto wave = WaveField::regular(a, omega, heading, 0.3);
      const double k = omega * omega / kGravity, kc = k * std::cos(heading);
      const double span = std::abs(kc) > 1e-12 ? 2.0 * std::sin(0.5 * kc * L) / kc : L;
      const double A = M_PI / 4 * D * D;
      const double amp =
          kRho * (1 + ca) * A * a * omega * omega * std::exp(-k * d) * std::cos(heading) * span;
      double max_err = 0;
      for (double t = 0; t < 10; t += 0.37) {
        double X = 0;
        for (std::size_t j = 0; j < cyl.x.size(); ++j) {
          PointKinematics kin;
          const double depth = d;
          wave->kinematics(t, &cyl.x[j], nullptr, &depth, 1, &kin);
          X += axial_wave_inertia_force(D, cyl.dx[j], kin.du, ca);
        }
        max_err = std::max(max_err, std::abs(X - (-amp * std::sin(omega * t + 0.3))));
      }
      EXPECT_LT(max_err, 2e-3 * std::abs(amp) + 1e-9)
          << "heading " << heading << " omega " << omega;
    }
  }
}

}  // namespace
}  // namespace auvdive::ocean
