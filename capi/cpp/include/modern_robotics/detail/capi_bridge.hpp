/// \file detail/capi_bridge.hpp
/// \brief Internal helpers of the Rust backend: shape checks for the fixed-size arguments
/// the C ABI takes as plain pointers, packing of Mlist/Glist into contiguous buffers, and
/// the translation of an `mr_status` into the `mr::` exceptions. Not part of the API.
#ifndef MODERN_ROBOTICS_RUST_DETAIL_CAPI_BRIDGE_HPP
#define MODERN_ROBOTICS_RUST_DETAIL_CAPI_BRIDGE_HPP

#include <modern_robotics.h>

#include <armadillo>
#include <cstddef>
#include <initializer_list>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "modern_robotics/errors.hpp"

namespace mr {
namespace detail {

/// \brief Throws the exception matching a failed status, with this thread's
/// `mr_last_error()` message.
/// \param[in] status a status other than MR_STATUS_OK
[[noreturn]] inline void throw_status(mr_status status) {
  const char* last = mr_last_error();
  std::string msg = (last != nullptr && *last != '\0') ? last : mr_status_str(status);
  switch (status) {
    case MR_STATUS_DIMENSION_MISMATCH:
      throw dimension_mismatch(msg);
    case MR_STATUS_INVALID_ARGUMENT:
      throw invalid_value(msg);
    case MR_STATUS_SINGULAR:
      throw singular_error(msg);
    default:
      throw std::runtime_error(msg);
  }
}

/// \brief Returns normally on MR_STATUS_OK, throws otherwise.
/// \param[in] status the status of an mr_* call
inline void check(mr_status status) {
  if (status != MR_STATUS_OK) throw_status(status);
}

/// \brief Throws the exception of a size-only probe: a call made with empty outputs, which
/// runs the C ABI's size checks and stops at the first output's capacity, so a result's
/// storage is allocated only for arguments whose shapes are right.
/// \param[in] status the probe's status (MR_STATUS_BUFFER_TOO_SMALL and MR_STATUS_OK pass)
inline void check_sizes(mr_status status) {
  if (status != MR_STATUS_OK && status != MR_STATUS_BUFFER_TOO_SMALL) throw_status(status);
}

/// \brief "r×c" of a matrix, for messages.
/// \param[in] m any matrix
/// \return the shape as text
inline std::string shape(const arma::mat& m) {
  return std::to_string(m.n_rows) + "x" + std::to_string(m.n_cols);
}

/// \brief Throws mr::dimension_mismatch unless m is rows×cols.
/// \param[in] fn the function's textbook name
/// \param[in] arg the argument's name
/// \param[in] m the argument
/// \param[in] rows expected rows
/// \param[in] cols expected columns
inline void expect_shape(const char* fn, const char* arg, const arma::mat& m,
                         arma::uword rows, arma::uword cols) {
  if (m.n_rows != rows || m.n_cols != cols) {
    throw dimension_mismatch(std::string(fn) + ": " + arg + " is " + shape(m) +
                             " but must be " + std::to_string(rows) + "x" +
                             std::to_string(cols));
  }
}

/// \brief Throws mr::dimension_mismatch unless v has n entries.
/// \param[in] fn the function's textbook name
/// \param[in] arg the argument's name
/// \param[in] v the argument
/// \param[in] n expected number of entries
inline void expect_len(const char* fn, const char* arg, const arma::vec& v, arma::uword n) {
  if (v.n_elem != n) {
    throw dimension_mismatch(std::string(fn) + ": " + arg + " has " +
                             std::to_string(v.n_elem) + " entries but must have " +
                             std::to_string(n));
  }
}

/// \brief Checks that every matrix of a list is rows×cols and copies the list into one
/// contiguous column-major buffer (the C ABI's Mlist/Glist layout).
/// \param[in] fn the function's textbook name
/// \param[in] arg the argument's name
/// \param[in] list the matrices
/// \param[in] rows expected rows of each
/// \param[in] cols expected columns of each
/// \return rows·cols·list.size() doubles
inline std::vector<double> pack(const char* fn, const char* arg,
                                const std::vector<arma::mat>& list, arma::uword rows,
                                arma::uword cols) {
  std::vector<double> buf;
  buf.reserve(list.size() * rows * cols);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const arma::mat& m = list[i];
    if (m.n_rows != rows || m.n_cols != cols) {
      throw dimension_mismatch(std::string(fn) + ": " + arg + "[" + std::to_string(i) +
                               "] is " + shape(m) + " but must be " + std::to_string(rows) +
                               "x" + std::to_string(cols));
    }
    buf.insert(buf.end(), m.memptr(), m.memptr() + m.n_elem);
  }
  return buf;
}

/// \brief A count argument (N, intRes) as the C ABI's size_t; a negative value becomes 0,
/// which every function rejects as invalid_argument after its shape checks (check_counts
/// then reports the value the caller passed).
/// \param[in] v the int argument
/// \return max(v, 0)
inline std::size_t count_arg(int v) { return v < 0 ? 0 : static_cast<std::size_t>(v); }

/// \brief `method` as the C ABI's unsigned int; a negative value becomes 0 (invalid).
/// \param[in] v the int argument
/// \return max(v, 0)
inline unsigned method_arg(int v) { return v < 0 ? 0u : static_cast<unsigned>(v); }

/// \brief The largest intRes accepted (SPEC §6 rule 7: the work of one call is bounded).
inline constexpr int kMaxIntRes = 1000000;

/// \brief intRes as the C ABI's size_t: a value outside [1, kMaxIntRes] becomes 0, which
/// the C ABI rejects as invalid_argument after its shape checks (check_counts then reports
/// the bound and the value the caller passed), so no call runs unbounded.
/// \param[in] v the int argument
/// \return v, or 0 when v is out of range
inline std::size_t intres_arg(int v) {
  return (v < 1 || v > kMaxIntRes) ? 0 : static_cast<std::size_t>(v);
}

/// \brief An int argument the layer passed to the C ABI through count_arg, method_arg or
/// intres_arg.
struct Passed {
  const char* name;  ///< the argument's name as the C ABI's message spells it ("N", "intRes")
  int value;         ///< what the caller passed
  int max = -1;      ///< the largest value passed through unchanged (-1: no bound)
};

/// \brief check() for a call whose int arguments went through count_arg / method_arg /
/// intres_arg: when the C ABI rejects an argument the layer replaced by 0, the message
/// reports the value the caller passed ("(got -5)", SPEC §6 rule 8), not the 0 the C ABI
/// saw, and the bound where there is one.
/// \param[in] status the status of the mr_* call
/// \param[in] passed the replaced arguments, with the caller's values
inline void check_counts(mr_status status, std::initializer_list<Passed> passed) {
  if (status == MR_STATUS_OK) return;
  if (status == MR_STATUS_INVALID_ARGUMENT) {
    const char* last = mr_last_error();
    const std::string msg = (last != nullptr) ? last : "";
    for (const Passed& p : passed) {
      const bool replaced = p.value < 0 || (p.max >= 0 && p.value > p.max);
      if (!replaced || msg.find(std::string(p.name) + " must") == std::string::npos) continue;
      const std::size_t colon = msg.find(": ");
      const std::string fn = colon == std::string::npos ? msg : msg.substr(0, colon);
      const std::string got = " (got " + std::to_string(p.value) + ")";
      if (p.max >= 0) {
        throw invalid_value(fn + ": " + p.name + " must be >= 1 and <= " +
                            std::to_string(p.max) + got);
      }
      std::string out = msg;
      const std::size_t g = out.find("(got 0)");
      if (g != std::string::npos) {
        out.replace(g, 7, got.substr(1));
      } else {
        out += got;
      }
      throw invalid_value(out);
    }
  }
  throw_status(status);
}

/// \brief The largest output one call allocates, in bytes (64 GiB, as the C++ library):
/// a larger one is mr::invalid_value before any allocation is tried.
inline constexpr double kMaxOutputBytes = 68719476736.0;

/// \brief Runs `make` (which allocates an output of about `bytes` bytes) and turns an
/// output too large to allocate into mr::invalid_value (SPEC §6 rule 7: never
/// std::bad_alloc).
/// \param[in] fn the function's textbook name
/// \param[in] bytes the size of the output
/// \param[in] make a callable returning the allocated output
/// \return what make returns
template <class Make>
auto allocate(const char* fn, double bytes, Make make) -> decltype(make()) {
  const std::string msg = std::string(fn) + ": the output is too large to allocate";
  if (!(bytes <= kMaxOutputBytes)) throw invalid_value(msg);
  try {
    return make();
  } catch (const std::bad_alloc&) {
    throw invalid_value(msg);
  } catch (const std::length_error&) {
    throw invalid_value(msg);
  }
}

}  // namespace detail
}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_DETAIL_CAPI_BRIDGE_HPP
