#pragma once
// Seeded random streams. Every random draw in the simulator goes through a stream derived from
// (run seed, environment index, episode, purpose), so a result never depends on how work was split
// over threads or processes. The draws below are written out here instead of using
// std::uniform_real_distribution / std::normal_distribution, whose algorithms are
// implementation-defined: the same seed gives the same numbers with any standard library.

#include <cstdint>
#include <random>

namespace unipoint {

// What a stream is for; separate purposes never share draws, so adding draws to one
// (say, more sensor noise) leaves every other stream unchanged.
enum class StreamPurpose : std::uint64_t {
  kTerrain = 1,
  kReset = 2,
  kCommand = 3,
  kDomainRandomization = 4,
  kActionDelay = 5,
  kObservationNoise = 6,
  kLidarNoise = 7,
  kCameraNoise = 8,
  kPointDegradation = 9,  // per-episode draws of the degradation (frame lag, failures)
  kVoxelSampling = 10,
  kPolicySampling = 11,
  kTraining = 12,
  kPointNoise = 13,
  kPointDropout = 14,
  kPointOutliers = 15,
  kDepthImageNoise = 16,  // the depth-CNN images' degradation (sensors/depth_image_degradation.h)
  kDepthImageDropout = 17,
  kDepthImageOutliers = 18,
  kHeightMapDropout = 19,  // the height map's degradation (sensors/height_map_degradation.h)
  kHeightMapOutliers = 20,
  kGeneric = 99,
};

// SplitMix64 finalizer: a bijective 64-bit mix with good avalanche, used to combine seed parts.
std::uint64_t mix64(std::uint64_t x);

// The engine of every stream.
using RandomEngine = std::mt19937_64;

// Seed a stream from its coordinates. Different coordinates give unrelated streams.
RandomEngine make_stream(std::uint64_t run_seed, std::uint64_t env_index, std::uint64_t episode,
                         StreamPurpose purpose);

// Uniform in [0, 1) from the top 53 bits of one draw.
double uniform01(RandomEngine& rng);
// Uniform in [lo, hi).
double uniform(RandomEngine& rng, double lo, double hi);
// Uniform integer in [0, n) without modulo bias; n must be > 0.
std::uint64_t uniform_index(RandomEngine& rng, std::uint64_t n);
// Standard normal by the Box-Muller transform (two draws per call; no cached state, so a
// stream's position is always the number of calls made on it).
double standard_normal(RandomEngine& rng);
// Normal with mean and standard deviation sigma.
double normal(RandomEngine& rng, double mean, double sigma);
// True with probability p.
bool bernoulli(RandomEngine& rng, double p);

}  // namespace unipoint
