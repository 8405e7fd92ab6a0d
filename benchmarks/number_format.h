#pragma once
// The fixed number formats of every table and report: the same value prints the same bytes.

#include <cstdio>
#include <string>

namespace unipoint {

// A fixed-point number with `digits` decimals ("%.*f").
inline std::string format_fixed(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// A fraction as a percentage with one decimal: 0.1234 -> "12.3".
inline std::string format_pct(double fraction) { return format_fixed(100.0 * fraction, 1); }

}  // namespace unipoint
