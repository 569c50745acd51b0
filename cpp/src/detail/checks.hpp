// Shape and domain checks shared by the library's sources (private header, not installed).
//
// Every public function calls these before it reads any element of its arguments, so a
// wrong shape is an mr::dimension_mismatch and never an out-of-bounds access. Messages
// follow DESIGN.md: "<Function>: <argument> <what is wrong, with shapes>".
#ifndef MODERN_ROBOTICS_DETAIL_CHECKS_HPP
#define MODERN_ROBOTICS_DETAIL_CHECKS_HPP

#include <armadillo>
#include <cmath>
#include <cstdio>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "modern_robotics/errors.hpp"

namespace mr::detail {

/// "RxC" for an Armadillo object.
template <typename M>
std::string shape_of(const M& m) {
  return std::to_string(m.n_rows) + "x" + std::to_string(m.n_cols);
}

/// Throws unless `m` is rows×cols: "RotInv: R must be 3x3 but is 2x2".
inline void require_shape(const char* fn, const char* arg, const arma::mat& m,
                          arma::uword rows, arma::uword cols) {
  if (m.n_rows != rows || m.n_cols != cols) {
    throw dimension_mismatch(std::string(fn) + ": " + arg + " must be " +
                             std::to_string(rows) + "x" + std::to_string(cols) +
                             " but is " + shape_of(m));
  }
}

/// Throws unless `v` has n entries: "VecToso3: omg must have 3 entries but has 2".
inline void require_size(const char* fn, const char* arg, const arma::vec& v,
                         arma::uword n) {
  if (v.n_elem != n) {
    throw dimension_mismatch(std::string(fn) + ": " + arg + " must have " +
                             std::to_string(n) + " entries but has " +
                             std::to_string(v.n_elem));
  }
}

/// Throws unless the screw list has 6 rows: "FKinSpace: Slist must have 6 rows but is 5x3".
inline void require_screw_list(const char* fn, const char* arg, const arma::mat& S) {
  if (S.n_rows != 6) {
    throw dimension_mismatch(std::string(fn) + ": " + arg + " must have 6 rows but is " +
                             shape_of(S));
  }
}

/// Throws unless a joint vector has one entry per joint:
/// "FKinSpace: thetalist has 2 entries but Slist has 3 columns".
inline void require_joint_vector(const char* fn, const char* arg, const arma::vec& v,
                                 const char* list_name, arma::uword n) {
  if (v.n_elem != n) {
    throw dimension_mismatch(std::string(fn) + ": " + arg + " has " +
                             std::to_string(v.n_elem) + " entries but " + list_name +
                             " has " + std::to_string(n) + " columns");
  }
}

/// A scalar as C's %g prints it ("-1", "0.5", "-1e-300", "nan"; SPEC §6 rule 8).
inline std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// Throws mr::invalid_value unless x ≥ 0 (NaN fails): "IKinBody: eomg must be >= 0 but is -1".
inline void require_nonnegative(const char* fn, const char* arg, double x) {
  if (!(x >= 0.0)) {
    throw invalid_value(std::string(fn) + ": " + arg + " must be >= 0 but is " + num(x));
  }
}

inline std::string shape(const arma::mat& m) { return shape_of(m); }

[[noreturn]] inline void fail_dim(const char* fn, const std::string& what) {
  throw dimension_mismatch(std::string(fn) + ": " + what);
}

[[noreturn]] inline void fail_value(const char* fn, const std::string& what) {
  throw invalid_value(std::string(fn) + ": " + what);
}

/// Slist must be 6×n; returns n.
inline arma::uword check_slist(const char* fn, const arma::mat& Slist, const char* name = "Slist") {
  if (Slist.n_rows != 6) {
    fail_dim(fn, std::string(name) + " is " + shape(Slist) + " but must have 6 rows");
  }
  return Slist.n_cols;
}

/// A joint vector must have n entries.
inline void check_joint_vec(const char* fn, const char* name, const arma::vec& v, arma::uword n) {
  if (v.n_elem != n) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(v.n_elem) +
                     " entries but Slist has " + std::to_string(n) + " columns");
  }
}

/// A fixed-length vector (g: 3, Ftip: 6).
inline void check_len(const char* fn, const char* name, const arma::vec& v, arma::uword len) {
  if (v.n_elem != len) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(v.n_elem) +
                     " entries but must have " + std::to_string(len));
  }
}

/// Mlist: n+1 frames, each 4×4.
inline void check_mlist(const char* fn, const std::vector<arma::mat>& Mlist, arma::uword n,
                        const char* name = "Mlist") {
  if (Mlist.size() != n + 1) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(Mlist.size()) +
                     " matrices but Slist has " + std::to_string(n) + " columns (expected " +
                     std::to_string(n + 1) + ")");
  }
  for (std::size_t i = 0; i < Mlist.size(); ++i) {
    if (Mlist[i].n_rows != 4 || Mlist[i].n_cols != 4) {
      fail_dim(fn, std::string(name) + "[" + std::to_string(i) + "] is " + shape(Mlist[i]) +
                       " but must be 4x4");
    }
  }
}

/// Glist: n matrices, each 6×6.
inline void check_glist(const char* fn, const std::vector<arma::mat>& Glist, arma::uword n,
                        const char* name = "Glist") {
  if (Glist.size() != n) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(Glist.size()) +
                     " matrices but Slist has " + std::to_string(n) + " columns");
  }
  for (std::size_t i = 0; i < Glist.size(); ++i) {
    if (Glist[i].n_rows != 6 || Glist[i].n_cols != 6) {
      fail_dim(fn, std::string(name) + "[" + std::to_string(i) + "] is " + shape(Glist[i]) +
                       " but must be 6x6");
    }
  }
}

/// An N×cols trajectory matrix (all of them share N = rows).
inline void check_traj(const char* fn, const char* name, const arma::mat& m, arma::uword rows,
                       arma::uword cols, const char* what_cols, const char* rows_from) {
  if (m.n_rows != rows || m.n_cols != cols) {
    fail_dim(fn, std::string(name) + " is " + shape(m) + " but must be " +
                     std::to_string(rows) + "x" + std::to_string(cols) + " (" + rows_from +
                     " rows, " + what_cols + ")");
  }
}

/// dt > 0 (NaN rejected).
inline void check_dt(const char* fn, double dt) {
  if (!(dt > 0.0)) fail_value(fn, "dt must be > 0 (got " + num(dt) + ")");
}

/// The largest intRes accepted (SPEC §6 rule 7: the work of one call is bounded).
constexpr int kMaxIntRes = 1000000;

/// 1 <= intRes <= kMaxIntRes, reported as passed.
inline void check_intres(const char* fn, int intRes) {
  if (intRes < 1 || intRes > kMaxIntRes) {
    fail_value(fn, "intRes must be >= 1 and <= " + std::to_string(kMaxIntRes) + " (got " +
                       std::to_string(intRes) + ")");
  }
}


/// The largest output one call allocates, in bytes (64 GiB): a larger one is
/// mr::invalid_value before any allocation is tried, so the answer does not depend on the
/// machine's memory or on how its allocator fails.
constexpr double kMaxOutputBytes = 68719476736.0;

/// Runs `make` (which allocates an output of about `bytes` bytes) and turns an output too
/// large to allocate into mr::invalid_value (SPEC §6 rule 7: never std::bad_alloc).
[[noreturn]] inline void fail_too_large(const char* fn, const char* what, double bytes) {
  throw invalid_value(std::string(fn) + ": " + what + " (" + num(bytes) +
                      " bytes) is too large to allocate");
}
template <class Make>
auto allocate_output(const char* fn, const char* what, double bytes, Make make)
    -> decltype(make()) {
  if (!(bytes <= kMaxOutputBytes)) fail_too_large(fn, what, bytes);
  try {
    return make();
  } catch (const std::bad_alloc&) {
    fail_too_large(fn, what, bytes);
  } catch (const std::length_error&) {
    fail_too_large(fn, what, bytes);
  }
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_CHECKS_HPP
