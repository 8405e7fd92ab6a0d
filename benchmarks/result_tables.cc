#include "benchmarks/result_tables.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "benchmarks/number_format.h"
#include "benchmarks/paper_reference.h"
#include "benchmarks/protocol.h"
#include "benchmarks/realworld_table.h"
#include "benchmarks/success_stats.h"
#include "core/atomic_file.h"

namespace unipoint {
namespace {

const std::string kNominalCondition = EvalCondition{}.name;

// Outcome counts of a group of episodes.
struct Tally {
  std::size_t success = 0, fall = 0, timeout = 0, policy_fault = 0, sim_fault = 0;
  double velocity_error_sum = 0, illegal_contact_sum = 0;

  void add(const EpisodeRecord& r) {
    switch (r.outcome) {
      case EpisodeEnd::kSuccess: ++success; break;
      case EpisodeEnd::kFall: ++fall; break;
      case EpisodeEnd::kTimeout: ++timeout; break;
      case EpisodeEnd::kPolicyFault: ++policy_fault; break;
      case EpisodeEnd::kSimFault: ++sim_fault; return;  // excluded from every average
    }
    velocity_error_sum += r.mean_velocity_error_mps;
    illegal_contact_sum += r.illegal_contact_ratio;
  }
  // episodes that count: all but simulation faults
  std::size_t n() const { return success + fall + timeout + policy_fault; }
  RateEstimate rate() const { return wilson_interval(success, n()); }
};

// Methods in first-appearance order of the sorted records (stable across runs).
std::vector<std::string> methods_of(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> out;
  for (const auto& r : records) {
    if (std::find(out.begin(), out.end(), r.key.method) == out.end()) out.push_back(r.key.method);
  }
  return out;
}

}  // namespace

const std::set<std::string>& degradation_terrains() {
  static const std::set<std::string> t = {"stairs", "beam", "stones", "barrier"};
  return t;
}

const std::vector<std::string>& paper_terrain_order() {
  static const std::vector<std::string> order = {"stairs", "platform", "gap",   "slope",
                                                 "discrete", "beam",   "stones", "barrier"};
  return order;
}

std::string sim_success_csv(const std::vector<EpisodeRecord>& records, int level,
                            const std::string& condition) {
  std::map<std::string, std::map<std::string, Tally>> tally;  // [method][terrain]
  std::map<std::string, std::size_t> sim_faults;
  for (const auto& r : records) {
    if (r.key.level != level || r.key.condition != condition) continue;
    tally[r.key.method][r.key.terrain].add(r);
    if (r.outcome == EpisodeEnd::kSimFault) ++sim_faults[r.key.method];
  }
  std::ostringstream out;
  out << "method";
  for (const auto& t : paper_terrain_order()) {
    out << "," << t << "_pct," << t << "_n," << t << "_ci95_low_pct," << t << "_ci95_high_pct,"
        << t << "_paper_pct";
  }
  out << ",sim_faults\n";
  const PaperReference& paper = paper_reference();
  for (const auto& m : methods_of(records)) {
    if (!tally.count(m)) continue;
    out << m;
    for (const auto& t : paper_terrain_order()) {
      const auto it = tally[m].find(t);
      const auto ref = paper.success(m, t);
      const std::string paper_cell = ref ? format_fixed(*ref, 1) : "";
      if (it == tally[m].end() || it->second.n() == 0) {
        out << ",,0,,," << paper_cell;
        continue;
      }
      const RateEstimate e = it->second.rate();
      out << "," << format_pct(e.rate) << "," << e.n << "," << format_pct(e.low) << "," << format_pct(e.high) << ","
          << paper_cell;
    }
    out << "," << sim_faults[m] << "\n";
  }
  return out.str();
}

std::string success_by_level_csv(const std::vector<EpisodeRecord>& records) {
  using Group = std::tuple<std::string, std::string, std::string, int>;
  std::map<Group, Tally> tally;
  std::vector<Group> order;
  for (const auto& r : records) {
    const Group g{r.key.method, r.key.condition, r.key.terrain, r.key.level};
    if (!tally.count(g)) order.push_back(g);
    tally[g].add(r);
  }
  std::ostringstream out;
  out << "method,condition,terrain,level,n,successes,success_pct,ci95_low_pct,ci95_high_pct,"
         "falls,timeouts,policy_faults,sim_faults\n";
  for (const Group& g : order) {
    const Tally& t = tally[g];
    const RateEstimate e = t.rate();
    out << std::get<0>(g) << "," << std::get<1>(g) << "," << std::get<2>(g) << "," << std::get<3>(g)
        << "," << t.n() << "," << t.success << "," << format_pct(e.rate) << "," << format_pct(e.low) << ","
        << format_pct(e.high) << "," << t.fall << "," << t.timeout << "," << t.policy_fault << ","
        << t.sim_fault << "\n";
  }
  return out.str();
}

std::string degradation_csv(const std::vector<EpisodeRecord>& records) {
  using Group = std::pair<std::string, std::string>;
  std::map<Group, Tally> tally;
  std::map<Group, std::set<std::string>> terrains;
  std::vector<Group> order;
  // each episode's nominal twin: same method and coordinates, condition "nominal"
  std::map<EpisodeKey, EpisodeEnd> nominal;
  for (const auto& r : records) {
    if (!degradation_terrains().count(r.key.terrain)) continue;
    const Group g{r.key.method, r.key.condition};
    if (!tally.count(g)) order.push_back(g);
    tally[g].add(r);
    terrains[g].insert(r.key.terrain);
    if (r.key.condition == kNominalCondition) nominal[without_condition(r.key)] = r.outcome;
  }
  // each condition's episodes against their nominal twins, both free of simulation faults
  struct Paired {
    std::size_t n = 0, lost = 0, gained = 0;
  };
  std::map<Group, Paired> paired;
  for (const auto& r : records) {
    if (!degradation_terrains().count(r.key.terrain) || r.key.condition == kNominalCondition) continue;
    const auto twin = nominal.find(without_condition(r.key));
    if (twin == nominal.end() || twin->second == EpisodeEnd::kSimFault ||
        r.outcome == EpisodeEnd::kSimFault) {
      continue;
    }
    Paired& p = paired[{r.key.method, r.key.condition}];
    ++p.n;
    const bool before = twin->second == EpisodeEnd::kSuccess, after = r.outcome == EpisodeEnd::kSuccess;
    p.lost += before && !after;
    p.gained += !before && after;
  }
  std::ostringstream out;
  out << "method,condition,terrains,n,success_pct,ci95_low_pct,ci95_high_pct,paper_pct,"
         "paired_n,lost_vs_nominal,gained_vs_nominal,mcnemar_p\n";
  const PaperReference& paper = paper_reference();
  for (const Group& g : order) {
    const RateEstimate e = tally[g].rate();
    std::string names;
    for (const auto& t : terrains[g]) names += (names.empty() ? "" : "+") + t;
    // conditions named point_loss_<pct> line up with the paper's test-time point-loss levels
    std::string paper_cell;
    const std::string prefix = "point_loss_";
    if (g.second.rfind(prefix, 0) == 0) {
      try {
        const double loss = std::stod(g.second.substr(prefix.size()));
        const auto m = paper.degradation.find(g.first);
        if (m != paper.degradation.end()) {
          const auto v = m->second.find(loss);
          if (v != m->second.end()) paper_cell = format_fixed(v->second, 1);
        }
      } catch (const std::exception&) {
      }
    }
    out << g.first << "," << g.second << "," << names << "," << e.n << "," << format_pct(e.rate) << ","
        << format_pct(e.low) << "," << format_pct(e.high) << "," << paper_cell << ",";
    const auto p = paired.find(g);
    if (p != paired.end()) {
      out << p->second.n << "," << p->second.lost << "," << p->second.gained << ","
          << format_p_value(mcnemar_exact_p(p->second.lost, p->second.gained));
    } else {
      out << ",,,";  // the nominal row, or a condition without nominal twins
    }
    out << "\n";
  }
  return out.str();
}

std::string ablation_metrics_csv(const std::vector<EpisodeRecord>& records) {
  using Group = std::pair<std::string, std::string>;
  std::map<Group, Tally> tally;
  std::vector<Group> order;
  for (const auto& r : records) {
    if (r.key.condition != kNominalCondition) continue;
    const Group g{r.key.method, r.key.terrain};
    if (!tally.count(g)) order.push_back(g);
    tally[g].add(r);
  }
  const PaperReference& paper = paper_reference();
  // the paper quotes the illegal-contact ratio per terrain for the full policy ("unipoint") and
  // the no-foot-sole-scan ablation
  const auto paper_contact = [&](const std::string& method, const std::string& terrain) {
    const auto metric = paper.ablation.find("illegal_contact_ratio_pct");
    if (metric == paper.ablation.end()) return std::string();
    const auto t = metric->second.find(terrain);
    if (t == metric->second.end()) return std::string();
    const std::string row = method == "unipoint" ? "full" : method;
    const auto v = t->second.find(row);
    return v == t->second.end() ? std::string() : format_fixed(v->second, 1);
  };
  std::ostringstream out;
  out << "method,terrain,n,mean_abs_velocity_error_mps,illegal_contact_ratio_pct,"
         "paper_illegal_contact_ratio_pct\n";
  for (const Group& g : order) {
    const Tally& t = tally[g];
    const std::size_t n = t.n();
    const double vel = n ? t.velocity_error_sum / static_cast<double>(n) : 0.0;
    const double contact = n ? t.illegal_contact_sum / static_cast<double>(n) : 0.0;
    out << g.first << "," << g.second << "," << n << "," << format_fixed(vel, 3) << "," << format_pct(contact)
        << "," << paper_contact(g.first, g.second) << "\n";
  }
  return out.str();
}

void write_result_tables(const std::filesystem::path& dir, const std::vector<EpisodeRecord>& records) {
  std::vector<EpisodeRecord> sorted = records;
  std::sort(sorted.begin(), sorted.end(),
            [](const EpisodeRecord& a, const EpisodeRecord& b) { return a.key < b.key; });
  int hardest = -1;
  for (const auto& r : sorted) hardest = std::max(hardest, r.key.level);
  write_file_atomic(dir / "sim_success.csv", sim_success_csv(sorted, hardest, "nominal"));
  write_file_atomic(dir / "success_by_level.csv", success_by_level_csv(sorted));
  write_file_atomic(dir / "degradation.csv", degradation_csv(sorted));
  write_file_atomic(dir / "ablation_metrics.csv", ablation_metrics_csv(sorted));
  if (has_exact_settings(sorted)) write_file_atomic(dir / "realworld.csv", realworld_csv(sorted));
}

}  // namespace unipoint
