/// \file inputs.hpp
/// \brief The C++ runner's input conversion: a case's `input` object read by the
/// reference's parameter names into Armadillo types (row-major nested lists → column-major
/// arma::mat, flat lists → arma::vec, arrays of matrices → std::vector<arma::mat>, numbers,
/// ints). Mirrors conformance/rust/src/value.rs; see conformance/RUNNERS.md.
#ifndef MR_CONFORMANCE_INPUTS_HPP
#define MR_CONFORMANCE_INPUTS_HPP

#include <armadillo>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "check.hpp"

namespace mrconf {

/// The input conversion (or the library) rejected the case with a shared category.
struct CategoryError {
  std::string category;  ///< dimension_mismatch, invalid_argument or singular
  std::string message;   ///< what is wrong
};

/// The fixture itself is unusable (missing input, a string where a number belongs).
struct FixtureError {
  std::string message;  ///< what is wrong with the fixture
};

/// Throws a dimension_mismatch CategoryError (a shape the conversion cannot represent).
[[noreturn]] inline void dim(const std::string& message) {
  throw CategoryError{"dimension_mismatch", message};
}

/// The inputs of one case, read by the reference's parameter names.
class Inputs {
 public:
  /// Wraps a case's `input` object (kept by reference).
  explicit Inputs(const json& map) : map_(map) {}

  /// The input called `name`; a FixtureError if it is missing.
  const json& get(const std::string& name) const {
    auto it = map_.find(name);
    if (it == map_.end()) throw FixtureError{"input '" + name + "' is missing"};
    return *it;
  }

  /// Whether the case has an input called `name` (for optional inputs).
  bool has(const std::string& name) const { return map_.find(name) != map_.end(); }

  /// One number (NaN/Infinity strings allowed); a list in its place is a dimension mismatch.
  static double leaf(const std::string& name, const json& v) {
    if (v.is_array()) dim("input " + name + ": a list where a number belongs");
    auto x = mrconf::number(v);
    if (!x) throw FixtureError{"input " + name + ": " + mrconf::shape_of(v) + " is not a number"};
    return *x;
  }

  /// A scalar (Tf, dt, eomg, Kp, ...).
  double num(const std::string& name) const { return leaf(name, get(name)); }

  /// An int (N, method, intRes): a fractional or out-of-range value is outside every
  /// function's domain, so it counts as invalid_argument.
  int integer(const std::string& name) const {
    const double x = num(name);
    if (!std::isfinite(x) || std::floor(x) != x || x < -2147483648.0 || x > 2147483647.0)
      throw CategoryError{"invalid_argument",
                          "input " + name + " = " + mrconf::fmt(x) + " is not an int"};
    return static_cast<int>(x);
  }

  /// A flat list of numbers as a vector.
  static arma::vec flat(const std::string& name, const json& v) {
    if (v.is_number() || v.is_string()) dim("input " + name + ": a number where a list belongs");
    if (!v.is_array())
      throw FixtureError{"input " + name + ": " + mrconf::shape_of(v) + " is not a list"};
    arma::vec out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out(i) = leaf(name, v[i]);
    return out;
  }

  /// A vector of any length.
  arma::vec vec(const std::string& name) const { return flat(name, get(name)); }

  /// A row-major nested list as a matrix; [] is 0 x empty_cols.
  static arma::mat nested(const std::string& name, const json& v, std::size_t empty_cols) {
    if (v.is_number() || v.is_string()) dim("input " + name + ": a number where a matrix belongs");
    if (!v.is_array())
      throw FixtureError{"input " + name + ": " + mrconf::shape_of(v) + " is not a matrix"};
    if (v.empty()) return arma::mat(0, empty_cols);
    std::size_t cols = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_array()) dim("input " + name + ": row " + std::to_string(i) + " is not a list");
      if (i == 0) cols = v[0].size();
      if (v[i].size() != cols)
        dim("input " + name + ": ragged matrix (row 0 has " + std::to_string(cols) +
            " entries, row " + std::to_string(i) + " has " + std::to_string(v[i].size()) + ")");
    }
    arma::mat m(v.size(), cols);
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = 0; j < cols; ++j) m(i, j) = leaf(name, v[i][j]);
    return m;
  }

  /// A matrix of any shape (the library checks shapes, also for fixed-size functions).
  arma::mat mat(const std::string& name, std::size_t empty_cols = 0) const {
    return nested(name, get(name), empty_cols);
  }

  /// A list of matrices (Mlist, Glist, Mtildelist, Gtildelist), each of any shape.
  std::vector<arma::mat> mats(const std::string& name) const {
    const json& v = get(name);
    if (v.is_number() || v.is_string())
      dim("input " + name + ": a number where a list of matrices belongs");
    if (!v.is_array())
      throw FixtureError{"input " + name + ": " + mrconf::shape_of(v) +
                         " is not a list of matrices"};
    std::vector<arma::mat> out;
    out.reserve(v.size());
    for (std::size_t k = 0; k < v.size(); ++k)
      out.push_back(nested(name + "[" + std::to_string(k) + "]", v[k], 0));
    return out;
  }

 private:
  const json& map_;
};

}  // namespace mrconf

#endif  // MR_CONFORMANCE_INPUTS_HPP
