// What the predictive-controller benchmarks time against: the states of a
// recorded closed-loop run (PC-NMOL with the active-set backend on the
// paper plant, rest to 3.5 m, 60 s), and a nearest-rank percentile.
#pragma once

#include <algorithm>
#include <vector>

#include "controllers/mpc/pc_nmol.h"
#include "src/plant/paper_model.h"
#include "src/plant/paper_plant.h"

namespace auvdive::bench {

struct Sample {
  double t;
  Vector4 x_hat;
  Vector2 u_prev;
};

inline const ReferenceFn& reference() {
  static const ReferenceFn ref = [](double) { return Vector2(3.5, 0.0); };
  return ref;
}

// PC-NMOL on the paper's model with the active-set backend.
inline PcNmolConfig active_set_config() {
  PcNmolConfig c;
  c.model = paper_model();
  c.qp_solver = QpBackend::kActiveSet;
  return c;
}

inline const std::vector<Sample>& recorded_run() {
  static const std::vector<Sample> run = [] {
    std::vector<Sample> samples;
    PcNmolController controller(active_set_config());
    PaperPlantConfig pc;
    pc.model = paper_model();
    PaperModelPlant plant(pc);
    plant.reset(Vector4::Zero());
    Vector2 u_prev = Vector2::Zero();
    for (int k = 0; k <= 600; ++k) {
      const Sample s{k * 0.1, plant.state(), u_prev};
      samples.push_back(s);
      const ControlOutput out = controller.step({s.t, s.x_hat, s.u_prev, &reference()});
      plant.advance(out.u, 0.1);
      u_prev = plant.fins();
    }
    return samples;
  }();
  return run;
}

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

}  // namespace auvdive::bench
