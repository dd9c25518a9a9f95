// auvdive compare RUN_DIR RUN_DIR... [--out DIR]
#include <cstdio>
#include <stdexcept>

#include "src/app/commands.h"
#include "src/report/output_file.h"
#include "src/sim/compare.h"

namespace auvdive::app {
namespace {

void register_compare(CLI::App& app, int* exit_code) {
  struct Args {
    std::vector<std::string> dirs;
    std::string out = "renders/compare";
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Overlay finished runs (paper Fig. 4 and 5) and tabulate their metrics");
  cmd->add_option("runs", a->dirs, "Run directories")->required();
  cmd->add_option("--out", a->out, "Where the figures and metrics.md go (default renders/compare)");
  cmd->callback([a, exit_code] {
    try {
      const CompareResult r = compare_runs(a->dirs, a->out);
      std::fputs(r.table.c_str(), stdout);
      for (const auto& f : r.files) std::printf("wrote %s\n", f.c_str());
      *exit_code = 0;
    } catch (const OutputError& e) {
      // a file that cannot be written is a run-time failure, not bad input
      std::fprintf(stderr, "auvdive compare: %s\n", e.what());
      *exit_code = 1;
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "auvdive compare: %s\n", e.what());
      *exit_code = 2;
    }
  });
}

const CommandRegistrar kCompare(60, register_compare);

}  // namespace
}  // namespace auvdive::app
