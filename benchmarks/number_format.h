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

// A p-value: four decimals down to 1e-4 ("0.0391"), below that two significant digits in
// exponent form ("3.7e-09"), so a very small p does not print as 0.
inline std::string format_p_value(double p) {
  if (p >= 1e-4) return format_fixed(p, 4);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.1e", p);
  return buf;
}

// A fraction as a percentage with one decimal: 0.1234 -> "12.3".
inline std::string format_pct(double fraction) { return format_fixed(100.0 * fraction, 1); }

}  // namespace unipoint
