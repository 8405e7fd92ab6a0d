// `unipoint compare A B [--method-a M] [--method-b M] [--out FILE]`: two bench runs (or two
// methods of one run) of the same protocol and run seed compared episode by episode
// (benchmarks/paired_comparison.h): per terrain and in all, the pairs, how many are identical,
// the successes and falls each side has and the exact McNemar p of their changes, and the mean
// distance difference B - A with its standard error. A and B are run folders or episodes.csv.

#include <filesystem>
#include <iostream>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/episodes_csv.h"
#include "benchmarks/paired_comparison.h"
#include "core/atomic_file.h"

namespace unipoint::cli {
namespace {

struct CompareArgs {
  std::string a, b, method_a, method_b, out;
};

std::filesystem::path episodes_of(const std::string& run) {
  const std::filesystem::path p(run);
  return std::filesystem::is_directory(p) ? p / "episodes.csv" : p;
}

void run_compare(const CompareArgs& args) {
  check_runs_are_paired(args.a, args.b);
  const PairedComparisonResult result =
      compare_episodes(read_episodes_csv(episodes_of(args.a)), args.method_a,
                       read_episodes_csv(episodes_of(args.b)), args.method_b);
  const std::string csv = paired_comparison_csv(result);
  if (args.out.empty()) {
    std::cout << csv;
  } else {
    write_file_atomic(args.out, csv);
  }
  std::cerr << "compare: " << result.rows.back().pairs << " pairs; " << result.unpaired_a
            << " episodes of A and " << result.unpaired_b
            << " of B without a twin (or with a simulation fault on either side)\n";
}

CommandRegistrar compare_registrar(12, "compare", [](CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Compare two bench runs (or two methods of one) episode by episode");
  sub->add_option("a", args->a, "Run folder or episodes.csv of A")->required();
  sub->add_option("b", args->b, "Run folder or episodes.csv of B")->required();
  sub->add_option("--method-a", args->method_a, "Method of A (default: A's only method)");
  sub->add_option("--method-b", args->method_b, "Method of B (default: B's only method)");
  sub->add_option("--out", args->out, "CSV file (default: standard output)");
  sub->callback([args] { run_compare(*args); });
});

}  // namespace
}  // namespace unipoint::cli
