#include "core/random_stream.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace unipoint {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

RandomEngine make_stream(std::uint64_t run_seed, std::uint64_t env_index, std::uint64_t episode,
                         StreamPurpose purpose) {
  // chain the coordinates through the mixer so that e.g. (env 1, episode 2) and (env 2, episode 1)
  // land far apart; seed_seq spreads the 64-bit key over the whole Mersenne Twister state.
  std::uint64_t key = mix64(run_seed);
  key = mix64(key ^ env_index);
  key = mix64(key ^ episode);
  key = mix64(key ^ static_cast<std::uint64_t>(purpose));
  std::seed_seq seq{static_cast<std::uint32_t>(key), static_cast<std::uint32_t>(key >> 32),
                    static_cast<std::uint32_t>(run_seed), static_cast<std::uint32_t>(env_index)};
  return RandomEngine(seq);
}

double uniform01(RandomEngine& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniform(RandomEngine& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}

std::uint64_t uniform_index(RandomEngine& rng, std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("uniform_index: n must be positive");
  // rejection sampling on the largest multiple of n below 2^64
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return x % n;
}

double standard_normal(RandomEngine& rng) {
  // 1 - u keeps the logarithm's argument in (0, 1]
  const double u1 = 1.0 - uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double normal(RandomEngine& rng, double mean, double sigma) {
  return mean + sigma * standard_normal(rng);
}

bool bernoulli(RandomEngine& rng, double p) { return uniform01(rng) < p; }

}  // namespace unipoint
