#pragma once
// Fast exact Gaussian draws for the sensor noise (tens of thousands per control step): Marsaglia
// and Tsang's ziggurat with 128 layers (J. Stat. Softw. 5(8), 2000), with the layer index and the
// position in it taken from separate bits of one 64-bit draw (Doornik's fix of the original's
// correlation). About 99% of draws cost one integer draw, a compare and a multiply; the rest take
// the wedge or tail test (std::exp / std::log). The Box-Muller draw of core/random_stream.h needs a
// logarithm, a square root and a cosine every time, and the sensors spent about a quarter of their
// time in it (results/perf/sensors.md).
//
// `bits` is anything that returns uniform 64-bit words: a RandomEngine, or KeyedBits below for
// counter-based draws. Every operation is IEEE double arithmetic on fixed tables, so the same
// seed gives the same numbers with any standard library that rounds exp and log the same way.

#include <cmath>
#include <cstdint>

#include "core/random_stream.h"

namespace unipoint {

struct ZigguratTables {
  std::uint32_t k[128];
  double w[128];
  double f[128];
};

inline const ZigguratTables& ziggurat_tables() {
  static const ZigguratTables tables = [] {
    ZigguratTables z{};
    const double m1 = 2147483648.0;  // 2^31
    const double vn = 9.91256303526217e-3;
    double dn = 3.442619855899, tn = dn;
    const double q = vn / std::exp(-0.5 * dn * dn);
    z.k[0] = static_cast<std::uint32_t>((dn / q) * m1);
    z.k[1] = 0;
    z.w[0] = q / m1;
    z.w[127] = dn / m1;
    z.f[0] = 1.0;
    z.f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      z.k[i + 1] = static_cast<std::uint32_t>((dn / tn) * m1);
      tn = dn;
      z.f[i] = std::exp(-0.5 * dn * dn);
      z.w[i] = dn / m1;
    }
    return z;
  }();
  return tables;
}

// A standard normal from the ziggurat.
template <class Bits>
double ziggurat_normal(Bits& bits) {
  const ZigguratTables& z = ziggurat_tables();
  constexpr double r = 3.442619855899;  // start of the tail
  const auto uniform = [&bits] { return static_cast<double>(bits() >> 11) * 0x1.0p-53; };  // [0, 1)
  for (;;) {
    const std::uint64_t u = bits();
    const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
    const std::size_t iz = static_cast<std::size_t>(u & 127u);
    const auto magnitude = static_cast<std::uint32_t>(hz < 0 ? -static_cast<std::int64_t>(hz) : hz);
    const double x = hz * z.w[iz];
    if (magnitude < z.k[iz]) return x;  // inside the layer's rectangle
    if (iz == 0) {
      // beyond r: Marsaglia's tail method
      double xt, y;
      do {
        xt = -std::log(1.0 - uniform()) / r;
        y = -std::log(1.0 - uniform());
      } while (y + y < xt * xt);
      return hz > 0 ? r + xt : -r - xt;
    }
    // the wedge between the rectangle and the density
    if (z.f[iz] + uniform() * (z.f[iz - 1] - z.f[iz]) < std::exp(-0.5 * x * x)) return x;
  }
}

inline double fast_standard_normal(RandomEngine& rng) { return ziggurat_normal(rng); }

// Counter-based 64-bit words: word n of key k is mix64 of (k + n), a pure function of (k, n), so
// draws from it do not depend on any other draw (engine/sensor_rig.cc keys the LiDAR's range noise
// per ray this way).
struct KeyedBits {
  std::uint64_t key;
  std::uint64_t n = 0;
  std::uint64_t operator()() { return mix64(key + 0x9e3779b97f4a7c15ULL * ++n); }
};

// A standard normal that is a pure function of `key`.
inline double keyed_standard_normal(std::uint64_t key) {
  KeyedBits bits{key};
  return ziggurat_normal(bits);
}

// The key of one draw: a base key (drawn once per episode from a seeded stream) and two indices.
inline std::uint64_t draw_key(std::uint64_t base, std::uint64_t a, std::uint64_t b) {
  return mix64(base ^ mix64(a ^ mix64(b)));
}

}  // namespace unipoint
