#pragma once
/// \file Numbers in human-readable messages (validator violations, unassignable details, planner
/// statements). Files that must read back exactly use the writers of `io`, not this.

#include <cstdio>
#include <string>

namespace linecrew::util {

/// `value` with at most `significant_digits` significant digits, as printf's `%g` prints it: no
/// trailing zeros, an exponent for very large or very small magnitudes ("1e+09", "2.5e-05").
inline std::string format_significant(double value, int significant_digits = 6) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

}  // namespace linecrew::util
