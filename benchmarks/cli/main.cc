// The `unipoint` command line: subcommands come from benchmarks/cli/cmd_*.cc.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "core/version.h"
#include "policies/torch_runtime.h"

namespace {

void print_version() {
  const unipoint::BuildInfo b = unipoint::build_info();
  const unipoint::TorchRuntimeInfo t = unipoint::torch_runtime_info();
  std::cout << "unipoint " << b.version << " (commit " << b.git_commit << ", " << b.build_type
            << ", " << b.compiler << ")\n"
            << "  Bullet   " << b.bullet_version << " (" << b.bullet_precision << " precision)\n"
            << "  Embree   " << b.embree_version << "\n"
            << "  libtorch " << t.version << " (BLAS " << t.blas << ", " << t.intra_op_threads
            << " threads)\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"UniPoint Bench: humanoid locomotion over hard terrain with simulated LiDAR and "
               "depth cameras"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "Print versions of unipoint, Bullet, Embree, libtorch");
  unipoint::cli::register_all_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    // subcommands run from parse callbacks; their errors land here
    std::cerr << "unipoint: error: " << e.what() << "\n";
    return 1;
  }
  if (show_version) {
    print_version();
    return 0;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
    return 0;
  }
  return 0;
}
