// The `unipoint` command line: subcommands come from benchmarks/cli/cmd_*.cc.

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "core/mpi_comm.h"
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
  // under mpirun/srun every rank runs the same command (bench shards over ranks, train averages
  // gradients); a plain start stays a single process and never touches MPI
  unipoint::mpi::init_if_launched(&argc, &argv);
  struct MpiFinalizer {
    ~MpiFinalizer() { unipoint::mpi::finalize(); }  // on every way out of main
  } mpi_finalizer;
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
    // a failure on one rank must not leave the others blocked in a collective forever
    if (unipoint::mpi::size() > 1) unipoint::mpi::abort_all(1);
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
