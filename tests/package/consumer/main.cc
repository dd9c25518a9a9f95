// A consumer of the installed auvdive package: the paper's diving model
// (auvdive::testbed, src/plant), the ROSO observer with its gain designed
// by the LMI (CSDP) and the PC-NMOL controller (auvdive::controllers) close
// the loop on the diving model for ten samples, from the surface towards
// 3.5 m.
//
// Prints one line per sample, "k bow stern depth", with every digit, and
// exits 1 when a command leaves the actuator limits or moves more than one
// rate step, when the controller reports a fallback or an infeasible step,
// or when the vehicle has not started to dive. The package test compares
// the lines with the same program built inside auvdive's own tree.
#include <cmath>
#include <cstdio>
#include <exception>

#include "controllers/mpc/pc_nmol.h"
#include "controllers/observer/roso.h"
#include "src/plant/paper_model.h"

int main() {
  using namespace auvdive;
  try {
    const DiveModel model = paper_model();
    RosoConfig observer_config;
    observer_config.model = model;  // gain from the LMI, solved by CSDP
    RosoObserver observer(observer_config);
    PcNmolConfig controller_config;
    controller_config.model = model;
    PcNmolController controller(controller_config);
    const ActuatorLimits& limits = controller_config.horizon.actuator;
    const ReferenceFn reference = [](double) { return Vector2(3.5, 0.0); };

    Vector4 x = Vector4::Zero();
    Vector2 u_prev = Vector2::Zero();
    bool ok = true;
    for (int k = 0; k < 10; ++k) {
      const Vector4 x_hat = observer.estimate(model.output(x));
      const ControlOutput out = controller.step({k * model.Ts, x_hat, u_prev, &reference});
      const double max_move = limits.rate_limit * model.Ts * (1 + 1e-12);
      if (std::abs(out.u[kBow]) > limits.bow_limit ||
          std::abs(out.u[kStern]) > limits.stern_limit ||
          (out.u - u_prev).cwiseAbs().maxCoeff() > max_move ||
          out.status == SolveStatus::kFallback || out.status == SolveStatus::kInfeasible ||
          (k == 0 && out.u.isZero())) {
        std::fprintf(stderr, "consumer: sample %d: bad command [%g, %g] (%s)\n", k, out.u[kBow],
                     out.u[kStern], solve_status_name(out.status));
        ok = false;
      }
      observer.propagate(out.u);
      x = model.step(x, out.u);
      u_prev = out.u;
      std::printf("%d %.17g %.17g %.17g\n", k, out.u[kBow], out.u[kStern], x[kDepth]);
    }
    if (!(x[kDepth] > 0.0)) {
      std::fprintf(stderr, "consumer: the vehicle did not dive (depth %g m)\n", x[kDepth]);
      ok = false;
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
