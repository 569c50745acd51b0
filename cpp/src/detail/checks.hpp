// Shape and domain checks shared by the library's sources (private header, not installed).
//
// Every public function calls these before it reads any element of its arguments, so a
// wrong shape is an mr::dimension_mismatch and never an out-of-bounds access. Messages
// follow DESIGN.md: "<Function>: <argument> <what is wrong, with shapes>".
#ifndef MODERN_ROBOTICS_DETAIL_CHECKS_HPP
#define MODERN_ROBOTICS_DETAIL_CHECKS_HPP

#include "detail/format.hpp"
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
inline std::string shape(const arma::mat& m) { return shape_of(m); }

/// A scalar as C's %g prints it ("-1", "0.5", "-1e-300", "nan"; SPEC §6 rule 8), as the
/// crate's fmt_g does.
inline std::string num(double x) { return fmt_g(x); }

[[noreturn]] inline void fail_dim(const char* fn, const std::string& what) {
  throw dimension_mismatch(std::string(fn) + ": " + what);
}

[[noreturn]] inline void fail_value(const char* fn, const std::string& what) {
  throw invalid_value(std::string(fn) + ": " + what);
}

// The checks below are the C++ side of the crate's rust/src/checks.rs and word their
// messages exactly as it does: what the argument is, then what it must be
// ("<Function>: <argument> has/is <what it is> but <what it must be>").

/// `m` must be rows×cols: "RotInv: R is 2x2 but must be 3x3".
inline void check_shape(const char* fn, const char* arg, const arma::mat& m, arma::uword rows,
                        arma::uword cols) {
  if (m.n_rows != rows || m.n_cols != cols) {
    fail_dim(fn, std::string(arg) + " is " + shape_of(m) + " but must be " +
                     std::to_string(rows) + "x" + std::to_string(cols));
  }
}

/// A fixed-length vector (omg: 3, Ftip: 6) must have `len` entries:
/// "VecToso3: omg has 2 entries but must have 3".
inline void check_len(const char* fn, const char* arg, const arma::vec& v, arma::uword len) {
  if (v.n_elem != len) {
    fail_dim(fn, std::string(arg) + " has " + std::to_string(v.n_elem) +
                     " entries but must have " + std::to_string(len));
  }
}

/// A screw list must have 6 rows; returns n = its columns (n = 0 is allowed):
/// "FKinSpace: Slist has 5 rows but must have 6 (one screw axis per column), it is 5x3".
inline arma::uword check_screw_list(const char* fn, const char* name, const arma::mat& S) {
  if (S.n_rows != 6) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(S.n_rows) +
                     " rows but must have 6 (one screw axis per column), it is " + shape_of(S));
  }
  return S.n_cols;
}

/// A count `len` of `name` must be n, the number of `unit` of `other`:
/// "FKinSpace: thetalist has 2 entries but Slist has 3 columns".
inline void check_count(const char* fn, const char* name, arma::uword len, arma::uword n,
                        const char* other, const char* unit) {
  if (len != n) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(len) + " entries but " + other +
                     " has " + std::to_string(n) + " " + unit);
  }
}

/// A joint vector must have one entry per column of the screw list `list`.
inline void check_joint_vec(const char* fn, const char* name, const arma::vec& v, arma::uword n,
                            const char* list = "Slist") {
  check_count(fn, name, v.n_elem, n, list, "columns");
}

/// Mlist: n+1 frames, each 4×4:
/// "MassMatrix: Mlist has 3 frames but Slist has 3 columns (expected 4 frames)".
inline void check_mlist(const char* fn, const std::vector<arma::mat>& Mlist, arma::uword n,
                        const char* name = "Mlist") {
  if (Mlist.size() != n + 1) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(Mlist.size()) +
                     " frames but Slist has " + std::to_string(n) + " columns (expected " +
                     std::to_string(n + 1) + " frames)");
  }
  for (std::size_t i = 0; i < Mlist.size(); ++i) {
    const std::string arg = std::string(name) + "[" + std::to_string(i) + "]";
    check_shape(fn, arg.c_str(), Mlist[i], 4, 4);
  }
}

/// Glist: n matrices, each 6×6:
/// "MassMatrix: Glist has 2 inertia matrices but Slist has 3 columns (expected 3)".
inline void check_glist(const char* fn, const std::vector<arma::mat>& Glist, arma::uword n,
                        const char* name = "Glist") {
  if (Glist.size() != n) {
    fail_dim(fn, std::string(name) + " has " + std::to_string(Glist.size()) +
                     " inertia matrices but Slist has " + std::to_string(n) +
                     " columns (expected " + std::to_string(n) + ")");
  }
  for (std::size_t i = 0; i < Glist.size(); ++i) {
    const std::string arg = std::string(name) + "[" + std::to_string(i) + "]";
    check_shape(fn, arg.c_str(), Glist[i], 6, 6);
  }
}

/// The first N×n trajectory matrix of a call, whose rows fix N; returns N:
/// "InverseDynamicsTrajectory: thetamat is 4×2 but Slist has 3 columns (expected N×3)".
inline arma::uword check_first_traj(const char* fn, const char* name, const arma::mat& m,
                                    arma::uword n) {
  if (m.n_cols != n) {
    fail_dim(fn, std::string(name) + " is " + std::to_string(m.n_rows) + "×" +
                     std::to_string(m.n_cols) + " but Slist has " + std::to_string(n) +
                     " columns (expected N×" + std::to_string(n) + ")");
  }
  return m.n_rows;
}

/// Another trajectory matrix, which must be rows×cols, rows = N from the first one `first`
/// (with n columns):
/// "InverseDynamicsTrajectory: Ftipmat is 3×6 but thetamat is 4×3 (expected 4×6)".
inline void check_traj(const char* fn, const char* name, const arma::mat& m, arma::uword rows,
                       arma::uword cols, const char* first, arma::uword n) {
  if (m.n_rows != rows || m.n_cols != cols) {
    fail_dim(fn, std::string(name) + " is " + std::to_string(m.n_rows) + "×" +
                     std::to_string(m.n_cols) + " but " + first + " is " +
                     std::to_string(rows) + "×" + std::to_string(n) + " (expected " +
                     std::to_string(rows) + "×" + std::to_string(cols) + ")");
  }
}

/// x ≥ 0 (NaN fails): "IKinBody: eomg must be >= 0, got eomg = -1".
inline void check_nonnegative(const char* fn, const char* arg, double x) {
  if (!(x >= 0.0)) {
    fail_value(fn, std::string(arg) + " must be >= 0, got " + arg + " = " + num(x));
  }
}

/// x > 0 (NaN fails): "EulerStep: dt must be > 0, got dt = 0".
inline void check_positive(const char* fn, const char* arg, double x) {
  if (!(x > 0.0)) {
    fail_value(fn, std::string(arg) + " must be > 0, got " + arg + " = " + num(x));
  }
}

/// dt > 0 (NaN rejected).
inline void check_dt(const char* fn, double dt) { check_positive(fn, "dt", dt); }

/// The largest intRes accepted (SPEC §6 rule 7: the work of one call is bounded).
constexpr int kMaxIntRes = 1000000;

/// 1 <= intRes <= kMaxIntRes, reported as passed:
/// "SimulateControl: intRes must be in [1, 1000000], got intRes = -5".
inline void check_intres(const char* fn, int intRes) {
  if (intRes < 1 || intRes > kMaxIntRes) {
    fail_value(fn, "intRes must be in [1, " + std::to_string(kMaxIntRes) + "], got intRes = " +
                       std::to_string(intRes));
  }
}

/// The largest output one call allocates, in bytes (64 GiB): a larger one is
/// mr::invalid_value before any allocation is tried, so the answer does not depend on the
/// machine's memory or on how its allocator fails.
constexpr double kMaxOutputBytes = 68719476736.0;

/// Runs `make` (which allocates an output of about `bytes` bytes) and turns an output too
/// large to allocate into mr::invalid_value with `fn` and `message()` (SPEC §6 rule 7: never
/// std::bad_alloc). The message is built only on failure.
template <class Message, class Make>
auto allocate_output(const char* fn, double bytes, const Message& message, Make make)
    -> decltype(make()) {
  if (!(bytes <= kMaxOutputBytes)) fail_value(fn, message());
  try {
    return make();
  } catch (const std::bad_alloc&) {
    fail_value(fn, message());
  } catch (const std::length_error&) {
    fail_value(fn, message());
  }
}

/// An N×n output matrix `what`: "ForwardDynamicsTrajectory: thetamat is 1000000000000×3: too
/// large to allocate" (the crate's alloc_matrix).
inline arma::mat allocate_matrix(const char* fn, const char* what, arma::uword rows,
                                 arma::uword cols) {
  return allocate_output(
      fn, 8.0 * static_cast<double>(rows) * static_cast<double>(cols),
      [&] {
        return std::string(what) + " is " + std::to_string(rows) + "×" + std::to_string(cols) +
               ": too large to allocate";
      },
      [&] { return arma::mat(rows, cols); });
}

/// A trajectory of N samples of about `bytes` bytes:
/// "ScrewTrajectory: N = 2000000000 is too large: the trajectory does not fit in memory".
template <class Make>
auto allocate_trajectory(const char* fn, int N, double bytes, Make make) -> decltype(make()) {
  return allocate_output(
      fn, bytes,
      [&] {
        return "N = " + std::to_string(N) + " is too large: the trajectory does not fit in memory";
      },
      make);
}

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_CHECKS_HPP
