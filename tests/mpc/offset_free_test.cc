#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "controllers/mpc/offset_free_pc_nmol.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"
#include "tests/mpc/qp_fixtures.h"

namespace auvdive {
namespace {

using testing::depth_step_reference;
using testing::paper_pc_nmol;

DisturbanceObserverConfig observer_config(DisturbanceModel model, const DiveModel& dive) {
  DisturbanceObserverConfig c;
  c.disturbance = model;
  c.model = dive;
  return c;
}

// --- the augmented observer -------------------------------------------------

// On the linear model with no noise the prior error obeys
// e(k+1) = Aa (I - L Ca) e(k) exactly, whatever the input and the constant
// disturbance: the estimate of d converges to d, at the rate the design's
// spectral radius says.
TEST(DisturbanceObserver, EstimateOfAConstantInputDisturbanceConvergesToIt) {
  const DiveModel linear = paper_model().without_nonlinearity();
  DisturbanceObserver obs(observer_config(DisturbanceModel::kConstant, linear));
  const DisturbanceObserverDesign& d = obs.design();
  const Vector2 disturbance(0.03, -0.01);  // m/s^2, rad/s^2
  const Vector2 u(0.05, -0.02);
  Vector4 x(0.1, 0.0, 1.0, 0.02);
  obs.reset(Vector4::Zero());
  // the augmented truth and the predicted error
  Eigen::VectorXd truth(6);
  truth << x, disturbance;
  Eigen::VectorXd error = obs.augmented_estimate() - truth;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(6, 6);
  const Eigen::MatrixXd error_map = d.Aa * (I - d.L * d.Ca);
  const int steps = 600;
  for (int k = 0; k < steps; ++k) {
    obs.update(linear.C * x);
    obs.predict(u);
    x = linear.A * x + linear.B * u + d.Bd * disturbance;
    truth.head<4>() = x;
    error = error_map * error;
    if (k == 10) {  // the error is the analytic one
      EXPECT_LT((obs.augmented_estimate() - truth - error).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
  obs.update(linear.C * x);
  // converged to the disturbance (the bound is the predicted error's decay
  // plus rounding)
  const double predicted = error.cwiseAbs().maxCoeff();
  EXPECT_LT(predicted, 1e-6);
  EXPECT_LT((obs.disturbance_estimate() - disturbance).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((obs.state_estimate() - x).cwiseAbs().maxCoeff(), 1e-6);
}

// The designed gains make the error dynamics stable: every eigenvalue of
// Aa (I - L Ca), computed here again, inside the unit circle; and P solves
// the filter's Riccati equation.
TEST(DisturbanceObserver, DesignedErrorDynamicsAreStableAndPSolvesTheRiccatiEquation) {
  for (const DisturbanceModel model : {DisturbanceModel::kConstant, DisturbanceModel::kWave}) {
    SCOPED_TRACE(disturbance_model_name(model));
    const DisturbanceObserverDesign d =
        design_disturbance_observer(observer_config(model, paper_model()));
    const int n = static_cast<int>(d.Aa.rows());
    EXPECT_EQ(n, 4 + 2 * disturbance_states_per_channel(model));
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXcd eig = (d.Aa - d.Aa * d.L * d.Ca).eigenvalues();
    double radius = 0.0;
    for (int i = 0; i < n; ++i) radius = std::max(radius, std::abs(eig[i]));
    EXPECT_LT(radius, 1.0);
    EXPECT_NEAR(radius, d.spectral_radius, 1e-9);
    // P = Aa P Aa' - Aa P Ca' (Ca P Ca' + R)^-1 Ca P Aa' + Q, in the gain's form
    const Eigen::MatrixXd posterior = (I - d.L * d.Ca) * d.P;
    const Eigen::MatrixXd next = d.Aa * posterior * d.Aa.transpose() + d.Q;
    EXPECT_LT((next - d.P).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + d.P.cwiseAbs().maxCoeff()));
    // P is a covariance
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(d.P).eigenvalues().minCoeff(), 0.0);
  }
}

// The wave model's forecast is the damped resonator's rate in free
// response: from p(0) = p0 at rest,
// p'(t) = -p0 wn^2 / wd exp(-zeta wn t) sin(wd t), plus the bias held.
TEST(DisturbanceObserver, WaveForecastFollowsTheDampedResonatorRate) {
  DisturbanceObserverConfig c = observer_config(DisturbanceModel::kWave, paper_model());
  c.wave_frequency = 0.8;
  c.wave_damping = 0.2;
  DisturbanceObserver obs(c);
  Eigen::Matrix<double, 4, Eigen::Dynamic> inc;
  obs.reset(Vector4::Zero());
  obs.forecast_increments(5, &inc);
  EXPECT_EQ(inc.cols(), 5);
  EXPECT_EQ(inc.cwiseAbs().maxCoeff(), 0.0);  // no disturbance yet
  Eigen::VectorXd s0 = Eigen::VectorXd::Zero(6);
  s0 << 0.02, -0.01, 0.1, 0.0, 0.0, 0.0;  // biases, the heave resonator at 0.1 at rest
  obs.reset(Vector4::Zero(), s0);
  obs.forecast_increments(80, &inc);
  const double wn = 0.8, zeta = 0.2, wd = wn * std::sqrt(1 - zeta * zeta), Ts = 0.1;
  for (int i = 0; i < 80; ++i) {
    const double t = i * Ts;
    const double rate = -0.1 * wn * wn / wd * std::exp(-zeta * wn * t) * std::sin(wd * t);
    // Bd d = Ts [a_w; a_q; 0; 0]: the bias held, the resonator swinging
    EXPECT_NEAR(inc(kHeaveVel, i), Ts * (0.02 + rate), 1e-13) << "t = " << t;
    EXPECT_NEAR(inc(kPitchRate, i), Ts * -0.01, 1e-15);
    EXPECT_EQ(inc(kDepth, i), 0.0);
    EXPECT_EQ(inc(kPitch, i), 0.0);
  }
  EXPECT_THROW(obs.reset(Vector4::Zero(), Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

// The wave model's output has no gain at zero frequency, so a constant
// load is the bias's alone: after 60 s of a constant load on the linear
// model the forecast is that load held, with no oscillation. (With the
// resonator's position as the output, the load split between bias and
// resonator and its estimate decayed through a mode of 36 s: after 60 s
// the heave forecast was 3.5 % off at once and drifted further along the
// horizon.)
TEST(DisturbanceObserver, WaveModelForecastsAConstantLoadAsConstant) {
  const DiveModel linear = paper_model().without_nonlinearity();
  DisturbanceObserverConfig c = observer_config(DisturbanceModel::kWave, linear);
  c.wave_frequency = 1.0;
  DisturbanceObserver obs(c);
  const Vector2 disturbance(0.03, -0.003);  // m/s^2, rad/s^2
  const Vector2 u(0.05, -0.02);
  Vector4 x(3.5, 0.0, 1.0, 0.0);
  obs.reset(x);
  for (int k = 0; k < 600; ++k) {
    obs.update(linear.C * x);
    obs.predict(u);
    x = linear.A * x + linear.B * u + obs.design().Bd * disturbance;
  }
  obs.update(linear.C * x);
  Eigen::Matrix<double, 4, Eigen::Dynamic> inc;
  obs.forecast_increments(300, &inc);
  const double Ts = linear.Ts;
  for (int i = 0; i < 300; ++i) {
    EXPECT_NEAR(inc(kHeaveVel, i), Ts * disturbance[0], 0.02 * Ts * std::abs(disturbance[0]))
        << "t = " << i * Ts;
    EXPECT_NEAR(inc(kPitchRate, i), Ts * disturbance[1], 0.02 * Ts * std::abs(disturbance[1]))
        << "t = " << i * Ts;
  }
}

// forecast_time cuts the forecast: zero from i Ts >= forecast_time on.
TEST(DisturbanceObserver, ForecastTimeCutsTheForecast) {
  DisturbanceObserverConfig c = observer_config(DisturbanceModel::kConstant, paper_model());
  c.forecast_time = 0.5;
  DisturbanceObserver obs(c);
  obs.reset(Vector4::Zero(), Eigen::Vector2d(0.02, -0.01));
  Eigen::Matrix<double, 4, Eigen::Dynamic> inc;
  obs.forecast_increments(30, &inc);
  for (int i = 0; i < 30; ++i) {
    EXPECT_EQ(inc(kHeaveVel, i), i < 5 ? 0.1 * 0.02 : 0.0) << i;
    EXPECT_EQ(inc(kPitchRate, i), i < 5 ? 0.1 * -0.01 : 0.0) << i;
  }
}

TEST(DisturbanceObserver, RefusesABadConfigurationNamingTheField) {
  auto message = [](const DisturbanceObserverConfig& c) -> std::string {
    try {
      design_disturbance_observer(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  DisturbanceObserverConfig c = observer_config(DisturbanceModel::kWave, paper_model());
  EXPECT_NE(message(observer_config(DisturbanceModel::kNone, paper_model())).find("none"),
            std::string::npos);
  c.wave_damping = 1.0;
  EXPECT_NE(message(c).find("wave_damping"), std::string::npos);
  c.wave_damping = 0.1;
  c.bias_noise = 0.0;
  EXPECT_NE(message(c).find("bias_noise"), std::string::npos);
}

// --- offset-free closed loop on the paper plant ------------------------------

// From rest to 3.5 m on the paper plant (physical mapping) under a constant
// heave force and pitch moment; both controllers see the true state and
// noise-free measurements. Returns the depth error at the end and the
// largest |pitch|.
struct LoopEnd {
  double depth_error = 0.0;
  double max_abs_pitch = 0.0;
};
LoopEnd run_with_constant_load(Controller& controller, const Vector2& load, double duration,
                               Vector2* measured) {
  PaperPlantConfig pc;
  pc.model = paper_model();
  pc.wave_load = [load](double, const Vector4&) { return load; };
  PaperModelPlant plant(pc);
  plant.reset(Vector4::Zero());
  controller.reset();
  LoopEnd end;
  const int steps = static_cast<int>(duration / 0.1 + 0.5);
  for (int k = 0; k <= steps; ++k) {
    const Vector4 x = plant.state();
    *measured = pc.model.C * x;
    end.depth_error = x[kDepth] - 3.5;
    end.max_abs_pitch = std::max(end.max_abs_pitch, std::abs(x[kPitch]));
    const ControlOutput out =
        controller.step({k * 0.1, x, plant.applied_input(), &depth_step_reference()});
    EXPECT_TRUE(out.u.allFinite());
    if (!plant.advance(out.u, 0.1)) break;
  }
  return end;
}

TEST(OffsetFreePcNmol, ReachesZeroSteadyDepthErrorUnderAConstantLoadWherePcNmolDoesNot) {
  const Vector2 load(300.0, -150.0);  // N, N m: about 0.056 m/s^2 and 0.017 rad/s^2
  Vector2 y = Vector2::Zero();
  PcNmolController plain(paper_pc_nmol(QpBackend::kActiveSet));
  const LoopEnd a = run_with_constant_load(plain, load, 150.0, &y);
  OffsetFreePcNmolController offset_free(
      paper_pc_nmol(QpBackend::kActiveSet),
      observer_config(DisturbanceModel::kConstant, paper_model()), [&y] { return y; });
  const LoopEnd b = run_with_constant_load(offset_free, load, 150.0, &y);
  RecordProperty("plain_depth_error_m", std::to_string(a.depth_error));
  RecordProperty("offset_free_depth_error_m", std::to_string(b.depth_error));
  EXPECT_GT(std::abs(a.depth_error), 0.05) << "plain PC-NMOL";
  EXPECT_LT(std::abs(b.depth_error), 1e-4) << "offset-free PC-NMOL";
  EXPECT_LE(b.max_abs_pitch, 5.0 * M_PI / 180.0 + 1e-3);
}

TEST(OffsetFreePcNmol, RefusesNoDisturbanceModelAndNoMeasurement) {
  EXPECT_THROW(OffsetFreePcNmolController(paper_pc_nmol(QpBackend::kActiveSet),
                                          observer_config(DisturbanceModel::kNone, paper_model()),
                                          [] { return Vector2::Zero(); }),
               std::invalid_argument);
  EXPECT_THROW(OffsetFreePcNmolController(
                   paper_pc_nmol(QpBackend::kActiveSet),
                   observer_config(DisturbanceModel::kConstant, paper_model()), nullptr),
               std::invalid_argument);
}

// The pitch rows' weight: E = 2 (q Theta' Q Theta + r I) and
// F = 2 q Theta' Q (free - ref) with Q = diag(1, s, 1, s, ...), rebuilt
// here from the step's own Theta and free response.
TEST(PcNmol, PitchWeightScaleWeightsThePitchRowsOfTheCost) {
  PcNmolConfig config = paper_pc_nmol(QpBackend::kActiveSet);
  config.pitch_weight_scale = 4.0;
  PcNmolController c(config);
  c.step({0.0, Vector4(0.1, 0.01, 1.0, 0.02), Vector2::Zero(), &depth_step_reference()});
  const Eigen::MatrixXd& Theta = c.prediction().Theta;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(Theta.rows());
  for (int i = 1; i < w.size(); i += 2) w[i] = 4.0;
  const double q = config.horizon.output_weight, r = config.horizon.input_weight;
  const Eigen::MatrixXd E = 2.0 * q * Theta.transpose() * w.asDiagonal() * Theta +
                            2.0 * r * Eigen::MatrixXd::Identity(Theta.cols(), Theta.cols());
  const Eigen::VectorXd F =
      2.0 * q * Theta.transpose() * w.asDiagonal() * (c.free_response() - c.stacked_reference());
  const QpProblem p = c.last_qp();
  EXPECT_LT((p.E - E).cwiseAbs().maxCoeff(), 1e-12 * E.cwiseAbs().maxCoeff());
  EXPECT_LT((p.F - F).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + F.cwiseAbs().maxCoeff()));
  // and it differs from the paper's Q = q I
  const Eigen::MatrixXd E_paper = 2.0 * q * Theta.transpose() * Theta +
                                  2.0 * r * Eigen::MatrixXd::Identity(Theta.cols(), Theta.cols());
  EXPECT_GT((p.E - E_paper).cwiseAbs().maxCoeff(), 1e-6 * E.cwiseAbs().maxCoeff());
  config.pitch_weight_scale = 0.0;
  EXPECT_THROW(PcNmolController{config}, std::invalid_argument);
}

TEST(PcNmol, RefusesADisturbanceForecastShorterThanTheHorizon) {
  PcNmolController c(paper_pc_nmol(QpBackend::kActiveSet));
  Eigen::Matrix<double, 4, Eigen::Dynamic> short_forecast(4, 3);
  EXPECT_THROW(c.set_disturbance_forecast(&short_forecast), std::invalid_argument);
}

}  // namespace
}  // namespace auvdive
