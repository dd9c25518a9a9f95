// auvdive design-observer [--json] [--set key=value]...
//
// The observer gains of the paper's model (src/plant/paper_model.h):
// ROSO by LMI (5) of Theorem 1 and FOSO by its full-order analogue, both
// minimizing gamma1 with CSDP, and the paper's printed ROSO gain, each with
// the spectral radius and the H-infinity norm (w to e) of its linear error
// dynamics. `--set observer.lipschitz=...` changes the Lipschitz constant.
// Exits 1 when a design is infeasible or inaccurate (the message says why).
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "controllers/observer/lmi.h"
#include "src/app/commands.h"
#include "src/plant/paper_model.h"
#include "src/sim/scenario.h"

namespace auvdive::app {
namespace {

using nlohmann::json;

struct DesignObserverArgs {
  bool json = false;
  std::vector<std::string> sets;
};

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// A design's figures and its gain; numbers only when the design succeeded.
template <typename Design, typename Gain>
json design_json(const Design& d, const char* gain_name, const Gain& gain) {
  json j = json::object();
  const bool ok = d.ok();
  j["P"] = ok ? matrix_json(d.P) : json(nullptr);
  j["Y"] = ok ? matrix_json(d.Y) : json(nullptr);
  j["epsilon"] = ok ? number(d.epsilon) : json(nullptr);
  j["gamma"] = ok ? number(d.gamma) : json(nullptr);
  j["lipschitz"] = number(d.lipschitz);
  j["spectral_radius"] = ok ? number(d.spectral_radius) : json(nullptr);
  j["hinf_norm"] = ok ? number(d.hinf_norm) : json(nullptr);
  j["status"] = lmi_design_status_name(d.status);
  j[gain_name] = ok ? matrix_json(gain) : json(nullptr);
  return j;
}

template <typename M>
void print_matrix(const char* name, const M& m) {
  std::printf("  %s =\n", name);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::printf("   ");
    for (Eigen::Index j = 0; j < m.cols(); ++j) std::printf(" %13.6g", m(i, j));
    std::printf("\n");
  }
}

template <typename Design, typename Gain>
void print_design(const char* title, const Design& d, const char* gain_name, const Gain& gain) {
  std::printf("%s\n", title);
  std::printf("  status %s", lmi_design_status_name(d.status));
  if (d.p_bound_active) std::printf(" (at the P normalization bound)");
  std::printf("\n  Lg = %g\n", d.lipschitz);
  if (!d.ok()) return;
  std::printf("  gamma1 = %.6g   eps1 = %.6g\n", d.gamma, d.epsilon);
  std::printf("  spectral radius of the error dynamics = %.6f\n", d.spectral_radius);
  std::printf("  H-infinity norm, w to e = %.6g\n", d.hinf_norm);
  std::printf("  largest eigenvalue of the equilibrated LMI = %.3g\n", d.lmi_max_eigenvalue);
  print_matrix("P", d.P);
  print_matrix("Y", d.Y);
  print_matrix(gain_name, gain);
}

int design_observer_command(const DesignObserverArgs& a) {
  std::vector<Override> overrides;
  for (const auto& text : a.sets) overrides.push_back(parse_override(text));
  const Scenario s = parse_scenario("", "<command line>", overrides);

  // the two designs on the paper's model, and the paper's printed gain
  const DiveModel model = paper_model();
  LmiDesignOptions options;
  options.lipschitz = s.observer.design.lipschitz;
  const RosoDesign roso = design_roso(model, options);
  const FosoDesign foso = design_foso(model, options);
  const RosoPartition part = partition_model(model, default_transform(model));
  const Matrix2 paper_G = paper_roso_gain();
  const ErrorFigures paper = roso_error_figures(part, paper_G);

  if (a.json) {
    json out;
    out["roso"] = design_json(roso, "G", roso.G);
    out["foso"] = design_json(foso, "L", foso.L);
    out["paper"] = {{"G", matrix_json(paper_G)},
                    {"spectral_radius", number(paper.spectral_radius)},
                    {"hinf_norm", number(paper.hinf_norm)}};
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("Observer designs for the paper's model (T = I4), LMI of Theorem 1 by CSDP\n\n");
    print_design("ROSO, reduced order (LMI 5, min gamma1)", roso, "G = P^-1 Y", roso.G);
    if (!roso.message.empty()) std::printf("  note: %s\n", roso.message.c_str());
    print_design("\nFOSO, full order (analogous LMI, min gamma1)", foso, "L = P^-1 Y", foso.L);
    if (!foso.message.empty()) std::printf("  note: %s\n", foso.message.c_str());

    // the printed numbers: the gain, and the printed certificate
    const PaperRosoCertificate cert = paper_roso_certificate();
    const Eigen::MatrixXd M =
        roso_lmi_matrix(part, cert.P, cert.Y, cert.epsilon, cert.gamma, cert.lipschitz);
    const double cert_max =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().maxCoeff();
    const Matrix2 cert_G = cert.P.ldlt().solve(cert.Y);
    const ErrorFigures cert_fig = roso_error_figures(part, cert_G);
    std::printf("\nPaper (Sec. 3.1), the printed ROSO gain\n");
    print_matrix("G", paper_G);
    std::printf("  spectral radius of the error dynamics = %.6f\n", paper.spectral_radius);
    std::printf("  H-infinity norm, w to e = %.6g\n", paper.hinf_norm);
    std::printf(
        "  the printed P, Y, gamma1 = %g, eps1 = %g satisfy LMI 5: %s "
        "(largest eigenvalue %.4g)\n",
        cert.gamma, cert.epsilon, cert_max < 0.0 ? "yes" : "no", cert_max);
    print_matrix("their P^-1 Y (not the printed G)", cert_G);
    std::printf("  its spectral radius = %.6f, H-infinity norm = %.6g\n", cert_fig.spectral_radius,
                cert_fig.hinf_norm);
  }

  // a failed design is a failed command
  if (!roso.ok()) std::fprintf(stderr, "auvdive design-observer: %s\n", roso.message.c_str());
  if (!foso.ok()) std::fprintf(stderr, "auvdive design-observer: %s\n", foso.message.c_str());
  return roso.ok() && foso.ok() ? 0 : 1;
}

void register_design_observer(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<DesignObserverArgs>();
  CLI::App* cmd = app.add_subcommand(
      "design-observer",
      "Design the ROSO and FOSO observer gains by the LMI of Theorem 1 (CSDP) and compare them "
      "with the paper's printed gain");
  cmd->add_flag("--json", args->json, "Print JSON instead of tables");
  add_set_option(cmd, &args->sets);
  cmd->callback([args, exit_code] { *exit_code = design_observer_command(*args); });
}

const CommandRegistrar kDesignObserver(20, register_design_observer);

}  // namespace
}  // namespace auvdive::app
