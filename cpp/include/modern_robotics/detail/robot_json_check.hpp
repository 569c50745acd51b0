// The checks RobotToJSON makes before it writes a robot (private to the library: included
// by both backends' bodies, the C++ library's robot.cpp and the Rust backend's
// rust/robot.hxx, so that the two throw the same exceptions with the same messages): the
// shapes of every field, then the numbers and strings JSON cannot hold.
#ifndef MODERN_ROBOTICS_DETAIL_ROBOT_JSON_CHECK_HPP
#define MODERN_ROBOTICS_DETAIL_ROBOT_JSON_CHECK_HPP

#include <armadillo>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "modern_robotics/detail/utf8.hpp"
#include "modern_robotics/errors.hpp"
#include "modern_robotics/robot.hpp"

namespace mr::detail {

/// Throws mr::dimension_mismatch (a field of the wrong shape or count, in the order of the
/// fields) or mr::invalid_value (a non-finite number, a limit neither finite nor the "no
/// limit" infinity, a string that is not UTF-8), each message starting "RobotToJSON: ".
inline void robot_json_check(const Robot& r) {
  const char* F = "RobotToJSON";
  const std::size_t n = r.joints.size();
  auto dim = [&](const std::string& what) { throw dimension_mismatch(std::string(F) + ": " + what); };
  auto shape = [](const arma::mat& m) {
    return std::to_string(m.n_rows) + "x" + std::to_string(m.n_cols);
  };
  const std::string ns = std::to_string(n);
  if (r.types.size() != n)
    dim("types has " + std::to_string(r.types.size()) + " entries but joints has " + ns);
  if (r.M.n_rows != 4 || r.M.n_cols != 4) dim("M is " + shape(r.M) + " but must be 4x4");
  if (r.Slist.n_rows != 6 || r.Slist.n_cols != n)
    dim("Slist is " + shape(r.Slist) + " but must be 6x" + ns);
  if (r.Blist.n_rows != 6 || r.Blist.n_cols != n)
    dim("Blist is " + shape(r.Blist) + " but must be 6x" + ns);
  if (r.Mlist.size() != n + 1)
    dim("Mlist has " + std::to_string(r.Mlist.size()) + " frames but must have " +
        std::to_string(n + 1));
  for (std::size_t k = 0; k < r.Mlist.size(); ++k)
    if (r.Mlist[k].n_rows != 4 || r.Mlist[k].n_cols != 4)
      dim("Mlist[" + std::to_string(k) + "] is " + shape(r.Mlist[k]) + " but must be 4x4");
  if (r.Glist.size() != n)
    dim("Glist has " + std::to_string(r.Glist.size()) + " matrices but must have " + ns);
  for (std::size_t k = 0; k < r.Glist.size(); ++k)
    if (r.Glist[k].n_rows != 6 || r.Glist[k].n_cols != 6)
      dim("Glist[" + std::to_string(k) + "] is " + shape(r.Glist[k]) + " but must be 6x6");
  if (r.g.n_elem != 3) dim("g has " + std::to_string(r.g.n_elem) + " entries but must have 3");
  const std::pair<const char*, const arma::vec*> limits[] = {
      {"lower", &r.lower}, {"upper", &r.upper}, {"velocity", &r.velocity}, {"effort", &r.effort}};
  for (const auto& [key, v] : limits)
    if (v->n_elem != n)
      dim(std::string(key) + " has " + std::to_string(v->n_elem) + " entries but joints has " +
          ns);
  auto finite = [&](const arma::mat& m, const std::string& what) {
    for (arma::uword i = 0; i < m.n_rows; ++i)
      for (arma::uword j = 0; j < m.n_cols; ++j)
        if (!std::isfinite(m(i, j)))
          throw invalid_value(std::string(F) + ": " + what + "[" + std::to_string(i) + "][" +
                              std::to_string(j) + "] is not finite");
  };
  finite(r.M, "M");
  finite(r.Slist, "Slist");
  finite(r.Blist, "Blist");
  for (std::size_t k = 0; k < r.Mlist.size(); ++k)
    finite(r.Mlist[k], "Mlist[" + std::to_string(k) + "]");
  for (std::size_t k = 0; k < r.Glist.size(); ++k)
    finite(r.Glist[k], "Glist[" + std::to_string(k) + "]");
  for (arma::uword k = 0; k < 3; ++k)
    if (!std::isfinite(r.g(k)))
      throw invalid_value(std::string(F) + ": g[" + std::to_string(k) + "] is not finite");
  for (const auto& [key, v] : limits) {
    const double none = std::string(key) == "lower" ? -arma::datum::inf : arma::datum::inf;
    for (arma::uword k = 0; k < n; ++k)
      if (!std::isfinite((*v)(k)) && (*v)(k) != none)
        throw invalid_value(std::string(F) + ": " + key + "[" + std::to_string(k) +
                            "] is neither finite nor " + (none < 0 ? "-inf" : "inf") +
                            " (no limit)");
  }
  auto utf8 = [&](const std::string& s, const std::string& what) {
    if (!utf8_error(s).empty()) throw invalid_value(std::string(F) + ": " + what + " is not valid UTF-8");
  };
  utf8(r.name, "name");
  utf8(r.base, "base");
  utf8(r.tip, "tip");
  for (std::size_t k = 0; k < n; ++k) utf8(r.joints[k], "joints[" + std::to_string(k) + "]");
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_ROBOT_JSON_CHECK_HPP
