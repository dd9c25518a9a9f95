// auvdive identify MODEL.xml [--json] [--speed U] [--depth Z]
//
// Identifies the discrete diving model of an MJCF vehicle at Ts = 0.1 s
// about straight and level flight in calm water and prints it beside the
// paper's, with the relative errors of the continuous-time matrices.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "src/app/commands.h"
#include "src/physics/identify.h"
#include "src/physics/mujoco_plant_6dof.h"
#include "src/plant/paper_model.h"

namespace auvdive::app {

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < m.cols(); ++j) {
      row.push_back(std::isfinite(m(i, j)) ? nlohmann::json(m(i, j)) : nlohmann::json(nullptr));
    }
    rows.push_back(row);
  }
  return rows;
}

namespace {

struct IdentifyArgs {
  std::string model;
  bool json = false;
  double speed = kPaperSpeedText;
  double depth = 3.5;
};

void print_matrix(const char* title, const Eigen::MatrixXd& m, const char* fmt) {
  std::printf("%s\n", title);
  for (int i = 0; i < m.rows(); ++i) {
    std::printf("   ");
    for (int j = 0; j < m.cols(); ++j) {
      if (std::isfinite(m(i, j))) {
        std::printf(fmt, m(i, j));
      } else {
        std::printf("%10s", "-");
      }
    }
    std::printf("\n");
  }
}

int identify_command(const IdentifyArgs& a) {
  // CLI11's range check lets NaN through (every comparison with it is false).
  if (!std::isfinite(a.speed) || !std::isfinite(a.depth)) {
    std::fprintf(stderr, "auvdive identify: --%s %g: expected a finite number\n",
                 std::isfinite(a.speed) ? "depth" : "speed",
                 std::isfinite(a.speed) ? a.depth : a.speed);
    return 2;
  }
  physics::IdentifyOptions opt;
  opt.model_path = a.model;
  opt.speed = a.speed;
  opt.depth = a.depth;
  physics::IdentifiedModel id;
  try {
    id = physics::identify_dive_model(opt);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "auvdive identify: %s\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "auvdive identify: %s: %s\n", a.model.c_str(), e.what());
    return 1;
  }
  // A 6-DOF model: its lateral plane too.
  std::optional<physics::IdentifiedLateral> lat;
  try {
    if (physics::mjcf_is_six_dof(a.model)) lat = physics::identify_lateral_model(opt);
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "auvdive identify: %s: lateral plane: %s\n", a.model.c_str(), e.what());
    return 1;
  }
  const DiveModel paper = paper_model();
  const Matrix4 paper_Ac = continuous_A(paper);
  const Matrix42 paper_Bc = continuous_B(paper);
  const Eigen::MatrixXd err_A = physics::relative_errors(id.Ac, paper_Ac);
  const Eigen::MatrixXd err_B = physics::relative_errors(id.Bc, paper_Bc);
  const double worst = std::max(err_A.array().isFinite().select(err_A.array(), 0.0).maxCoeff(),
                                err_B.array().isFinite().select(err_B.array(), 0.0).maxCoeff());

  if (a.json) {
    nlohmann::json j;
    j["model"] = a.model;
    j["speed"] = a.speed;
    j["depth"] = a.depth;
    j["Ts"] = opt.Ts;
    j["state_order"] = {"w", "q", "z", "theta"};
    j["input_order"] = {"bow", "stern"};
    j["frame"] = "SNAME: w and z down +, theta nose-up +; inputs in rad, leading edge up +";
    j["A"] = matrix_json(id.A_euler);
    j["B"] = matrix_json(id.B_euler);
    j["A_flow"] = matrix_json(id.A_flow);
    j["B_flow"] = matrix_json(id.B_flow);
    j["Ac"] = matrix_json(id.Ac);
    j["Bc"] = matrix_json(id.Bc);
    j["paper_A"] = matrix_json(paper.A);
    j["paper_B"] = matrix_json(paper.B);
    j["paper_Ac"] = matrix_json(paper_Ac);
    j["paper_Bc"] = matrix_json(paper_Bc);
    j["relative_error_Ac"] = matrix_json(err_A);
    j["relative_error_Bc"] = matrix_json(err_B);
    j["relative_error_threshold"] = 0.05;
    j["max_relative_error"] = worst;
    j["fit_residual_rms"] = id.fit_residual_rms;
    j["runs"] = id.runs;
    if (lat) {
      j["lateral_state_order"] = {"v", "p", "r", "phi"};
      j["lateral_input"] = "rudder";
      j["lateral_Ac"] = matrix_json(lat->Ac);
      j["lateral_Bc"] = matrix_json(lat->Bc);
      j["lateral_fit_residual_rms"] = lat->fit_residual_rms;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }

  std::printf("Identified model of %s at U = %.3f m/s, depth %.2f m, Ts = %.1f s\n",
              a.model.c_str(), a.speed, a.depth, opt.Ts);
  std::printf(
      "State x = [w, q, z, theta] (SNAME: w, z down +; theta nose-up +), "
      "input u = [bow, stern] (rad).\n");
  std::printf("B columns are in [bow, stern] order (the paper prints [stern, bow]).\n");
  std::printf(
      "A = I + Ts Ac and B = Ts Bc, the paper's Euler form; Ac = log(A_flow)/Ts from "
      "%d least-squares runs (residual %.2e).\n\n",
      id.runs, id.fit_residual_rms);
  print_matrix("A (identified)", id.A_euler, "%10.4f");
  print_matrix("A (paper)", paper.A, "%10.4f");
  print_matrix("B (identified)", id.B_euler, "%10.4f");
  print_matrix("B (paper)", paper.B, "%10.4f");
  print_matrix("Ac (identified)", id.Ac, "%10.4f");
  print_matrix("Ac (paper)", paper_Ac, "%10.4f");
  print_matrix("Bc (identified)", id.Bc, "%10.4f");
  print_matrix("Bc (paper)", paper_Bc, "%10.4f");
  print_matrix("relative error of Ac, entries with |paper| >= 0.05 (%)", err_A * 100.0, "%10.1f");
  print_matrix("relative error of Bc, entries with |paper| >= 0.05 (%)", err_B * 100.0, "%10.1f");
  std::printf("\nlargest relative error: %.1f %%\n", worst * 100.0);
  if (lat) {
    std::printf(
        "\nLateral plane (6-DOF model): x = [v, p, r, phi] (SNAME: v starboard +, phi "
        "starboard down +), u = rudder (rad, + turns the nose to starboard); %d runs "
        "(residual %.2e).\n\n",
        lat->runs, lat->fit_residual_rms);
    print_matrix("Ac lateral (identified)", lat->Ac, "%10.4f");
    print_matrix("Bc lateral (identified)", lat->Bc, "%10.4f");
  }
  return 0;
}

void register_identify(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<IdentifyArgs>();
  CLI::App* cmd = app.add_subcommand(
      "identify",
      "Identify the discrete diving model of an MJCF vehicle and compare it with the "
      "paper's");
  cmd->add_option("model", args->model, "MJCF vehicle (e.g. models/dolphin_mk2.xml)")->required();
  cmd->add_flag("--json", args->json, "Print JSON instead of tables");
  cmd->add_option("--speed", args->speed, "Surge speed of the operating point [m/s]")
      ->check(CLI::Range(0.05, 10.0));
  cmd->add_option("--depth", args->depth, "Depth of the operating point [m]")
      ->check(CLI::Range(0.0, 1000.0));
  cmd->callback([args, exit_code] { *exit_code = identify_command(*args); });
}

const CommandRegistrar kIdentify(40, register_identify);

}  // namespace
}  // namespace auvdive::app
