/// \file check.hpp
/// \brief The conformance runner's backend-independent part: outputs in a neutral form,
/// the pass rule `|a - e| <= abs + rel*|e|` (DESIGN.md "Fixtures"), the comparison of an
/// output with its expected JSON value, and the per-case record of failures.
///
/// Mirrors conformance/rust/src/check.rs so both runners judge a fixture identically
/// (see conformance/RUNNERS.md).
#ifndef MR_CONFORMANCE_CHECK_HPP
#define MR_CONFORMANCE_CHECK_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mrconf {

using json = nlohmann::json;

/// The flags a case may carry (docs/SPEC.md §4); any other flag fails the run.
inline constexpr std::array<const char*, 14> kFlags = {
    "docstring",  "random",   "edge",       "robot",       "reference_defect", "error",
    "near_pi",    "exact_pi", "tiny_angle", "zero_vector", "singular",         "unreachable",
    "beyond_reference", "non_finite"};

/// The error categories an `expected_error` may name.
inline constexpr std::array<const char*, 3> kCategories = {"dimension_mismatch",
                                                           "invalid_argument", "singular"};

/// Relative errors are collected only where |expected| >= kRelFloor.
inline constexpr double kRelFloor = 1e-3;

/// At most this many element failures of one case are recorded and printed.
inline constexpr std::size_t kMaxElementFailures = 10;

/// True if `s` is one of `list`.
template <std::size_t N>
bool one_of(const std::string& s, const std::array<const char*, N>& list) {
  return std::any_of(list.begin(), list.end(), [&](const char* x) { return s == x; });
}

/// Reads a JSON number; the strings "NaN", "Infinity", "-Infinity" (also inf/nan, any case)
/// stand for the non-finite values JSON cannot spell.
inline std::optional<double> number(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (s == "nan" || s == "+nan" || s == "-nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "infinity" || s == "+infinity" || s == "inf" || s == "+inf")
      return std::numeric_limits<double>::infinity();
    if (s == "-infinity" || s == "-inf") return -std::numeric_limits<double>::infinity();
  }
  return std::nullopt;
}

/// A short description of a JSON value's shape ("2x2", "list of 4", "number").
inline std::string shape_of(const json& v) {
  if (v.is_array()) {
    if (!v.empty() && v[0].is_array())
      return std::to_string(v.size()) + "x" + std::to_string(v[0].size());
    return "list of " + std::to_string(v.size());
  }
  if (v.is_number()) return "number";
  if (v.is_boolean()) return "boolean";
  if (v.is_string()) return "string";
  if (v.is_null()) return "null";
  return "object";
}

/// JSON for a number that may be non-finite (written as a string).
inline json num_json(double x) {
  if (std::isfinite(x)) return x;
  if (std::isnan(x)) return "NaN";
  return x > 0 ? "Infinity" : "-Infinity";
}

/// Shortest text that reads back as the same double, exponent without padding ("1e-6").
inline std::string fmt(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "Infinity" : "-Infinity";
  std::string s;
  for (int prec = 1; prec <= 17; ++prec) {
    std::ostringstream o;
    o.precision(prec);
    o << x;
    s = o.str();
    if (std::stod(s) == x) break;
  }
  const auto e = s.find('e');
  if (e != std::string::npos) {
    std::string mant = s.substr(0, e), ex = s.substr(e + 1);
    const char sign = ex[0];
    ex = ex.substr(1);
    while (ex.size() > 1 && ex[0] == '0') ex.erase(0, 1);
    s = mant + "e" + (sign == '-' ? "-" : "") + ex;
  }
  return s;
}

/// A tolerance |a - e| <= abs + rel*|e|.
struct Tol {
  double abs = 1e-6;  ///< absolute part
  double rel = 1e-6;  ///< relative part

  /// The pass rule for one element; NaN expected is matched only by NaN, an infinite
  /// expected value only by the same infinity.
  bool passes(double a, double e) const {
    if (std::isnan(e)) return std::isnan(a);
    if (std::isinf(e)) return a == e;
    return std::fabs(a - e) <= abs + rel * std::fabs(e);
  }

  /// Reads {"abs": ..., "rel": ...}; a missing part keeps `base`'s value. Returns an error
  /// message instead when the object is malformed.
  static std::pair<Tol, std::string> parse(const json& v, Tol base) {
    if (!v.is_object()) return {base, "tolerance is not an object"};
    Tol t = base;
    for (const char* k : {"abs", "rel"}) {
      if (!v.contains(k)) continue;
      const json& x = v.at(k);
      if (!x.is_number() || x.get<double>() < 0)
        return {base, std::string("tolerance.") + k + " is not a non-negative number"};
      (std::string(k) == "abs" ? t.abs : t.rel) = x.get<double>();
    }
    return {t, ""};
  }
};

/// One output of a library call in a neutral form.
struct Out {
  /// What the output is.
  enum class Kind { Scalar, Bool, Vector, Matrix, Frames } kind = Kind::Scalar;
  double scalar = 0;           ///< Kind::Scalar
  bool boolean = false;        ///< Kind::Bool
  std::size_t rows = 0;        ///< Kind::Matrix rows
  std::size_t cols = 0;        ///< Kind::Matrix columns
  std::vector<double> data;    ///< Kind::Vector elements; Kind::Matrix elements row by row
  std::vector<Out> frames;     ///< Kind::Frames: the matrices

  /// A number.
  static Out of_scalar(double x) {
    Out o;
    o.kind = Kind::Scalar;
    o.scalar = x;
    return o;
  }
  /// A boolean.
  static Out of_bool(bool b) {
    Out o;
    o.kind = Kind::Bool;
    o.boolean = b;
    return o;
  }
  /// A vector.
  static Out of_vector(std::vector<double> v) {
    Out o;
    o.kind = Kind::Vector;
    o.data = std::move(v);
    return o;
  }
  /// A matrix given row by row.
  static Out of_matrix(std::size_t rows, std::size_t cols, std::vector<double> row_major) {
    Out o;
    o.kind = Kind::Matrix;
    o.rows = rows;
    o.cols = cols;
    o.data = std::move(row_major);
    return o;
  }
  /// A list of matrices.
  static Out of_frames(std::vector<Out> list) {
    Out o;
    o.kind = Kind::Frames;
    o.frames = std::move(list);
    return o;
  }
};

/// One failing check.
struct Failure {
  std::string kind;    ///< value, shape, error, flag, fixture, exception
  std::string output;  ///< output name ("" when not about one output)
  std::vector<std::size_t> index;  ///< [] scalar, [i] vector, [r, c] matrix, [k, r, c] frames
  json actual;         ///< actual value or null
  json expected;       ///< expected value or null
  std::string message; ///< explanation
};

/// What one case's comparison found.
class CaseCheck {
 public:
  std::vector<Failure> failures;  ///< recorded failures (element failures capped)
  std::size_t suppressed = 0;     ///< element failures beyond the cap
  double max_abs = 0;             ///< largest |a - e| over finite compared elements
  double max_rel = 0;             ///< largest |a - e|/|e| where |e| >= kRelFloor

  /// Records a failure that is not about one element.
  void fail(const std::string& kind, const std::string& output, const std::string& message) {
    failures.push_back({kind, output, {}, nullptr, nullptr, message});
  }

  /// True when nothing failed.
  bool passed() const { return failures.empty() && suppressed == 0; }

  /// Compares one output with its expected JSON value.
  void compare(const std::string& output, const Out& actual, const json& expected, Tol tol) {
    compare_at(output, {}, actual, expected, tol);
  }

 private:
  std::size_t element_failures_ = 0;

  static bool all_numbers(const json& list, std::size_t n) {
    if (!list.is_array() || list.size() != n) return false;
    return std::all_of(list.begin(), list.end(),
                       [](const json& x) { return !x.is_array() && number(x).has_value(); });
  }

  void element(const std::string& output, const std::vector<std::size_t>& index, double a,
               double e, Tol tol) {
    const double diff = std::fabs(a - e);
    if (std::isfinite(diff)) {
      max_abs = std::max(max_abs, diff);
      if (std::fabs(e) >= kRelFloor) max_rel = std::max(max_rel, diff / std::fabs(e));
    }
    if (tol.passes(a, e)) return;
    if (++element_failures_ > kMaxElementFailures) {
      ++suppressed;
      return;
    }
    std::ostringstream m;
    m << "|diff| = " << fmt(diff) << " > " << fmt(tol.abs + tol.rel * std::fabs(e)) << " (abs "
      << fmt(tol.abs) << " + rel " << fmt(tol.rel) << " * |expected|)";
    failures.push_back({"value", output, index, num_json(a), num_json(e), m.str()});
  }

  void shape(const std::string& output, const std::vector<std::size_t>& index,
             const std::string& actual, const json& expected) {
    failures.push_back({"shape", output, index, actual, shape_of(expected),
                        "shape mismatch: actual " + actual + ", expected " + shape_of(expected)});
  }

  void compare_at(const std::string& output, const std::vector<std::size_t>& at,
                  const Out& actual, const json& expected, Tol tol) {
    switch (actual.kind) {
      case Out::Kind::Bool:
        if (!expected.is_boolean()) return shape(output, at, "boolean", expected);
        if (expected.get<bool>() != actual.boolean)
          failures.push_back(
              {"value", output, at, actual.boolean, expected.get<bool>(), "booleans differ"});
        return;
      case Out::Kind::Scalar: {
        const auto e = expected.is_array() ? std::nullopt : number(expected);
        if (!e) return shape(output, at, "number", expected);
        return element(output, at, actual.scalar, *e, tol);
      }
      case Out::Kind::Vector: {
        if (!all_numbers(expected, actual.data.size()))
          return shape(output, at, "list of " + std::to_string(actual.data.size()), expected);
        for (std::size_t i = 0; i < actual.data.size(); ++i) {
          auto idx = at;
          idx.push_back(i);
          element(output, idx, actual.data[i], *number(expected[i]), tol);
        }
        return;
      }
      case Out::Kind::Matrix: {
        const std::string shp = std::to_string(actual.rows) + "x" + std::to_string(actual.cols);
        // An N×n matrix with N = 0 is written [] (docs/SPEC.md §4).
        bool ok = expected.is_array() && expected.size() == actual.rows;
        for (std::size_t i = 0; ok && i < actual.rows; ++i)
          ok = all_numbers(expected[i], actual.cols);
        if (!ok) return shape(output, at, shp, expected);
        for (std::size_t i = 0; i < actual.rows; ++i)
          for (std::size_t j = 0; j < actual.cols; ++j) {
            auto idx = at;
            idx.push_back(i);
            idx.push_back(j);
            element(output, idx, actual.data[i * actual.cols + j], *number(expected[i][j]), tol);
          }
        return;
      }
      case Out::Kind::Frames: {
        if (!expected.is_array() || expected.size() != actual.frames.size())
          return shape(output, at,
                       "list of " + std::to_string(actual.frames.size()) + " matrices", expected);
        for (std::size_t k = 0; k < actual.frames.size(); ++k) {
          auto idx = at;
          idx.push_back(k);
          compare_at(output, idx, actual.frames[k], expected[k], tol);
        }
        return;
      }
    }
  }
};

/// Per-function statistics.
struct Stats {
  std::size_t cases = 0;   ///< cases run
  std::size_t passed = 0;  ///< cases passed
  std::size_t failed = 0;  ///< cases failed
  double max_abs_err = 0;  ///< largest absolute error
  double max_rel_err = 0;  ///< largest relative error (|e| >= kRelFloor)
};

}  // namespace mrconf

#endif  // MR_CONFORMANCE_CHECK_HPP
