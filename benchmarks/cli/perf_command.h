#pragma once
// The `unipoint perf` parent command, shared by every `perf <what>` subcommand. Each lives in its
// own cmd_perf_<what>.cc and adds itself under the parent with
//   CLI::App* sub = unipoint::cli::perf_command(app).add_subcommand("what", "...");
// whichever registrar runs first creates the parent.

#include <CLI/CLI.hpp>

namespace unipoint::cli {

inline CLI::App& perf_command(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == "perf") return *sub;
  CLI::App* perf = app.add_subcommand("perf", "Performance figures of this build (results/perf/)");
  perf->require_subcommand(1);
  return *perf;
}

}  // namespace unipoint::cli
