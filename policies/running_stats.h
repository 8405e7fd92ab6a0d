#pragma once
// Running mean and variance of a vector-valued signal over every sample seen, merged batch by
// batch (Chan et al.'s parallel form of Welford's update), in double precision. The trainer's
// observation normalization; the sums can be merged across MPI ranks exactly the same way.

#include <cstdint>
#include <span>
#include <vector>

namespace unipoint {

class RunningStats {
 public:
  explicit RunningStats(std::size_t dim = 0);

  std::size_t dim() const { return mean_.size(); }
  double count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  // Population variance per component (0 before any sample).
  std::vector<double> variance() const;
  // sqrt(variance) + epsilon: what normalization divides by (epsilon keeps constant inputs,
  // e.g. a zero command component, from being blown up).
  std::vector<float> std_for_normalization(double epsilon = 1e-2) const;
  std::vector<float> mean_float() const;

  // Adds `rows` samples stored row-major with `dim()` floats each.
  void add_batch(std::span<const float> data, std::size_t rows);
  // Merges another summary (count, mean, M2) into this one.
  void merge(double count, std::span<const double> mean, std::span<const double> m2);

  // Raw state for checkpoints: count, mean, M2 (sum of squared deviations).
  const std::vector<double>& m2() const { return m2_; }
  void restore(double count, std::vector<double> mean, std::vector<double> m2);

 private:
  double count_ = 0;
  std::vector<double> mean_, m2_;
};

}  // namespace unipoint
