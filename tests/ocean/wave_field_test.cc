// Wave kinematics: against the formulas evaluated term by term with libm,
// the free-surface condition, decay with depth, the heading convention,
// reproducibility from the seed, and Hs from a one-hour record.
#include "src/ocean/wave_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace auvdive::ocean {
namespace {

SeaSpec paper_sea(std::uint64_t seed = 1) {
  SeaSpec s;
  s.seed = seed;
  return s;
}

// The kinematics summed term by term from the formulas of the header.
PointKinematics reference(const WaveField& f, double t, double x, double y, double d) {
  const double h = f.spec().heading;
  const double dd = std::max(d, 0.0);
  PointKinematics k;
  for (const WaveComponent& c : f.components()) {
    const double psi = c.omega * t - c.k * (x * std::cos(h) + y * std::sin(h)) + c.phase;
    const double e = std::exp(-c.k * dd);
    k.eta += c.amplitude * std::cos(psi);
    k.u += std::cos(h) * c.amplitude * c.omega * e * std::cos(psi);
    k.w += c.amplitude * c.omega * e * std::sin(psi);
    k.du += -std::cos(h) * c.amplitude * c.omega * c.omega * e * std::sin(psi);
    k.dw += c.amplitude * c.omega * c.omega * e * std::cos(psi);
  }
  return k;
}

void expect_close(const PointKinematics& a, const PointKinematics& b, double tol,
                  const std::string& where) {
  EXPECT_NEAR(a.eta, b.eta, tol) << where;
  EXPECT_NEAR(a.u, b.u, tol) << where;
  EXPECT_NEAR(a.w, b.w, tol) << where;
  EXPECT_NEAR(a.du, b.du, tol) << where;
  EXPECT_NEAR(a.dw, b.dw, tol) << where;
}

TEST(WaveFieldTest, ArbitraryPointsMatchTheTermByTermSum) {
  const WaveField f(paper_sea());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-500, 500), ud(-1, 40), ut(0, 4000);
  std::vector<double> x(37), y(37), d(37);
  for (int p = 0; p < 37; ++p) {
    x[p] = ux(rng);
    y[p] = ux(rng);
    d[p] = ud(rng);
  }
  for (int rep = 0; rep < 4; ++rep) {
    const double t = ut(rng);
    std::vector<PointKinematics> out(37);
    f.kinematics(t, x.data(), y.data(), d.data(), 37, out.data());
    for (int p = 0; p < 37; ++p) {
      expect_close(out[p], reference(f, t, x[p], y[p], d[p]), 1e-11, "point " + std::to_string(p));
    }
  }
}

TEST(WaveFieldTest, PointsOnALineMatchTheTermByTermSum) {
  for (double heading : {0.0, M_PI / 4, M_PI, -2.0}) {
    SeaSpec s = paper_sea();
    s.heading = heading;
    const WaveField f(s);
    // a pitched 6 m hull: 32 strips from stern to bow, bow shallower
    const int n = 32;
    const double x0 = 1234.5, d0 = 3.8, sx = 6.0 / n * std::cos(0.1), sd = -6.0 / n * std::sin(0.1);
    std::vector<double> x(n), y(n, 7.0), d(n);
    for (int p = 0; p < n; ++p) {
      x[p] = x0 + p * sx;
      d[p] = d0 + p * sd;
    }
    std::vector<PointKinematics> line(n), detected(n);
    f.kinematics_on_line(987.6, x0, 7.0, d0, sx, 0.0, sd, n, line.data());
    f.kinematics(987.6, x.data(), y.data(), d.data(), n, detected.data());
    for (int p = 0; p < n; ++p) {
      const PointKinematics r = reference(f, 987.6, x[p], y[p], d[p]);
      expect_close(line[p], r, 1e-11, "line point " + std::to_string(p));
      expect_close(detected[p], r, 1e-11, "detected point " + std::to_string(p));
    }
    // A line that rises out of the water clamps its decay at the surface.
    f.kinematics_on_line(5.0, 0.0, 0.0, 0.5, 0.1, 0.0, -0.1, 10, line.data());
    for (int p = 0; p < 10; ++p) {
      expect_close(line[p], reference(f, 5.0, 0.1 * p, 0.0, 0.5 - 0.1 * p), 1e-11,
                   "rising point " + std::to_string(p));
    }
  }
}

TEST(WaveFieldTest, ElevationAndGridMatchTheTermByTermSum) {
  const WaveField f(paper_sea(5));
  EXPECT_NEAR(f.elevation(12.0, 3.0, -4.0), reference(f, 12.0, 3.0, -4.0, 0).eta, 1e-12);
  const int nx = 40, ny = 7;
  std::vector<float> grid(nx * ny);
  f.elevation_grid(30.0, -20.0, -5.0, 1.5, 2.0, nx, ny, grid.data());
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      EXPECT_NEAR(grid[j * nx + i], reference(f, 30.0, -20.0 + 1.5 * i, -5.0 + 2.0 * j, 0).eta,
                  2e-6);
    }
  }
}

TEST(WaveFieldTest, CalmSeaIsStill) {
  const auto calm = WaveField::calm();
  EXPECT_TRUE(calm->is_calm());
  EXPECT_EQ(calm->elevation(3.0, 1.0), 0.0);
  const double x[2] = {0, 1}, d[2] = {1, 2};
  PointKinematics out[2];
  out[0].w = 5;
  calm->kinematics(1.0, x, nullptr, d, 2, out);
  EXPECT_EQ(out[0].w, 0.0);
  EXPECT_EQ(out[1].dw, 0.0);
  float grid[4] = {1, 1, 1, 1};
  calm->elevation_grid(0, 0, 0, 1, 1, 2, 2, grid);
  EXPECT_EQ(grid[3], 0.0f);
}

// d eta / dt = -w at the mean surface (w down +), and du, dw are the time
// derivatives of u, w: central differences over +-1 ms.
TEST(WaveFieldTest, FreeSurfaceConditionAndAccelerations) {
  for (double heading : {0.0, M_PI / 4, 2.5}) {
    SeaSpec s = paper_sea(11);
    s.heading = heading;
    const WaveField f(s);
    const double h = 1e-3;
    double w_scale = 0;
    for (const auto& c : f.components()) w_scale += 0.5 * std::pow(c.amplitude * c.omega, 2);
    w_scale = std::sqrt(w_scale);  // std of w at the surface
    for (double t : {0.0, 17.3, 600.1, 3599.9}) {
      for (double x : {0.0, -13.0, 250.0}) {
        PointKinematics k, before, after;
        const double zero = 0.0, y = 2.0;
        f.kinematics(t, &x, &y, &zero, 1, &k);
        f.kinematics(t - h, &x, &y, &zero, 1, &before);
        f.kinematics(t + h, &x, &y, &zero, 1, &after);
        const double deta_dt = (after.eta - before.eta) / (2 * h);
        EXPECT_NEAR(deta_dt, -k.w, 1e-5 * w_scale) << "t " << t << " x " << x;
        EXPECT_NEAR((after.w - before.w) / (2 * h), k.dw, 1e-5 * w_scale);
        EXPECT_NEAR((after.u - before.u) / (2 * h), k.du, 1e-5 * w_scale);
      }
    }
  }
}

// A regular wave's orbital amplitude decays as e^{-kd}.
TEST(WaveFieldTest, OrbitalMotionDecaysExponentiallyWithDepth) {
  const double a = 0.5, omega = 0.9;
  const auto f = WaveField::regular(a, omega, 0.0, 0.3);
  const double k = omega * omega / 9.81;
  const double period = 2 * M_PI / omega;
  for (double d : {0.0, 1.0, 3.5, 10.0, 40.0}) {
    PointKinematics k1, k2;
    const double x = 3.0;
    f->kinematics(1.0, &x, nullptr, &d, 1, &k1);
    f->kinematics(1.0 + period / 4, &x, nullptr, &d, 1, &k2);
    const double w_amp = std::hypot(k1.w, k2.w);
    const double u_amp = std::hypot(k1.u, k2.u);
    const double dw_amp = std::hypot(k1.dw, k2.dw);
    EXPECT_NEAR(w_amp, a * omega * std::exp(-k * d), 1e-12);
    EXPECT_NEAR(u_amp, a * omega * std::exp(-k * d), 1e-12);
    EXPECT_NEAR(dw_amp, a * omega * omega * std::exp(-k * d), 1e-12);
    EXPECT_NEAR(std::hypot(k1.eta, k2.eta), a, 1e-12);
  }
}

// Heading 0 = following sea: a crest travels along +x at c = omega / k;
// heading 90 deg: crests along x, nothing changes along the course.
TEST(WaveFieldTest, HeadingConvention) {
  const double omega = 0.838, c = 9.81 / omega;
  const auto following = WaveField::regular(1.0, omega, 0.0);
  EXPECT_NEAR(following->elevation(0.0, 0.0), 1.0, 1e-12);      // crest at x = 0, t = 0
  EXPECT_NEAR(following->elevation(2.0, 2.0 * c), 1.0, 1e-12);  // moved forward
  EXPECT_LT(following->elevation(2.0, -2.0 * c), 0.9);
  const auto head = WaveField::regular(1.0, omega, M_PI);
  EXPECT_NEAR(head->elevation(2.0, -2.0 * c), 1.0, 1e-12);  // moving aft
  const auto beam = WaveField::regular(1.0, omega, M_PI / 2);
  EXPECT_NEAR(beam->elevation(1.3, 0.0), beam->elevation(1.3, 50.0), 1e-12);
  EXPECT_NEAR(beam->course_cosine(), 0.0, 1e-15);
  // The encounter frequency: a vehicle at speed U in a following sea sees
  // omega_e = omega - k U. Its elevation repeats after 2 pi / omega_e.
  const double U = 1.832, k = omega * omega / 9.81, te = 2 * M_PI / (omega - k * U);
  EXPECT_NEAR(following->elevation(te, U * te), following->elevation(0.0, 0.0), 1e-12);
}

TEST(WaveFieldTest, TheSeedFixesTheSea) {
  const WaveField a(paper_sea(42)), b(paper_sea(42)), c(paper_sea(43));
  double diff = 0;
  for (double t = 0; t < 100; t += 0.5) {
    EXPECT_EQ(a.elevation(t, 1.0), b.elevation(t, 1.0));  // bit for bit
    diff = std::max(diff, std::abs(a.elevation(t, 1.0) - c.elevation(t, 1.0)));
  }
  EXPECT_GT(diff, 0.1);
  // The documented draw order: per component, the bin position then the
  // phase, each (draw >> 11) 2^-53.
  std::mt19937_64 rng(42);
  const double dw = 2.7 / 271;
  for (int i = 0; i < 3; ++i) {
    const double jitter = (rng() >> 11) * 0x1.0p-53;
    const double phase = 2 * M_PI * ((rng() >> 11) * 0x1.0p-53);
    EXPECT_EQ(a.components()[i].omega, 0.3 + (i + jitter) * dw);
    EXPECT_EQ(a.components()[i].phase, phase);
  }
}

// Hs = 4 sqrt(m0) estimated from one hour of elevation at a fixed point
// is within 5 % of the target (its sampling error is about 2 %).
TEST(WaveFieldTest, SignificantHeightFromAnHourOfRecord) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    for (auto type : {SpectrumType::kPiersonMoskowitz, SpectrumType::kJonswap}) {
      SeaSpec s = paper_sea(seed);
      s.spectrum = type;
      const WaveField f(s);
      double sum = 0, sum2 = 0;
      int n = 0;
      for (double t = 0; t < 3600.0; t += 0.25, ++n) {
        const double e = f.elevation(t, 10.0, 0.0);
        sum += e;
        sum2 += e * e;
      }
      const double var = sum2 / n - (sum / n) * (sum / n);
      EXPECT_NEAR(4 * std::sqrt(var) / 0.88, 1.0, 0.05) << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace auvdive::ocean
