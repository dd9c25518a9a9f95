// The subcommands of `auvdive`. Each command file defines a function that
// adds one subcommand to the application and registers it with a static
// CommandRegistrar, so a new command needs no edit elsewhere:
//
//   void register_waves(CLI::App& app, int* exit_code);
//   static const CommandRegistrar kWaves(30, register_waves);
//
// The command's callback stores the process exit status in *exit_code:
// 0 success, 1 a run, solver or physics failed, 2 bad input (scenario,
// model file, options). Throwing ScenarioError also gives 2.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace auvdive::app {

using RegisterFn = void (*)(CLI::App& app, int* exit_code);

struct CommandRegistrar {
  // `order` sorts the commands in --help.
  CommandRegistrar(int order, RegisterFn fn);
};

// All registered commands in order (used by main).
std::vector<RegisterFn> registered_commands();

// "1280x720" into width and height; false on anything else.
bool parse_size(const std::string& text, int* width, int* height);

// A matrix as JSON rows, null for a non-finite entry.
nlohmann::json matrix_json(const Eigen::MatrixXd& m);

// Adds the repeatable `--set key.path=value` option to a subcommand.
void add_set_option(CLI::App* cmd, std::vector<std::string>* sets);

}  // namespace auvdive::app
