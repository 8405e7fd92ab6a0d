#include "benchmarks/paired_comparison.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "benchmarks/number_format.h"
#include "benchmarks/success_stats.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

// `side` is 'a' or 'b'; `run` names the run in errors ("a", or "a2" for the second pair's A).
std::string method_of(const std::vector<EpisodeRecord>& records, std::string wanted, char side,
                      const std::string& run) {
  std::set<std::string> methods;
  for (const auto& r : records) methods.insert(r.key.method);
  std::string names;
  for (const auto& m : methods) names += (names.empty() ? "" : ", ") + m;
  if (wanted.empty()) {
    if (methods.size() == 1) return *methods.begin();
    throw std::runtime_error("compare: run " + run + " holds " +
                             (methods.empty() ? std::string("no episodes")
                                              : "the methods " + names) +
                             "; name one with --method-" + side);
  }
  if (!methods.count(wanted)) {
    throw std::runtime_error("compare: run " + run + " has no method '" + wanted +
                             "' (it holds: " + names + ")");
  }
  return wanted;
}

// Mean, and the standard error of the mean of B - A, of one quantity over pairs.
struct PairedMeans {
  std::size_t n = 0;
  double a_sum = 0.0, b_sum = 0.0, diff_sum = 0.0, diff_sq_sum = 0.0;

  void add(double a, double b) {
    ++n;
    a_sum += a;
    b_sum += b;
    diff_sum += b - a;
    diff_sq_sum += (b - a) * (b - a);
  }
  // Writes the means of A and B, of B - A, and its standard error (0 below 2 pairs); NaN for none.
  void finish(double* a_mean, double* b_mean, double* diff_mean, double* diff_se) const {
    if (n == 0) {
      *a_mean = *b_mean = *diff_mean = *diff_se = std::nan("");
      return;
    }
    const double count = static_cast<double>(n);
    *a_mean = a_sum / count;
    *b_mean = b_sum / count;
    *diff_mean = diff_sum / count;
    *diff_se = 0.0;
    if (n >= 2) {
      const double var =
          std::max(0.0, (diff_sq_sum - count * *diff_mean * *diff_mean) / (count - 1.0));
      *diff_se = std::sqrt(var / count);
    }
  }
};

// Sums of one group of pairs.
struct Accumulator {
  PairedComparison row;
  PairedMeans distance, max_progress;

  void add(const EpisodeRecord& a, const EpisodeRecord& b) {
    PairedComparison& r = row;
    ++r.pairs;
    r.identical += a.outcome == b.outcome && a.distance_m == b.distance_m && a.duration_s == b.duration_s;
    const bool sa = a.outcome == EpisodeEnd::kSuccess, sb = b.outcome == EpisodeEnd::kSuccess;
    r.successes_a += sa;
    r.successes_b += sb;
    r.success_lost += sa && !sb;
    r.success_gained += !sa && sb;
    const bool fa = a.outcome == EpisodeEnd::kFall, fb = b.outcome == EpisodeEnd::kFall;
    r.falls_a += fa;
    r.falls_b += fb;
    r.falls_added += !fa && fb;
    r.falls_removed += fa && !fb;
    distance.add(a.distance_m, b.distance_m);
    if (std::isfinite(a.max_progress_m) && std::isfinite(b.max_progress_m)) {
      max_progress.add(a.max_progress_m, b.max_progress_m);
    }
  }

  PairedComparison finish() const {
    PairedComparison r = row;
    r.success_p = mcnemar_exact_p(r.success_lost, r.success_gained);
    r.fall_p = mcnemar_exact_p(r.falls_added, r.falls_removed);
    r.progress_pairs = max_progress.n;
    max_progress.finish(&r.max_progress_a_m, &r.max_progress_b_m, &r.max_progress_diff_m,
                        &r.max_progress_diff_se_m);
    if (r.pairs == 0) return r;
    distance.finish(&r.distance_a_m, &r.distance_b_m, &r.distance_diff_m, &r.distance_diff_se_m);
    return r;
  }
};

nlohmann::json manifest_of(const std::filesystem::path& run) {
  const std::filesystem::path dir =
      std::filesystem::is_directory(run) ? run : run.parent_path();
  const std::filesystem::path path = dir / "manifest.json";
  if (!std::filesystem::exists(path)) return nullptr;
  try {
    return nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

}  // namespace

PairedComparisonResult compare_episodes(const std::vector<EpisodeRecord>& a, std::string method_a,
                                        const std::vector<EpisodeRecord>& b, std::string method_b) {
  return compare_episodes({RunPair{&a, std::move(method_a), &b, std::move(method_b)}});
}

PairedComparisonResult compare_episodes(const std::vector<RunPair>& pairs) {
  if (pairs.empty()) throw std::invalid_argument("compare: no pair of runs to compare");
  PairedComparisonResult result;
  std::vector<std::string> order;  // terrains in first-appearance order of the A runs
  std::map<std::string, Accumulator> by_terrain;
  Accumulator all;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const RunPair& pair = pairs[k];
    if (!pair.a || !pair.b) throw std::invalid_argument("compare: a run pair without its records");
    const std::string suffix = k == 0 ? "" : std::to_string(k + 1);
    const std::string method_a = method_of(*pair.a, pair.method_a, 'a', "a" + suffix);
    const std::string method_b = method_of(*pair.b, pair.method_b, 'b', "b" + suffix);
    std::map<EpisodeKey, const EpisodeRecord*> twins_b;
    for (const auto& r : *pair.b) {
      if (r.key.method == method_b) twins_b[without_method(r.key)] = &r;
    }
    const std::size_t pairs_before = all.row.pairs;
    std::size_t paired_b = 0;
    for (const auto& r : *pair.a) {
      if (r.key.method != method_a) continue;
      const auto twin = twins_b.find(without_method(r.key));
      if (twin == twins_b.end()) {
        ++result.unpaired_a;
        continue;
      }
      ++paired_b;  // found, whether or not a fault drops the pair
      if (r.outcome == EpisodeEnd::kSimFault || twin->second->outcome == EpisodeEnd::kSimFault) {
        ++result.unpaired_a;
        ++result.unpaired_b;
        continue;
      }
      if (!by_terrain.count(r.key.terrain)) order.push_back(r.key.terrain);
      by_terrain[r.key.terrain].add(r, *twin->second);
      all.add(r, *twin->second);
    }
    result.unpaired_b += twins_b.size() - paired_b;
    if (all.row.pairs == pairs_before) {
      throw std::runtime_error("compare: " +
                               (pairs.size() > 1 ? "run pair " + std::to_string(k + 1) + ": "
                                                 : std::string()) +
                               "no episode of '" + method_a + "' has a twin in '" + method_b +
                               "' (another protocol?)");
    }
  }
  for (const auto& t : order) {
    PairedComparison row = by_terrain[t].finish();
    row.terrain = t;
    result.rows.push_back(row);
  }
  PairedComparison total = all.finish();
  total.terrain = "all";
  result.rows.push_back(total);
  return result;
}

std::string paired_comparison_csv(const PairedComparisonResult& result) {
  std::ostringstream out;
  out << "terrain,pairs,identical,successes_a,successes_b,success_lost,success_gained,success_mcnemar_p,"
         "falls_a,falls_b,falls_added,falls_removed,fall_mcnemar_p,distance_a_m,distance_b_m,"
         "distance_diff_m,distance_diff_se_m,progress_pairs,max_progress_a_m,max_progress_b_m,"
         "max_progress_diff_m,max_progress_diff_se_m\n";
  for (const PairedComparison& r : result.rows) {
    out << r.terrain << "," << r.pairs << "," << r.identical << "," << r.successes_a << ","
        << r.successes_b << "," << r.success_lost << "," << r.success_gained << ","
        << format_p_value(r.success_p) << "," << r.falls_a << "," << r.falls_b << ","
        << r.falls_added << "," << r.falls_removed << "," << format_p_value(r.fall_p) << ","
        << format_fixed(r.distance_a_m, 3) << "," << format_fixed(r.distance_b_m, 3) << ","
        << format_fixed(r.distance_diff_m, 3) << "," << format_fixed(r.distance_diff_se_m, 3) << ","
        << r.progress_pairs << "," << format_fixed(r.max_progress_a_m, 3) << ","
        << format_fixed(r.max_progress_b_m, 3) << "," << format_fixed(r.max_progress_diff_m, 3)
        << "," << format_fixed(r.max_progress_diff_se_m, 3) << "\n";
  }
  return out.str();
}

void check_runs_are_paired(const std::filesystem::path& run_a, const std::filesystem::path& run_b) {
  const nlohmann::json ma = manifest_of(run_a), mb = manifest_of(run_b);
  if (ma.is_null() || mb.is_null()) return;
  for (const char* key : {"run_seed", "command_vx_mps", "training_seeds"}) {
    const auto* va = ma.contains("protocol") && ma["protocol"].contains(key) ? &ma["protocol"][key] : nullptr;
    const auto* vb = mb.contains("protocol") && mb["protocol"].contains(key) ? &mb["protocol"][key] : nullptr;
    if (va && vb && *va != *vb) {
      throw std::runtime_error("compare: the runs' episodes are not the same ones: protocol." +
                               std::string(key) + " is " + va->dump() + " in " + run_a.string() +
                               " and " + vb->dump() + " in " + run_b.string());
    }
  }
}

}  // namespace unipoint
