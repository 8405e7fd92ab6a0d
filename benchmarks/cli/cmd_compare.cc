// `unipoint compare A B [A2 B2 ...] [--method-a M] [--method-b M] [--out FILE]`: two bench runs
// (or two methods of one run) of the same protocol and run seed compared episode by episode
// (benchmarks/paired_comparison.h): per terrain and in all, the pairs, how many are identical,
// the successes and falls each side has and the exact McNemar p of their changes, and the mean
// distance difference B - A with its standard error, and the same for the greatest progress
// (over the pairs whose files record it). A and B are run folders or episodes.csv.
// More pairs (A2 B2: A and B trained with another seed, say) are pooled with the first: each is
// matched within itself and checked like the first, and the rows count the pairs of all.

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchmarks/cli/command_registry.h"
#include "benchmarks/episodes_csv.h"
#include "benchmarks/paired_comparison.h"
#include "core/atomic_file.h"

namespace unipoint::cli {
namespace {

struct CompareArgs {
  std::vector<std::string> runs;  // A B [A2 B2 ...]
  std::string method_a, method_b, out;
};

std::filesystem::path episodes_of(const std::string& run) {
  const std::filesystem::path p(run);
  return std::filesystem::is_directory(p) ? p / "episodes.csv" : p;
}

void run_compare(const CompareArgs& args) {
  if (args.runs.size() < 2 || args.runs.size() % 2 != 0) {
    throw std::runtime_error("compare: runs come in pairs, A B [A2 B2 ...]; got " +
                             std::to_string(args.runs.size()));
  }
  std::vector<std::vector<EpisodeRecord>> records;
  for (std::size_t i = 0; i < args.runs.size(); i += 2) {
    check_runs_are_paired(args.runs[i], args.runs[i + 1]);
  }
  for (const auto& run : args.runs) records.push_back(read_episodes_csv(episodes_of(run)));
  std::vector<RunPair> pairs;
  for (std::size_t i = 0; i < records.size(); i += 2) {
    pairs.push_back(RunPair{&records[i], args.method_a, &records[i + 1], args.method_b});
  }
  const PairedComparisonResult result = compare_episodes(pairs);
  const std::string csv = paired_comparison_csv(result);
  if (args.out.empty()) {
    std::cout << csv;
  } else {
    write_file_atomic(args.out, csv);
  }
  std::cerr << "compare: " << result.rows.back().pairs << " pairs";
  if (pairs.size() > 1) std::cerr << " from " << pairs.size() << " pairs of runs";
  std::cerr << "; " << result.unpaired_a << " episodes of A and " << result.unpaired_b
            << " of B without a twin (or with a simulation fault on either side)\n";
}

CommandRegistrar compare_registrar(12, "compare", [](CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Compare two bench runs (or two methods of one) episode by episode");
  sub->add_option("runs", args->runs,
                  "A B [A2 B2 ...]: run folders or episodes.csv; pairs after the first are "
                  "pooled with it (one pair per training seed, say)")
      ->required()
      ->expected(2, -1);
  sub->add_option("--method-a", args->method_a, "Method of A (default: A's only method)");
  sub->add_option("--method-b", args->method_b, "Method of B (default: B's only method)");
  sub->add_option("--out", args->out, "CSV file (default: standard output)");
  sub->callback([args] { run_compare(*args); });
});

}  // namespace
}  // namespace unipoint::cli
