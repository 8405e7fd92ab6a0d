// `unipoint perf env`: speed and memory of the sensorless environment step beside MuJoCo.

#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/cli/perf_command.h"
#include "benchmarks/env_perf.h"
#include "core/atomic_file.h"

namespace unipoint::cli {
namespace {

CommandRegistrar perf_env_registrar(41, "perf env", [](CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>("results/perf/env.json");
  auto seconds = std::make_shared<double>(2.0);
  CLI::App* sub = perf_command(app).add_subcommand(
      "env", "Control steps per second of the sensorless task step, beside MuJoCo on the same robot");
  sub->add_flag("--json", *json, "Print the figures as JSON");
  sub->add_option("--out", *out, "Where to write the JSON figures")->capture_default_str();
  sub->add_option("--seconds", *seconds, "Measuring time per case")->capture_default_str();
  sub->callback([json, out, seconds] {
    EnvPerfOptions o;
    o.seconds_per_case = *seconds;
    const auto figures = measure_env_performance(o);
    const std::string text = env_perf_json(figures);
    write_file_atomic(*out, text);
    if (*json) {
      std::cout << text;
    } else {
      for (const auto& f : figures) std::cout << f.name << " = " << f.value << " " << f.unit << "\n";
      std::cout << "written to " << *out << "\n";
    }
  });
});

}  // namespace
}  // namespace unipoint::cli
