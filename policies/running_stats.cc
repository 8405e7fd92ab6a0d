#include "policies/running_stats.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace unipoint {

RunningStats::RunningStats(std::size_t dim) : mean_(dim, 0.0), m2_(dim, 0.0) {}

std::vector<double> RunningStats::variance() const {
  std::vector<double> v(dim(), 0.0);
  if (count_ > 0)
    for (std::size_t j = 0; j < dim(); ++j) v[j] = m2_[j] / count_;
  return v;
}

std::vector<float> RunningStats::std_for_normalization(double epsilon) const {
  const std::vector<double> var = variance();
  std::vector<float> s(dim());
  for (std::size_t j = 0; j < dim(); ++j) s[j] = static_cast<float>(std::sqrt(var[j]) + epsilon);
  return s;
}

std::vector<float> RunningStats::mean_float() const {
  return std::vector<float>(mean_.begin(), mean_.end());
}

void RunningStats::add_batch(std::span<const float> data, std::size_t rows) {
  if (rows == 0) return;
  if (data.size() != rows * dim())
    throw std::invalid_argument("RunningStats::add_batch: " + std::to_string(data.size()) +
                                " floats for " + std::to_string(rows) + " rows of " +
                                std::to_string(dim()));
  // the batch's own mean and M2 (two passes: exact enough in double), then one merge
  std::vector<double> mean(dim(), 0.0), m2(dim(), 0.0);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t j = 0; j < dim(); ++j) mean[j] += data[r * dim() + j];
  for (double& m : mean) m /= static_cast<double>(rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t j = 0; j < dim(); ++j) {
      const double d = data[r * dim() + j] - mean[j];
      m2[j] += d * d;
    }
  merge(static_cast<double>(rows), mean, m2);
}

void RunningStats::merge(double count, std::span<const double> mean, std::span<const double> m2) {
  if (mean.size() != dim() || m2.size() != dim())
    throw std::invalid_argument("RunningStats::merge: dimension mismatch");
  if (count <= 0) return;
  const double total = count_ + count;
  for (std::size_t j = 0; j < dim(); ++j) {
    const double delta = mean[j] - mean_[j];
    mean_[j] += delta * count / total;
    m2_[j] += m2[j] + delta * delta * count_ * count / total;
  }
  count_ = total;
}

void RunningStats::restore(double count, std::vector<double> mean, std::vector<double> m2) {
  if (mean.size() != m2.size()) throw std::invalid_argument("RunningStats::restore: size mismatch");
  count_ = count;
  mean_ = std::move(mean);
  m2_ = std::move(m2);
}

}  // namespace unipoint
