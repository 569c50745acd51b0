// How the C++ API prints a number in a message, written once for both backends (the C++
// library's sources and the Rust backend's bodies include it; the crate's counterparts:
// modern_robotics::fmt_g for C's %g, and Rust's `{:e}`), so that both backends and both URDF
// importers word a message alike. Neither depends on the process's locale. Private to the
// library: not part of the API.
#ifndef MODERN_ROBOTICS_DETAIL_FORMAT_HPP
#define MODERN_ROBOTICS_DETAIL_FORMAT_HPP

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <ios>
#include <locale>
#include <sstream>
#include <string>

namespace mr::detail {

/// `x` in the C locale with the stream `flags` and `precision`.
inline std::string classic(double x, std::ios_base::fmtflags flags, int precision) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o.flags(flags);
  o.precision(precision);
  o << x;
  return o.str();
}

/// C's `printf("%g", x)` in the C locale: 6 significant digits, trailing zeros dropped, the
/// exponent form (`1e-300`, `1e+06`) below 1e-4 and from 1e6; "nan" (whatever its sign
/// bit), "inf", "-inf" (docs/SPEC.md §6 rule 8; the crate's fmt_g).
inline std::string fmt_g(double x) {
  if (std::isnan(x)) return "nan";
  return classic(x, std::ios_base::fmtflags{}, 6);
}

/// A finite double as Rust's `{:e}` prints it: the shortest digits that read back the same,
/// in scientific notation with a bare exponent (`-3.53e-8`, `1e0`, `0e0`).
inline std::string fmt_e(double x) {
  if (!std::isfinite(x)) return fmt_g(x);
  std::string s;
  for (int digits = 0; digits <= 17; ++digits) {
    s = classic(x, std::ios_base::scientific, digits);
    double back = 0.0;
    std::from_chars(s.data(), s.data() + s.size(), back);
    if (back == x) break;
  }
  const std::size_t e = s.find('e');
  std::string mant = s.substr(0, e);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + "e" + std::to_string(std::atoi(s.c_str() + e + 1));
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_FORMAT_HPP
