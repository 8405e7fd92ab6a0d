#pragma once
// The paper's figures (benchmarks/reference/paper_*.csv, copied from the paper's tables), for
// printing beside ours. Never used to compute or tune anything.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace unipoint {

struct PaperReference {
  // success rate (%) at the hardest level: [method][terrain]
  std::map<std::string, std::map<std::string, double>> sim_success;
  // mean success (%) over stairs, beam, stones, barrier under test-time point loss:
  // [method][point_loss_pct]
  std::map<std::string, std::map<double, double>> degradation;
  // [metric][terrain][row] with row "full" or the ablation's name
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> ablation;

  // real-robot successes out of `trials` per setting (paper_real_world.csv), in the paper's row
  // order; a method the paper did not run on a setting has no entry
  struct RealWorldRow {
    std::string terrain;  // "stairs", ..., "backward_stairs"
    std::string setting;  // "20 cm steps", ...
    std::map<std::string, int> successes;  // [method]
  };
  std::vector<RealWorldRow> real_world;
  std::vector<std::string> real_world_methods;  // the table's method columns, in its order
  int real_world_trials = 20;

  std::optional<double> success(const std::string& method, const std::string& terrain) const;
};

// Loads the shipped reference tables; errors name the file and line.
const PaperReference& paper_reference();

}  // namespace unipoint
