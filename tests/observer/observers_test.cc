// ROSO and FOSO: the form without y(k+1) agrees with the paper's Eq. 2,
// errors vanish from a wrong initial estimate on the noise-free paper
// plant, the attenuation ||e||_2 / ||w||_2 stays under gamma1, and the
// factory builds what it is told or says why not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "controllers/observer/foso.h"
#include "controllers/observer/observer_factory.h"
#include "controllers/observer/roso.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"

namespace auvdive {
namespace {

// A smooth elevator schedule that keeps the vehicle moving.
Vector2 elevators(int k) {
  return {0.15 * std::sin(0.05 * k), -0.1 * std::cos(0.031 * k + 0.4)};
}

// The paper's Eq. 2 and 3, run with the measurement y(k+1).
struct Eq2Observer {
  RosoPartition p;
  Matrix2 G;
  DiveModel m;
  Vector2 z1;
  Vector4 x_hat(const Vector2& y) const {
    Vector4 z;
    z << z1, y;
    return p.T_inv * z;
  }
  void step(const Vector2& y, const Vector2& u, const Vector2& y_next) {
    const Vector4 gx = m.g(x_hat(y));
    const Vector2 mu = p.A12 * y + p.B1 * u;
    const Vector2 rho = y_next - p.A22 * y - p.B2 * u;
    const Vector2 rho_hat = p.A21 * z1 + p.C * gx;
    z1 = p.A11 * z1 + p.C_perp * gx + mu - G * (rho_hat - rho);
  }
};

void expect_forms_agree(const Matrix4& T, const Matrix2& G) {
  const DiveModel m = paper_model();
  const Vector4 x0_hat(0.03, -0.02, 1.0, 0.01);
  RosoObserver roso(m, T, G, x0_hat);
  Eq2Observer eq2{partition_model(m, T), G, m, (T * x0_hat).head<2>()};
  std::mt19937 rng(7);
  std::normal_distribution<double> wave(0.0, 20.0);
  Vector4 x(0.01, 0.0, 2.0, 0.0);
  for (int k = 0; k < 300; ++k) {
    const Vector2 y = m.output(x);
    const Vector4 est = roso.estimate(y);
    EXPECT_LT((est - eq2.x_hat(y)).norm(), 1e-12) << "k = " << k;
    const Vector2 u = elevators(k);
    const Vector4 x_next = m.step(x, u, Vector2(wave(rng), wave(rng)));
    roso.propagate(u);
    eq2.step(y, u, m.output(x_next));
    x = x_next;
  }
}

TEST(RosoObserverTest, FormWithoutNextOutputAgreesWithEq2) {
  expect_forms_agree(Matrix4::Identity(), paper_roso_gain());
  Matrix2 G;
  G << 3.0, -0.5, 0.2, 6.0;
  // a rotated complement of C exercises T != I
  Matrix4 T = Matrix4::Identity();
  const double a = 0.6;
  T.topLeftCorner<2, 2>() << std::cos(a), std::sin(a), -std::sin(a), std::cos(a);
  expect_forms_agree(T, G);
}

// Runs an observer on the noise-free paper plant from a wrong initial
// estimate; returns |x_hat - x| at the first and the last sample. The
// observer is propagated with the fin angles the plant applied over the
// step (its servos slew-limit the command).
std::pair<double, double> run_from_wrong_estimate(Observer& obs, int steps) {
  PaperPlantConfig cfg;
  cfg.model = paper_model();
  PaperModelPlant plant(cfg);
  plant.reset(Vector4(0.0, 0.0, 1.0, 0.0));
  obs.reset(Vector4(0.06, -0.03, 1.0, 0.0));
  double first = 0.0, last = 0.0;
  for (int k = 0; k < steps; ++k) {
    const Vector4 x = plant.state();
    const Vector4 est = obs.estimate(cfg.model.output(x));
    if (k == 0) first = (est - x).norm();
    last = (est - x).norm();
    plant.advance(elevators(k), cfg.model.Ts);
    obs.propagate(plant.fins());
  }
  return {first, last};
}

TEST(RosoObserverTest, ErrorVanishesOnTheNoiseFreePaperPlant) {
  for (RosoGainChoice gain : {RosoGainChoice::kLmi, RosoGainChoice::kPaper}) {
    RosoConfig c;
    c.model = paper_model();
    c.gain = gain;
    RosoObserver obs(c);
    const auto [first, last] = run_from_wrong_estimate(obs, 400);
    EXPECT_GT(first, 0.05);
    // rho(A11 - G A21) is 0.87 (lmi) or 0.91 (paper): 400 steps shrink the
    // error by far more than 1e6
    EXPECT_LT(last, 1e-6 * first);
  }
}

TEST(FosoObserverTest, ErrorVanishesOnTheNoiseFreePaperPlant) {
  FosoConfig c;
  c.model = paper_model();
  FosoObserver obs(c);
  const auto [first, last] = run_from_wrong_estimate(obs, 400);
  EXPECT_GT(first, 0.05);
  EXPECT_LT(last, 1e-6 * first);
}

// ||e||_2 / ||w||_2 from a zero initial error on random disturbance
// sequences. The paper's g has |dg/dx| <= 0.01 only while |w| <= 0.08 m/s
// and |q| <= 0.5 rad/s (Frobenius norm of the Jacobian at those bounds is
// 0.00994), so the disturbances are small enough for both the plant and the
// estimate to stay in that box; the test checks that they did.
struct Attenuation {
  double ratio = 0.0;
  double max_heave = 0.0;
  double max_pitch_rate = 0.0;
};

Attenuation attenuation(Observer& obs, const DiveModel& m, const Eigen::Index error_rows,
                        const Matrix4& T, unsigned seed, double w_amplitude) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> wave(-w_amplitude, w_amplitude);
  Vector4 x(0.0, 0.0, 2.0, 0.0);
  obs.reset(x);  // zero initial error
  double e2 = 0.0, w2 = 0.0;
  Attenuation a;
  for (int k = 0; k < 400; ++k) {
    const Vector4 est = obs.estimate(m.output(x));
    const Vector4 ez = T * (est - x);
    e2 += ez.head(error_rows).squaredNorm();
    for (const Vector4& s : {x, est}) {
      a.max_heave = std::max(a.max_heave, std::abs(s[kHeaveVel]));
      a.max_pitch_rate = std::max(a.max_pitch_rate, std::abs(s[kPitchRate]));
    }
    const Vector2 u = 0.02 * elevators(k);
    const Vector2 w(wave(rng), wave(rng));
    w2 += w.squaredNorm();
    x = m.step(x, u, w);
    obs.propagate(u);
  }
  a.ratio = std::sqrt(e2 / w2);
  return a;
}

DiveModel physical_disturbance_model() {
  DiveModel m = paper_model();
  m.D.setZero();
  m.D(0, 0) = 0.1 / 5400.0;
  m.D(1, 1) = 0.1 / 8900.0;
  return m;
}

TEST(ObserverAttenuationTest, StaysUnderGamma) {
  // the paper's D (ROSO nearly cancels it) and the physical one
  struct Case {
    DiveModel model;
    double w_amplitude;  // [N], [N m]
  };
  for (const Case& c : {Case{paper_model(), 60.0}, Case{physical_disturbance_model(), 400.0}}) {
    RosoConfig rc;
    rc.model = c.model;
    RosoObserver roso(rc);
    FosoConfig fc;
    fc.model = c.model;
    FosoObserver foso(fc);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Attenuation r = attenuation(roso, c.model, 2, roso.partition().T, seed, c.w_amplitude);
      const Attenuation f = attenuation(foso, c.model, 4, Matrix4::Identity(), seed, c.w_amplitude);
      for (const Attenuation& a : {r, f}) {
        ASSERT_LE(a.max_heave, 0.08) << "left the region where Lg = 0.01 holds";
        ASSERT_LE(a.max_pitch_rate, 0.5);
        EXPECT_GT(a.max_heave, 0.02) << "amplitude " << c.w_amplitude;  // the waves moved it
      }
      EXPECT_LE(r.ratio, roso.design()->gamma) << "seed " << seed;
      EXPECT_LE(f.ratio, foso.design()->gamma) << "seed " << seed;
      EXPECT_GT(f.ratio, 0.0);
    }
  }
}

TEST(RosoObserverTest, PropagateBeforeEstimateThrows) {
  RosoObserver obs(paper_model(), Matrix4::Identity(), paper_roso_gain());
  EXPECT_THROW(obs.propagate(Vector2::Zero()), std::logic_error);
  obs.estimate(Vector2(1.0, 0.0));
  EXPECT_NO_THROW(obs.propagate(Vector2::Zero()));
  EXPECT_THROW(obs.propagate(Vector2::Zero()), std::logic_error);
  FosoObserver foso(paper_model(), Matrix42::Zero());
  EXPECT_THROW(foso.propagate(Vector2::Zero()), std::logic_error);
}

TEST(RosoObserverTest, EstimateUsesTheMeasurementForMeasuredStates) {
  RosoObserver obs(paper_model(), Matrix4::Identity(), paper_roso_gain(),
                   Vector4(0.05, 0.01, 9.0, 0.3));
  const Vector4 est = obs.estimate(Vector2(2.5, -0.04));
  EXPECT_EQ(est[kDepth], 2.5);
  EXPECT_EQ(est[kPitch], -0.04);
  EXPECT_NEAR(est[kHeaveVel], 0.05, 1e-15);  // chi(0) = z1_hat(0) - G y(0)
  EXPECT_NEAR(est[kPitchRate], 0.01, 1e-15);
}

TEST(FosoObserverTest, OneStepIsTheSundarapandianUpdate) {
  const DiveModel m = paper_model();
  Matrix42 L;
  L << 1.0, 0.1, 0.0, 0.9, 1.1, -0.2, 0.0, 1.1;
  const Vector4 x0(0.04, -0.02, 1.5, 0.02);
  FosoObserver obs(m, L, x0);
  const Vector2 y(1.7, 0.01), u(0.1, -0.05);
  EXPECT_EQ(obs.estimate(y), x0);
  obs.propagate(u);
  const Vector4 expected = m.A * x0 + m.g(x0) + m.B * u + L * (y - m.C * x0);
  EXPECT_LT((obs.estimate(y) - expected).norm(), 1e-15);
}

TEST(ObserverFactoryTest, BuildsByType) {
  ObserverConfig c;
  c.model = paper_model();
  c.type = ObserverType::kRoso;
  EXPECT_EQ(make_observer(c)->name(), "roso");
  c.type = ObserverType::kFoso;
  EXPECT_EQ(make_observer(c)->name(), "foso");
  c.type = ObserverType::kTruth;
  EXPECT_THROW(make_observer(c), std::invalid_argument);
  c.type = ObserverType::kRoso;
  c.gain = RosoGainChoice::kPaper;
  auto obs = make_observer(c);
  EXPECT_EQ(dynamic_cast<RosoObserver&>(*obs).gain(), paper_roso_gain());
  c.gain = RosoGainChoice::kLmi;
  c.lipschitz = 1.0;
  try {
    make_observer(c);
    ADD_FAILURE() << "an infeasible design built an observer";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("infeasible"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvdive
