#pragma once
// Two methods (or two runs of one) compared episode by episode. A bench gives every method the
// same episodes (benchmarks/protocol.cc: the seed leaves out the method), so two runs of one
// protocol and run seed, or two methods of one run, meet the same tiles, starts, randomization
// and draws: a difference between paired episodes is the policies' doing. Pairs are matched by
// (condition, terrain, level, seed, env, rollout); a pair with a simulation fault on either side
// is left out. With few successes (the checkpoints of issue 9) the falls are the outcome that
// moves, so both get an exact McNemar test.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/episode.h"

namespace unipoint {

struct PairedComparison {
  std::string terrain;  // a terrain (or exact setting) name, or "all"
  std::size_t pairs = 0;
  std::size_t identical = 0;  // same outcome, distance and duration to the last digit
  std::size_t successes_a = 0, successes_b = 0;
  std::size_t success_lost = 0, success_gained = 0;  // B against A
  double success_p = 1.0;                            // exact McNemar, two-sided
  std::size_t falls_a = 0, falls_b = 0;  // falls and illegal contacts (outcome "fall")
  std::size_t falls_added = 0, falls_removed = 0;
  double fall_p = 1.0;
  double distance_a_m = 0.0, distance_b_m = 0.0;  // means over the pairs
  double distance_diff_m = 0.0;     // mean of B - A
  double distance_diff_se_m = 0.0;  // its standard error (sample sd / sqrt(pairs)); 0 below 2
  // The same for the greatest progress of an episode (EpisodeRecord::max_progress_m), over the
  // pairs where both sides recorded it (files written before session 23 did not): NaN for none.
  std::size_t progress_pairs = 0;
  double max_progress_a_m = 0.0, max_progress_b_m = 0.0;
  double max_progress_diff_m = 0.0, max_progress_diff_se_m = 0.0;
};

struct PairedComparisonResult {
  std::vector<PairedComparison> rows;  // terrains in first-appearance order of A, then "all"
  std::size_t unpaired_a = 0, unpaired_b = 0;  // episodes without a twin (or a sim fault pair)
};

// Pairs method `method_a` of `a` with `method_b` of `b`. An empty method name takes the file's
// only method (an error naming its methods when it has several); a name it lacks is an error.
PairedComparisonResult compare_episodes(const std::vector<EpisodeRecord>& a, std::string method_a,
                                        const std::vector<EpisodeRecord>& b, std::string method_b);

// One pair of runs for the pooled comparison below (the records are not owned).
struct RunPair {
  const std::vector<EpisodeRecord>* a = nullptr;
  std::string method_a;
  const std::vector<EpisodeRecord>* b = nullptr;
  std::string method_b;
};

// Several pairs of runs pooled, e.g. A and B trained with several seeds and each pair benched
// alike: episodes are matched within each pair only, and every matched pair of every run pair is
// one more pair of the rows. Counts add, the McNemar tests take the pooled discordant counts, and
// the distance statistics are over all the pairs. A run pair in which no episode has a twin is an
// error naming it (1-based); so is an empty list.
PairedComparisonResult compare_episodes(const std::vector<RunPair>& pairs);

// The result as CSV, one row per terrain and "all".
std::string paired_comparison_csv(const PairedComparisonResult& result);

// Refuses two run folders whose manifests (manifest.json, when both have one) say their episodes
// are not the same ones: another run seed, command speed, or number of training seeds. A path to
// episodes.csv stands for its folder.
void check_runs_are_paired(const std::filesystem::path& run_a, const std::filesystem::path& run_b);

}  // namespace unipoint
