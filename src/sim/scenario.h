// A scenario: every setting of one run, validated, with defaults, in SI
// units (angles in radians; YAML keys ending in _deg take degrees).
//
// Keys are declared once, in the table in scenario.cc; that table drives
// parsing, --set overrides, validation and the resolved scenario.yaml, so
// a key cannot be read in one place and forgotten in another.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace auvdive {

// A bad scenario (or sweep) file or override: the message names the file,
// the key path and what was expected. The command line exits with 2.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ScenarioPlant {
  std::string type = "paper";                    // paper | mujoco
  std::string model = "models/dolphin_mk2.xml";  // MJCF, relative to the scenario's directory
  double timestep = 0.001;                       // MuJoCo step [s]
  std::string integrator = "euler";              // euler | rk4 | implicit
  double wave_update_period = 0.02;              // wave kinematics refresh [s]
  // Most physics steps a run may take (duration / timestep; the paper plant
  // steps once per control period): a typo such as duration = 1e6 with
  // timestep = 1e-5 is refused instead of running for days. The default,
  // 1e7, is about an hour of the MuJoCo plant on one core.
  std::int64_t max_steps = 10000000;
};

struct ScenarioVehicle {
  double speed = 1.832;           // surge speed [m/s]
  double length = 5.94;           // hull length for the wave loads [m]
  double diameter = 0.99;         // hull diameter [m]
  double heave_mass = 5400.0;     // effective heave mass for the paper plant's wave load [kg]
  double pitch_inertia = 8900.0;  // effective pitch inertia for the paper plant [kg m^2]
};

struct ScenarioPid {
  double depth_kp = 0.2;        // heave acceleration per metre of depth error [1/s^2]
  double depth_ki = 0.002;      // [1/s^3]
  double depth_kd = 0.4;        // per m/s of depth rate [1/s]
  double pitch_kp = 0.5;        // pitch acceleration per rad of pitch error [1/s^2]
  double pitch_kd = 1.2;        // per rad/s of pitch rate [1/s]
  double integral_limit = 2.0;  // |integral of depth error| cap [m s]
};

struct ScenarioNpc {
  int max_iterations = 50;
  double max_time = 0.0;       // per program [s]; 0: none (reproducible); > 0: see run.h
  double tolerance = 1e-6;     // relative tolerance on the cost
  bool force_failure = false;  // testing: make every solve fail
};

struct ScenarioController {
  std::string type = "pid";              // pid | pc-nmol | npc
  double period = 0.1;                   // control period Ts [s]
  int horizon = 30;                      // Np
  int control_horizon = 2;               // Nu
  double output_weight = 1.0;            // Q = q I
  double input_weight = 10.0;            // R = r I (on moves)
  std::string qp_solver = "active-set";  // active-set | hildreth
  std::string linearization = "paper";   // paper | taylor | quasi-lpv
  int hildreth_max_iterations = 200;
  double hildreth_tolerance = 1e-8;
  // SOR omega in (0, 2); 1 is the paper's plain Hildreth step, 1.7 the
  // value that brought the fewest QPs of the paper scenario to the cap.
  double hildreth_relaxation = 1.7;
  double soft_penalty = 1e4;  // exact penalty on output-bound slack
  // The predictive controllers constrain |pitch| <= pitch_limit - backoff
  // (constraint tightening: a margin for the physics not being the model);
  // the metrics keep the true limit.
  double pitch_backoff = 0.0;
  std::string prediction_model = "paper";  // paper | linear (g switched off)
  ScenarioPid pid;
  ScenarioNpc npc;
};

struct ScenarioObserver {
  std::string type = "truth";  // truth | roso | foso
  std::string gain = "lmi";    // lmi | paper
  double lipschitz = 0.01;
  double heave_vel = 0.0;  // initial estimate
  double pitch_rate = 0.0;
  double depth = 0.0;
  double pitch = 0.0;
  bool compare = false;  // also run the other observer on the same data (Fig. 2)
};

struct ScenarioReference {
  // [time, depth] points, linear in between, held after the last.
  std::vector<std::pair<double, double>> depth = {{0.0, 3.5}};
  double pitch = 0.0;
};

struct ScenarioConstraints {
  double bow_limit = 30.0 * M_PI / 180.0;
  double stern_limit = 25.0 * M_PI / 180.0;
  double fin_rate_limit = 5.0 * M_PI / 180.0;
  double pitch_limit = 5.0 * M_PI / 180.0;
  double depth_min = 0.0;
  double depth_max = 5.0;
};

struct ScenarioInitial {
  double depth = 0.0;
  double pitch = 0.0;
  double heave_vel = 0.0;
  double pitch_rate = 0.0;
};

struct ScenarioSensors {
  double depth_noise_std = 0.0;  // [m]
  double pitch_noise_std = 0.0;  // [rad]
  int delay_steps = 0;           // measurement delay in control periods
};

struct ScenarioWaves {
  std::string spectrum = "none";  // none | pierson-moskowitz | jonswap
  double significant_height = 0.88;
  double peak_period = 7.5;                // the period named by period_convention [s]
  std::string period_convention = "peak";  // peak | mean | zero-crossing
  double jonswap_gamma = 3.3;
  double encounter_angle = 45.0 * M_PI / 180.0;  // 0 = following sea
  int components = 271;
  double omega_min = 0.3;  // band [rad/s]
  double omega_max = 3.0;
  double drag_coefficient = 0.65;
  double inertia_coefficient = 1.95;  // Cm = 1 + Ca on the fluid acceleration
  std::int64_t seed = 1;
  int strips = 16;
  std::string load_mapping = "physical";  // physical | paper (paper plant only)
  double load_scale = 1.0;
};

// Multiplicative perturbations of the MJCF vehicle (1 = as modelled).
struct ScenarioPerturb {
  double mass = 1.0;
  double buoyancy = 1.0;
  double added_mass = 1.0;
  double drag = 1.0;
  double lift = 1.0;
  double fin_area = 1.0;
  double cg_x = 0.0;  // shift of the centre of gravity forward [m]
  double cg_z = 0.0;  // shift of the centre of gravity down [m]
};

struct ScenarioMetrics {
  double settling_band = 0.05;  // [m]
  double steady_start = 40.0;   // start of the window of depth_rmse_settled [s]
};

struct ScenarioRender {
  int fps = 30;
  int width = 1280;
  int height = 720;
  std::string camera = "side";  // side | chase | below | above
};

struct Scenario {
  std::string name = "unnamed";
  double duration = 100.0;
  std::int64_t seed = 1;
  ScenarioPlant plant;
  ScenarioVehicle vehicle;
  ScenarioController controller;
  ScenarioObserver observer;
  ScenarioReference reference;
  ScenarioConstraints constraints;
  ScenarioInitial initial;
  ScenarioSensors sensors;
  ScenarioWaves waves;
  ScenarioPerturb perturb;
  ScenarioMetrics metrics;
  ScenarioRender render;

  std::string source;      // the file it came from ("" if built in code)
  std::string source_dir;  // its directory, for relative paths (plant.model)

  // The depth reference at time t.
  double depth_ref(double t) const;
  // plant.model resolved against the scenario's directory.
  std::string model_path() const;
};

// One --set override: "a.b.c=value" (value in YAML syntax).
struct Override {
  std::string path;
  std::string value;
};
// Parses "a.b=value"; throws ScenarioError naming the text on bad syntax.
Override parse_override(const std::string& text);

// Reads, overrides and validates a scenario file.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});
// The same from YAML text (source names it in messages).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        const std::vector<Override>& overrides = {});
// The resolved scenario, every key written out, as YAML text.
std::string scenario_to_yaml(const Scenario& s);
// Every key path the schema knows (for documentation and sweeps).
std::vector<std::string> scenario_keys();

}  // namespace auvdive
