// libFuzzer targets for the C ABI (capi/) and for the C++ library (cpp/) against it.
//
// One source, two targets (fuzz/README.md documents both, the byte format and the
// environment variables):
//
//  * fuzz_capi (MR_FUZZ_DIFF == 0): coverage-guided fuzzing of every mr_ function. The
//    first byte picks the function; the following bytes are decoded into its sizes,
//    pointers with capacities (exact, NULL, too small, larger, a stated size far beyond the
//    real buffer, two outputs sharing one buffer) and values (ordinary numbers, NaN, ±∞,
//    huge, tiny, subnormal, raw bit patterns). Every input buffer is a heap block of exactly
//    the doubles it holds, so AddressSanitizer sees any read past it. After each call the
//    target checks the contract of capi/README.md: a known status, never MR_STATUS_PANIC; a
//    failing call writes nothing and leaves a message; a successful one clears it; a call
//    given a size it cannot have read, or two overlapping outputs, does not succeed.
//
//  * fuzz_diff (MR_FUZZ_DIFF == 1): differential fuzzing of the two backends. The same
//    decoded inputs (always with exact buffers; shapes may still disagree) go to the C ABI
//    (Rust) and to the C++ library's mr:: functions (Armadillo). A difference is: one
//    succeeds and the other fails; the error categories differ; or an output element
//    differs by more than 1e-6 · (1 + the largest finite |input|) + 1e-6 · |C++ value| (the
//    fixtures' abs + rel rule, the absolute part scaled to the inputs), where NaN equals NaN
//    and an infinity equals the same infinity; except that for the functions whose answer is
//    finite for every finite input (MatrixExp3/6, FK, the Jacobians, the screw and Cartesian
//    trajectories) a NaN in either backend's output for an all-finite input is a difference.
//    See fuzz/README.md for MR_FUZZ_DIFF_EXCLUDE and MR_FUZZ_DIFF_REPORT.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "input.hpp"
#include "modern_robotics.h"

#if MR_FUZZ_DIFF
#include <armadillo>

#include "modern_robotics/modern_robotics.hpp"
#endif

namespace {

constexpr double kSentinel = -12345.678;
constexpr size_t kMaxJoints = 16;   // larger decoded joint counts are skipped
constexpr size_t kMaxRows = 1024;   // larger decoded trajectory row counts are skipped
constexpr size_t kMaxOut = 1 << 20; // doubles allocated for one output at most

const double kSpecial[] = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           1e308,
                           -1e308,
                           1e-308,
                           5e-324,
                           3e-320,
                           1e-14,
                           1e-7,
                           1e160,
                           1e200,
                           3.141592653589793,
                           -3.141592653589793,
                           1.5707963267948966,
                           1e-300,
                           std::numeric_limits<double>::max(),
                           0.5,
                           2.0,
                           1e-6,
                           -1e-6,
                           1e6,
                           0.1,
                           9.8,
                           -9.8,
                           1.4e-14,
                           6.283185307179586,
                           1e-170};

// Counts no buffer can have (their byte size exceeds any address space, or overflows):
// a call stating one of these for an input must fail without reading it.
const uint64_t kHuge[] = {uint64_t(1) << 45, uint64_t(1) << 61, UINT64_MAX, UINT64_MAX / 2 + 1,
                          UINT64_MAX / 16 + 1, UINT64_MAX / 6 + 1, uint64_t(1) << 50,
                          UINT64_MAX - 1};
constexpr size_t kNHuge = sizeof kHuge / sizeof kHuge[0];
// Scalar counts (N, method, intRes) worth trying.
const uint64_t kCounts[] = {0,       1,          2,          3,         5,
                            4,       1000,       1000001,    2147483647, uint64_t(1) << 32,
                            uint64_t(1) << 40,   UINT64_MAX, 100000000,  1000000000,
                            7,       uint64_t(1) << 31};

bool in_diff_mode() { return MR_FUZZ_DIFF != 0; }

// The byte stream (fuzz/input.hpp), decoding special values from kSpecial and listed
// counts from kCounts.
struct Src : mr_fuzz::Input {
  Src(const uint8_t* p, size_t n) : mr_fuzz::Input(p, n, kSpecial) {}
  uint64_t count() { return mr_fuzz::Input::count(kCounts); }
};

// One decoded input buffer: its data (exactly `data.size()` doubles on the heap), the
// sizes stated to the C ABI, and whether it is passed as NULL.
struct In {
  std::unique_ptr<double[]> block;
  size_t len = 0;              // doubles really held
  size_t rows = 0, cols = 0;   // real shape (len = rows * cols)
  size_t srows = 0, scols = 0; // stated shape
  bool null = false;
  bool huge = false;           // a stated size exceeds what is held
  uint8_t mode = 0;            // the mode byte of a fixed-size input
  const double* ptr() const { return null ? nullptr : block.get(); }
  size_t slen() const { return srows * scols; }
};

// One output buffer: capacity stated, block allocated, the doubles the result needs.
struct Out {
  double* base = nullptr; // start of the allocation (owned by the context)
  double* p = nullptr;    // pointer passed
  size_t cap = 0;         // stated capacity
  size_t alloc = 0;       // doubles allocated from p
  size_t needed = 0;      // doubles of the result
};

// Makes the column-major 4×4 frame m rigid: its rotation block becomes the Gram–Schmidt
// orthonormalization of its first two columns (third = first × second, so det = +1), the
// identity when those columns are not finite or nearly parallel or zero; the translation is
// kept; the bottom row becomes (0, 0, 0, 1). A frame that is already in SE(3) comes out
// equal to it up to rounding, so the fixtures' seeds keep their meaning.
void rigid_frame(double* m) {
  double c0[3] = {m[0], m[1], m[2]}, c1[3] = {m[4], m[5], m[6]};
  auto unit = [](double* x) {
    double s = std::max({std::fabs(x[0]), std::fabs(x[1]), std::fabs(x[2])});
    if (!std::isfinite(s) || s < 1e-150) return false;
    for (int i = 0; i < 3; ++i) x[i] /= s;
    double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (int i = 0; i < 3; ++i) x[i] /= r;
    return true;
  };
  bool ok = unit(c0) && unit(c1);
  if (ok) {
    double d = c0[0] * c1[0] + c0[1] * c1[1] + c0[2] * c1[2];
    for (int i = 0; i < 3; ++i) c1[i] -= d * c0[i];
    ok = std::fabs(d) < 0.999 && unit(c1);
  }
  if (!ok) {
    c0[0] = 1, c0[1] = 0, c0[2] = 0;
    c1[0] = 0, c1[1] = 1, c1[2] = 0;
  }
  const double c2[3] = {c0[1] * c1[2] - c0[2] * c1[1], c0[2] * c1[0] - c0[0] * c1[2],
                        c0[0] * c1[1] - c0[1] * c1[0]};
  for (int i = 0; i < 3; ++i) {
    m[i] = c0[i];
    m[4 + i] = c1[i];
    m[8 + i] = c2[i];
  }
  m[3] = m[7] = m[11] = 0.0;
  m[15] = 1.0;
}

// The 3×3 block (leading dimension ld) of m made a rotation the way rigid_frame does
// (left alone when it holds NaN or ±∞, which SPEC §6 rule 6 covers).
void rigid_rotation(double* m, size_t ld) {
  double f[16];
  for (size_t j = 0; j < 3; ++j)
    for (size_t i = 0; i < 3; ++i) {
      f[i + 4 * j] = m[i + ld * j];
      if (!std::isfinite(f[i + 4 * j])) return;
    }
  rigid_frame(f);
  for (size_t j = 0; j < 3; ++j)
    for (size_t i = 0; i < 3; ++i) m[i + ld * j] = f[i + 4 * j];
  if (ld == 4) m[3] = m[7] = m[11] = 0.0, m[15] = 1.0;
}

// Whether the 4×4 frame m has the bottom row (0, 0, 0, 1) of SE(3).
bool rigid_bottom_row(const double* m) {
  return m[3] == 0.0 && m[7] == 0.0 && m[11] == 0.0 && m[15] == 1.0;
}

// Whether the 3×3 block (leading dimension ld) of m is a rotation to within 1e-9 (RᵀR = I,
// det R > 0) or holds NaN or ±∞.
bool rotation_or_nonfinite(const double* m, size_t ld) {
  double r[3][3];
  for (size_t j = 0; j < 3; ++j)
    for (size_t i = 0; i < 3; ++i) {
      r[i][j] = m[i + ld * j];
      if (!std::isfinite(r[i][j])) return true;
    }
  double e = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double d = r[0][i] * r[0][j] + r[1][i] * r[1][j] + r[2][i] * r[2][j] - (i == j ? 1.0 : 0.0);
      e = std::max(e, std::fabs(d));
    }
  double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
               r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
               r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  return e <= 1e-9 && det > 0.0;
}

struct Ctx {
  Src src;
  std::vector<std::unique_ptr<double[]>> blocks;
  std::vector<Out*> outs;
  bool huge_input = false;
  bool overlap = false;
  double magnitude = 0.0; // largest finite |input value|
  std::vector<bool*> bools;

  explicit Ctx(const uint8_t* d, size_t n) : src{d, n} {}

  bool nonfinite = false;  // an input value is NaN or ±∞

  double value() {
    double v = src.value();
    if (std::isfinite(v)) magnitude = std::max(magnitude, std::fabs(v));
    else nonfinite = true;
    return v;
  }

  // A run-time sized input of expected shape rows × cols. Mode byte: 0-11 exact, 12 one row
  // more, 13 one column more (fewer if a column exists and the next byte is odd), 14 NULL,
  // 15 a stated size beyond the buffer (the buffer then holds the expected doubles).
  enum class Kind { matrix, vector, list };
  In mat(size_t rows, size_t cols, Kind kind = Kind::matrix) {
    In a;
    uint8_t mode = src.u8() % 16;
    size_t r = rows, c = cols;
    if (mode == 12) r = rows + 1;
    if (mode == 13) c = (cols > 0 && (src.u8() & 1)) ? cols - 1 : cols + 1;
    a.rows = r;
    a.cols = c;
    a.srows = r;
    a.scols = c;
    a.len = r * c;
    a.block.reset(new double[a.len > 0 ? a.len : 1]);
    for (size_t k = 0; k < a.len; ++k) a.block[k] = value();
    if (!in_diff_mode()) {
      if (mode == 14) a.null = true;
      if (mode == 15) {
        // A stated size beyond the buffer: on the count for a vector or a frame list (whose
        // row count the C ABI implies), else on the rows or the columns.
        uint64_t h = kHuge[src.u8() % kNHuge];
        bool on_rows = kind == Kind::vector || (kind == Kind::matrix && (src.u8() & 1));
        if (on_rows) a.srows = size_t(h); else a.scols = size_t(h);
        size_t stated = 0;
        a.huge = __builtin_mul_overflow(a.srows, a.scols, &stated) || stated > a.len;
        huge_input = huge_input || a.huge;
      }
    }
    return a;
  }
  In vec(size_t n) { return mat(n, 1, Kind::vector); }
  // Mlist (k 4x4 frames) or Glist (k 6x6 inertias) as a (16 or 36) × k matrix.
  In list(size_t dim, size_t k) { return mat(dim * dim, k, Kind::list); }
  // An Mlist: in fuzz_diff every 4×4 frame is made rigid (see rigid_frame), since the
  // dynamics invert the frames as rigid transforms and the two backends need not agree on
  // what a non-rigid "inverse" is; fuzz_capi keeps the raw doubles.
  In frames(size_t k) {
    In a = list(4, k);
    if (in_diff_mode() && a.rows == 16)
      for (size_t f = 0; f < a.cols; ++f) rigid_frame(a.block.get() + 16 * f);
    return a;
  }

  // A fixed-size output of n doubles: exact, or NULL (mode 14, coverage only).
  void fixed_out(Out& o, size_t n) {
    o.needed = n;
    o.cap = o.alloc = n;
    o.base = o.p = alloc(n);
    if (!in_diff_mode() && src.u8() % 16 == 14) o.p = nullptr;
    outs.push_back(&o);
  }

  // A fixed-size input (a 3-vector, a 4x4, ...): exact, or NULL (mode 14, coverage only).
  In fixed(size_t n) {
    In a;
    uint8_t mode = src.u8() % 16;
    a.mode = mode;
    a.rows = n;
    a.cols = 1;
    a.srows = n;
    a.scols = 1;
    a.len = n;
    a.block.reset(new double[n]);
    for (size_t k = 0; k < n; ++k) a.block[k] = value();
    if (!in_diff_mode() && mode == 14) a.null = true;
    return a;
  }

  double* alloc(size_t n) {
    blocks.emplace_back(new double[n > 0 ? n : 1]);
    double* p = blocks.back().get();
    std::fill(p, p + (n > 0 ? n : 1), kSentinel);
    return p;
  }

  // An output of `needed` doubles. Coverage mode byte: 0-11 exact, 12 one double short,
  // 13 three more, 14 NULL with the exact capacity, 15 NULL with capacity 0.
  void out(Out& o, size_t needed) {
    o.needed = needed;
    uint8_t mode = in_diff_mode() ? 0 : src.u8() % 16;
    size_t cap = needed;
    if (mode == 12 && cap > 0) cap -= 1;
    if (mode == 13) cap += 3;
    cap = std::min(cap, kMaxOut);
    o.cap = cap;
    o.alloc = cap;
    o.base = o.p = alloc(cap);
    if (mode == 14) o.p = nullptr;
    if (mode == 15) {
      o.p = nullptr;
      o.cap = 0;
    }
    outs.push_back(&o);
  }

  // Two outputs; in coverage mode one byte may make them share one buffer (the second at a
  // decoded offset into the first), overlapping or not.
  void out2(Out& a, size_t na, Out& b, size_t nb) {
    if (!in_diff_mode() && src.u8() % 8 == 7 && na + nb <= kMaxOut) {
      size_t off = src.u8() % (na + 1);
      size_t total = std::max(na, off + nb);
      double* p = alloc(total);
      a.needed = na;
      a.base = a.p = p;
      a.cap = a.alloc = na;
      b.needed = nb;
      b.base = b.p = p + off;
      b.cap = b.alloc = nb;
      outs.push_back(&a);
      outs.push_back(&b);
      if (na > 0 && nb > 0 && off < na) overlap = true;
      return;
    }
    out(a, na);
    out(b, nb);
  }

  // A scalar output (double or bool), possibly NULL in coverage mode.
  double* scalar(Out& o) {
    o.needed = 1;
    o.cap = o.alloc = 1;
    o.base = o.p = alloc(1);
    if (!in_diff_mode() && src.u8() % 16 == 14) o.p = nullptr;
    outs.push_back(&o);
    return o.p;
  }
  bool* flag(bool& storage, bool& passed_null) {
    storage = true;
    passed_null = !in_diff_mode() && src.u8() % 16 == 14;
    return passed_null ? nullptr : &storage;
  }
};

[[noreturn]] void fail(const char* fn, const std::string& what) {
  std::fprintf(stderr, "mr_fuzz: %s: %s\n", fn, what.c_str());
  std::abort();
}

// Post-conditions of every C ABI call (capi/README.md "Calling convention").
void check_contract(const char* fn, const Ctx& c, mr_status st) {
  int s = int(st);
  if (s < 0 || s > 6) fail(fn, "unknown status " + std::to_string(s));
  if (st == MR_STATUS_PANIC) fail(fn, std::string("a panic reached the boundary: ") + mr_last_error());
  const char* msg = mr_last_error();
  if (msg == nullptr) fail(fn, "mr_last_error() is NULL");
  if (std::strncmp(mr_status_str(s), "MR_STATUS_", 10) != 0) fail(fn, "mr_status_str");
  if (st == MR_STATUS_OK) {
    if (*msg != '\0') fail(fn, std::string("success left a message: ") + msg);
    if (c.huge_input) fail(fn, "succeeded with a stated input size larger than its buffer");
    if (c.overlap) fail(fn, "succeeded with two overlapping outputs");
    return;
  }
  if (*msg == '\0') fail(fn, "a failure without a message");
  if (std::strncmp(msg, fn, std::strlen(fn)) != 0 || msg[std::strlen(fn)] != ':')
    fail(fn, std::string("the message does not name the function: ") + msg);
  for (const Out* o : c.outs)
    for (size_t k = 0; k < o->alloc; ++k)
      if (o->base[k] != kSentinel) fail(fn, "a failing call wrote an output");
}

#if MR_FUZZ_DIFF

// --- the C++ side ------------------------------------------------------------------------

arma::mat A(const In& a) { return arma::mat(a.block.get(), a.rows, a.cols); }
arma::vec V(const In& a) { return arma::vec(a.block.get(), a.len); }
arma::mat A4(const In& a) { return arma::mat(a.block.get(), 4, 4); }
arma::mat A3(const In& a) { return arma::mat(a.block.get(), 3, 3); }
std::vector<arma::mat> L(const In& a, size_t k) {
  std::vector<arma::mat> v;
  size_t count = a.len / (k * k);
  for (size_t i = 0; i < count; ++i) v.emplace_back(a.block.get() + i * k * k, k, k);
  return v;
}

using Flat = std::vector<std::vector<double>>;
Flat F(const arma::mat& m) { return {std::vector<double>(m.memptr(), m.memptr() + m.n_elem)}; }
Flat F(double d) { return {{d}}; }
Flat F(bool b) { return {{b ? 1.0 : 0.0}}; }
Flat F(const std::pair<arma::vec, double>& p) { return {F(p.first)[0], {p.second}}; }
Flat F(const std::pair<arma::vec, bool>& p) { return {F(p.first)[0], {p.second ? 1.0 : 0.0}}; }
Flat F(const std::pair<arma::mat, arma::mat>& p) { return {F(p.first)[0], F(p.second)[0]}; }
Flat F(const std::pair<arma::mat, arma::vec>& p) { return {F(p.first)[0], F(p.second)[0]}; }
Flat F(const std::pair<arma::vec, arma::vec>& p) { return {F(p.first)[0], F(p.second)[0]}; }
Flat F(const std::tuple<arma::mat, arma::mat, arma::mat>& t) {
  return {F(std::get<0>(t))[0], F(std::get<1>(t))[0], F(std::get<2>(t))[0]};
}
Flat F(const std::vector<arma::mat>& v) {
  std::vector<double> all;
  for (const auto& m : v) all.insert(all.end(), m.memptr(), m.memptr() + m.n_elem);
  return {all};
}

const char* category(mr_status s) {
  switch (s) {
    case MR_STATUS_OK: return "ok";
    case MR_STATUS_DIMENSION_MISMATCH: return "dimension_mismatch";
    case MR_STATUS_INVALID_ARGUMENT: return "invalid_argument";
    case MR_STATUS_SINGULAR: return "singular";
    default: return "boundary-only status";
  }
}

std::set<std::string>& excluded() {
  static std::set<std::string> set = [] {
    std::set<std::string> s;
    const char* env = std::getenv("MR_FUZZ_DIFF_EXCLUDE");
    std::string all = env ? env : "";
    size_t start = 0;
    while (start <= all.size()) {
      size_t end = all.find(',', start);
      if (end == std::string::npos) end = all.size();
      if (end > start) s.insert(all.substr(start, end - start));
      start = end + 1;
    }
    return s;
  }();
  return set;
}

bool report_mode() {
  static bool r = std::getenv("MR_FUZZ_DIFF_REPORT") != nullptr;
  return r;
}

const uint8_t* g_data = nullptr;
size_t g_size = 0;

void difference(const char* fn, const std::string& kind, const std::string& detail) {
  if (!report_mode()) fail(fn, kind + ": " + detail);
  static std::set<std::string> seen;
  std::string key = std::string(fn) + " / " + kind;
  if (!seen.insert(key).second) return;
  std::string hex;
  char b[4];
  for (size_t k = 0; k < g_size; ++k) {
    std::snprintf(b, sizeof b, "%02x", g_data[k]);
    hex += b;
  }
  std::fprintf(stderr, "DIFFERENCE %s: %s\n  input: %s\n", key.c_str(), detail.c_str(), hex.c_str());
}

bool same(double a, double b, double tol) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= tol;
}

// The largest finite |input| for which fn's output values are compared (above it only the
// outcome, success or error category, is). The chain and dynamics functions are
// polynomials of high degree in their inputs (products of n exponentials, velocities
// squared times inertias times lengths), so their rounding error grows like a power of the
// inputs' magnitude, not linearly as the tolerance does; an overflowing intermediate
// becomes ±∞ or NaN (or cancels) depending on the order of operations. Inputs up to 10³
// keep these far from both; the Chapter 3 functions and the time scalings are compared up
// to 10¹⁰⁰ (so the scale-safe norms and large angles of docs/SPEC.md §6 rules 3–4 are; the
// screw and Cartesian trajectories for finite inputs only, like the chain functions),
// beyond which every product of two inputs may overflow. For the chain and dynamics
// functions, values are compared only for finite inputs too: docs/SPEC.md §6 rule 6 fixes
// how NaN and ±∞ propagate through Chapter 3, not through a product of n exponentials
// (where 0·∞ in one evaluation order and a skipped term in another are both right).
double value_bound(const std::string& fn) {
  static const std::set<std::string> chain = {
      "FKinBody", "FKinSpace", "JacobianBody", "JacobianSpace", "IKinBody", "IKinSpace",
      "InverseDynamics", "MassMatrix", "VelQuadraticForces", "GravityForces",
      "EndEffectorForces", "ForwardDynamics", "InverseDynamicsTrajectory",
      "ForwardDynamicsTrajectory", "ComputedTorque", "SimulateControl",
      "InverseDynamicsDerivatives", "ForwardDynamicsDerivatives", "EulerStepDerivatives",
      "JacobianSpaceDot", "JacobianBodyDot"};
  return chain.count(fn) ? 1e3 : 1e100;
}

// Runs the C++ call, maps its exception to a category, compares with the C ABI's answer.
// `accept`, when given, decides about outputs that differ (both backends succeeded): true
// when both answers are right although not equal.
void compare(const char* fn, const Ctx& c, mr_status st, const std::vector<const Out*>& outs,
             const std::function<Flat()>& cpp,
             const std::function<bool(const Flat&)>& accept = nullptr) {
  std::string cat = "ok";
  Flat res;
  try {
    res = cpp();
  } catch (const mr::dimension_mismatch&) {
    cat = "dimension_mismatch";
  } catch (const mr::invalid_value&) {
    cat = "invalid_argument";
  } catch (const mr::singular_error&) {
    cat = "singular";
  } catch (const std::exception& e) {
    cat = std::string("other exception (") + e.what() + ")";
  }
  // An excluded function is still run in both backends (same coverage, same path through
  // the corpus), only not compared.
  if (excluded().count(fn)) return;
  std::string rcat = category(st);
  // Outside the range where values are compared, the singularity test's own arithmetic may
  // overflow: only the size and argument checks (the other categories) are compared there.
  static const std::set<std::string> finite_only = {"ScrewTrajectory", "CartesianTrajectory"};
  bool values_comparable = c.magnitude <= value_bound(fn) &&
                           !(c.nonfinite && (value_bound(fn) < 1e100 || finite_only.count(fn)));
  if (!values_comparable && (rcat == "singular" || cat == "singular")) return;
  if (rcat != cat) {
    difference(fn, "category " + rcat + " (C ABI) vs " + cat.substr(0, 60) + " (C++)",
               std::string("C ABI: ") + mr_last_error());
    return;
  }
  if (st != MR_STATUS_OK) return;
  if (!values_comparable) return;
  // NaN matches NaN below, which would hide a bug both backends share. These functions
  // have a finite answer for every finite input in the compared range (docs/SPEC.md §6
  // rules 3-4: scale-safe norms, a unit axis, the exponential of a screw whose v/‖ω‖
  // overflows): a NaN from either backend is a finding there.
  static const std::set<std::string> finite_out = {
      "MatrixExp3", "MatrixExp6",    "FKinBody",        "FKinSpace",
      "JacobianBody", "JacobianSpace", "ScrewTrajectory", "CartesianTrajectory"};
  if (!c.nonfinite && finite_out.count(fn)) {
    for (size_t k = 0; k < outs.size() && k < res.size(); ++k) {
      for (size_t e = 0; e < outs[k]->needed; ++e) {
        const double a = outs[k]->p[e], b = e < res[k].size() ? res[k][e] : 0.0;
        if (std::isnan(a) || std::isnan(b)) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "output %zu element %zu: C ABI %.17g, C++ %.17g", k, e,
                        a, b);
          difference(fn, "NaN for a finite input", buf);
          return;
        }
      }
    }
  }
  double tol = 1e-6 * (1.0 + c.magnitude);
  // The two integrators (Euler steps of ForwardDynamics) carry each step's rounding
  // difference into the next, growing it with the number of steps: 10⁻⁴ relative there.
  double rel = (std::strcmp(fn, "ForwardDynamicsTrajectory") == 0 ||
                std::strcmp(fn, "SimulateControl") == 0)
                   ? 1e-4
                   : 1e-6;
  if (res.size() != outs.size()) fail(fn, "harness: output count");
  for (size_t k = 0; k < outs.size(); ++k) {
    const Out* o = outs[k];
    if (res[k].size() != o->needed) {
      difference(fn, "output size", "output " + std::to_string(k) + ": C ABI " +
                                        std::to_string(o->needed) + " vs C++ " +
                                        std::to_string(res[k].size()));
      return;
    }
    for (size_t e = 0; e < o->needed; ++e) {
      double a = o->p[e], b = res[k][e];
      if (!same(a, b, tol + rel * std::fabs(b))) {
        if (accept && accept(res)) return;
        // An integration that has blown up (a state beyond 10⁸, or non-finite) amplifies
        // rounding without bound: the two backends only need to agree that it did.
        if (rel > 1e-6 && !(std::fabs(a) <= 1e8 && std::fabs(b) <= 1e8)) return;
        bool nan_side = std::isnan(a) != std::isnan(b);
        bool inf_side = !nan_side && (std::isinf(a) || std::isinf(b));
        std::string kind = nan_side ? "NaN in one backend only"
                           : inf_side ? "infinity in one backend only"
                                      : "values differ";
        char buf[200];
        std::snprintf(buf, sizeof buf, "output %zu element %zu: C ABI %.17g vs C++ %.17g (tol %g)",
                      k, e, a, b, tol);
        difference(fn, kind, buf);
        return;
      }
    }
  }
}

#define DIFF(fn, outs, expr) compare(fn, c, st, outs, [&]() -> Flat { return F(expr); })

// Whether the C++ answer `r2` for the initial state perturbed by a relative 1e-13 (a few
// hundred ulps) differs from its answer `r` by more than the comparison's tolerance (the
// integrators' 1e-4 relative): the trajectory is then not determined to that tolerance by
// its inputs (a chaotic or nearly singular integration, amplifying every difference by more
// than 1e9), and the two backends' rounding differences, ~1e-16 per operation, may grow
// past it too. Both answers are right; they are not compared.
bool sensitive(const Ctx& c, const Flat& r, const std::function<Flat()>& perturbed) {
  Flat r2;
  try {
    r2 = perturbed();
  } catch (const std::exception&) {
    return true;  // a perturbation of 1e-13 changes the category: a knife edge
  }
  if (r2.size() != r.size()) return true;
  const double tol = 1e-6 * (1.0 + c.magnitude);
  for (size_t k = 0; k < r.size(); ++k)
    for (size_t e = 0; e < r[k].size() && e < r2[k].size(); ++e)
      if (!same(r[k][e], r2[k][e], tol + 1e-4 * std::fabs(r[k][e]))) return true;
  return false;
}

// θ (or θ̇) scaled by 1 + 1e-13, entry by entry.
arma::vec nudged(const arma::vec& v) { return v * (1.0 + 1e-13); }

// Whether θ solves the IK task within (eomg, ev) as the reference's stopping rule states it:
// the error twist from FK(θ) to T, in the body frame (IKinBody) or the space frame
// (IKinSpace), has ‖ω‖ ≤ eomg and ‖v‖ ≤ ev (with a 10⁻⁶ relative slack for rounding).
bool ik_solves(bool space, const arma::mat& S, const arma::mat& M, const arma::mat& T,
               const arma::vec& theta, double eomg, double ev) {
  try {
    const arma::mat Tsb = space ? mr::FKinSpace(M, S, theta) : mr::FKinBody(M, S, theta);
    arma::vec V = mr::se3ToVec(mr::MatrixLog6(mr::TransInv(Tsb) * T));
    if (space) V = mr::Adjoint(Tsb) * V;
    const double w = arma::norm(V.head(3)), v = arma::norm(V.tail(3));
    return w <= eomg * (1 + 1e-6) + 1e-12 && v <= ev * (1 + 1e-6) + 1e-12;
  } catch (const std::exception&) {
    return false;
  }
}

// Whether FK(θ) is fixed by the inputs to within the IK tolerances, rather than by rounding:
// a joint turned so far that a few ulps of its angle |θᵢ|·‖Sᵢ‖ exceed min(eomg, ev) (Newton
// steps through a Jacobian whose smallest kept singular value sits at the pseudo-inverse's
// cut-off reach |θ| ~ 10¹⁴) has an FK, and so an ik_solves verdict, that depends on how each
// backend rounds the angle. Such answers are not compared.
bool fk_determined(const arma::mat& S, const arma::vec& theta, double eomg, double ev) {
  const double tol = std::min(eomg, ev);
  for (arma::uword i = 0; i < theta.n_elem && i < S.n_cols; ++i) {
    const double angle = std::fabs(theta(i)) * arma::abs(S.col(i)).max();
    if (!(16 * std::numeric_limits<double>::epsilon() * angle <= tol)) return false;
  }
  return true;
}
#else
#define DIFF(fn, outs, expr) ((void)0)
#endif

#if MR_FUZZ_DIFF
// Whether the SO(3) projection of the 3×3 block (leading dimension ld) of m is unique and
// well conditioned: a block holding NaN or ±∞ (both backends must then agree on rejecting
// or propagating it), or one whose singular values σ₁ ≥ σ₂ ≥ σ₃ satisfy σ₃ > 10⁻³σ₁,
// σ₁ − σ₂ > 10⁻³σ₁ and σ₂ − σ₃ > 10⁻³σ₁. For a rank-deficient block, or (when det < 0,
// so that the reference flips U's last column) equal σ₂ and σ₃, U and V are not unique and
// the two backends' SVD routines may rightly return different projections.
bool projection_is_unique(const double* m, size_t ld) {
  arma::mat b(3, 3);
  for (size_t j = 0; j < 3; ++j)
    for (size_t i = 0; i < 3; ++i) b(i, j) = m[i + ld * j];
  if (!b.is_finite()) return true;
  double scale = arma::abs(b).max();
  if (scale == 0.0) return false;
  arma::vec sv;
  if (!arma::svd(sv, b / scale)) return false;
  const double gap = 1e-3 * sv(0);
  return sv(2) > gap && sv(0) - sv(1) > gap && sv(1) - sv(2) > gap;
}
#endif

// Values passed to the C++ library as int (N, method, intRes) must fit; huge ones are
// compared only in the C ABI's contract (the C++ API cannot express them).
bool fits_int(uint64_t v) { return v <= 1000000; }

// --- The analytic IK (codes 52-56; fuzz/README.md "The analytic IK") -----------------------
//
// capi/tests/functions.txt lists the analytic functions after the derivatives: its lines
// 52-55 (mr_subproblem1..4) are codes 52-55, and code 56 (its line 56,
// mr_analytic_ik_solver_new) stands for the whole solver, IKinAnalytic: the constructor, the
// family query, clone/free and mr_analytic_ik_solve (the file's other solver lines, 57-61,
// are reached through code 56, and mr_robot_analytic_ik_solver through fuzz_robot).
const char* const kSubproblemNames[4] = {"Subproblem1", "Subproblem2", "Subproblem3",
                                          "Subproblem4"};
constexpr size_t kSp1Doubles = (sizeof(mr_subproblem_solutions) + 7) / 8;
constexpr size_t kSp2Doubles = (sizeof(mr_subproblem2_solutions) + 7) / 8;

struct SpResult {
  size_t count = 0;
  double t1[2] = {0, 0}, t2[2] = {0, 0};  // t2: θ₂ of Subproblem2's pairs
  bool exact = false, continuum = false;
};

SpResult sp_from_c(int k, const void* p) {
  SpResult r;
  if (k == 2) {
    const auto* s = static_cast<const mr_subproblem2_solutions*>(p);
    r.count = s->count;
    for (int i = 0; i < 2; ++i) r.t1[i] = s->theta1[i], r.t2[i] = s->theta2[i];
    r.exact = s->exact;
    r.continuum = s->continuum;
  } else {
    const auto* s = static_cast<const mr_subproblem_solutions*>(p);
    r.count = s->count;
    for (int i = 0; i < 2; ++i) r.t1[i] = s->theta[i];
    r.exact = s->exact;
    r.continuum = s->continuum;
  }
  return r;
}

// The C ABI's documented shape of a subproblem's answer: 1 or 2 solutions (SP1 exactly 1),
// every angle finite in (−π, π], the unused entries 0; a continuum is one solution.
void check_sp_result(const char* fn, const SpResult& r) {
  if (r.count > 2 || r.count == 0) fail(fn, "count " + std::to_string(r.count));
  if (std::strcmp(fn, "Subproblem1") == 0 && r.count != 1) fail(fn, "Subproblem1 count != 1");
  const double pi = 3.141592653589793;
  for (size_t i = 0; i < 2; ++i) {
    for (double a : {r.t1[i], r.t2[i]}) {
      if (i >= r.count) {
        if (a != 0.0) fail(fn, "an unused angle is not 0");
      } else if (!(a > -pi - 1e-15 && a <= pi + 1e-15)) {
        fail(fn, "an angle outside (-pi, pi]: " + std::to_string(a));
      }
    }
  }
  if (r.continuum && std::strcmp(fn, "Subproblem2") != 0 && (r.count != 1 || r.t1[0] != 0.0))
    fail(fn, "a continuum that is not the one angle 0");
}

// A sentinel handle: a failing constructor must leave it as it was.
mr_analytic_ik_solver* const kSentinelHandle =
    reinterpret_cast<mr_analytic_ik_solver*>(uintptr_t(0x5eed0000));

// Plain 3-vector helpers for building chains from the bytes.
struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 v3(double x, double y, double z) { return V3{x, y, z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[maybe_unused]] V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double nrm(V3 a) { return std::sqrt(dot(a, a)); }
// R = exp([w]) (Rodrigues), row-major.
void rodrigues(V3 w, double R[9]) {
  const double th = nrm(w);
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::memcpy(R, I, sizeof I);
  if (!(th > 1e-300) || !std::isfinite(th)) return;
  const V3 k = (1.0 / th) * w;
  const double K[9] = {0, -k.z, k.y, k.z, 0, -k.x, -k.y, k.x, 0};
  double K2[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      K2[3 * i + j] = 0;
      for (int l = 0; l < 3; ++l) K2[3 * i + j] += K[3 * i + l] * K[3 * l + j];
    }
  for (int e = 0; e < 9; ++e) R[e] += std::sin(th) * K[e] + (1 - std::cos(th)) * K2[e];
}
V3 mul(const double R[9], V3 a) {
  return {R[0] * a.x + R[1] * a.y + R[2] * a.z, R[3] * a.x + R[4] * a.y + R[5] * a.z,
          R[6] * a.x + R[7] * a.y + R[8] * a.z};
}

In make_in(const std::vector<double>& d, size_t rows, size_t cols) {
  In a;
  a.rows = a.srows = rows;
  a.cols = a.scols = cols;
  a.len = d.size();
  a.block.reset(new double[a.len > 0 ? a.len : 1]);
  std::copy(d.begin(), d.end(), a.block.get());
  return a;
}

// A chain of a covered family built from the bytes (fuzz/README.md "The analytic IK"):
// kind 1 a UR-like three-parallel chain (d1, a2, a3, d4, d5, d6), kind 2 a spherical wrist
// with 2 ∥ 3 (a shoulder offset a1, a2, a3, d1, d4, d6; KUKA/ABB-like), kind 3 a spherical
// wrist whose axis 3 is tilted by a decoded angle out of parallel with 2 and 1–2 meeting
// (PUMA-like when the angle is 0 → then the two-parallel family is detected first). Then a
// base rotation and translation, an axis scaled (non-unit ω), and one screw entry perturbed
// by a listed amount (the detection's and the exact-fit rule's knife edges). Writes 6×6
// column-major space screws into S and a 4×4 M (column-major).
void family_chain(Ctx& c, unsigned kind, std::vector<double>& S, std::vector<double>& M) {
  double L[6];
  for (double& l : L) l = c.value();
  const double tilt = kind == 3 ? c.value() : 0.0;
  V3 w[6], q[6];
  if (kind == 1) {
    const double d1 = L[0], a2 = L[1], a3 = L[2], d4 = L[3], d5 = L[4];
    w[0] = v3(0, 0, 1), q[0] = v3(0, 0, 0);
    w[1] = v3(0, 1, 0), q[1] = v3(0, 0, d1);
    w[2] = v3(0, 1, 0), q[2] = v3(a2, 0, d1);
    w[3] = v3(0, 1, 0), q[3] = v3(a2 + a3, 0, d1);
    w[4] = v3(0, 0, -1), q[4] = v3(a2 + a3, d4, d1);
    w[5] = v3(0, 1, 0), q[5] = v3(a2 + a3, d4, d1 - d5);
  } else {
    const double a1 = kind == 3 ? 0.0 : L[0], d1 = L[1], a2 = L[2], a3 = L[3], d4 = L[4];
    const V3 pw = v3(a1 + a2 + a3, 0, d1 + d4);
    w[0] = v3(0, 0, 1), q[0] = v3(0, 0, 0);
    w[1] = v3(0, 1, 0), q[1] = v3(a1, 0, d1);
    w[2] = kind == 3 ? v3(std::sin(tilt), std::cos(tilt), 0) : v3(0, 1, 0);
    q[2] = v3(a1 + a2, 0, d1);
    w[3] = v3(0, 0, 1), q[3] = pw;
    w[4] = v3(0, 1, 0), q[4] = pw;
    w[5] = v3(0, 0, 1), q[5] = pw;
  }
  // The flange: along axis 6's normal by L[5] (UR: d6 along y; wrist: along z).
  V3 flange = q[5] + L[5] * (kind == 1 ? v3(0, 1, 0) : v3(0, 0, 1));
  double R0[9], RM[9];
  const V3 r0 = v3(c.value(), c.value(), c.value());
  const V3 b0 = v3(c.value(), c.value(), c.value());
  const V3 rm = v3(c.value(), c.value(), c.value());
  rodrigues(r0, R0);
  rodrigues(rm, RM);
  const uint8_t mods = c.src.u8();
  static const double kPerturb[] = {0, 1e-13, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3, 0};
  const double eps = kPerturb[(mods >> 4) & 7];
  const double wscale = (mods & 8) ? 2.0 : 1.0;  // axis (mods & 7) % 6 gets ‖ω‖ = 2
  S.assign(36, 0.0);
  for (int i = 0; i < 6; ++i) {
    V3 wi = mul(R0, w[i]), qi = mul(R0, q[i]) + b0;
    V3 vi = -1.0 * cross(wi, qi);
    double sc = (i == int((mods & 7) % 6)) ? wscale : 1.0;
    double col[6] = {sc * wi.x, sc * wi.y, sc * wi.z, sc * vi.x, sc * vi.y, sc * vi.z};
    for (int r = 0; r < 6; ++r) S[6 * i + r] = col[r];
  }
  if (eps != 0.0) S[c.src.u8() % 36] += eps;
  V3 pm = mul(R0, flange) + b0;
  double RR[9];  // R0 · RM, row-major
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      RR[3 * i + j] = 0;
      for (int l = 0; l < 3; ++l) RR[3 * i + j] += R0[3 * i + l] * RM[3 * l + j];
    }
  M.assign(16, 0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M[i + 4 * j] = RR[3 * i + j];
  M[12] = pm.x, M[13] = pm.y, M[14] = pm.z, M[15] = 1.0;
}

// [Ad_{M⁻¹}] S: the body screws of a space chain (so the family chains are fuzzed in
// MR_IK_FORM_BODY too).
std::vector<double> to_body(const std::vector<double>& S, const std::vector<double>& M) {
  // M⁻¹ = (Rᵀ, −Rᵀp); Ad = [[Rᵀ, 0], [[−Rᵀp]Rᵀ, Rᵀ]].
  double Rt[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Rt[3 * i + j] = M[j + 4 * i];
  const V3 p = mul(Rt, v3(M[12], M[13], M[14]));
  const V3 pi = -1.0 * p;
  std::vector<double> B(36);
  for (int k = 0; k < 6; ++k) {
    V3 w = v3(S[6 * k], S[6 * k + 1], S[6 * k + 2]), v = v3(S[6 * k + 3], S[6 * k + 4], S[6 * k + 5]);
    V3 wb = mul(Rt, w), vb = cross(pi, wb) + mul(Rt, v);
    B[6 * k] = wb.x, B[6 * k + 1] = wb.y, B[6 * k + 2] = wb.z;
    B[6 * k + 3] = vb.x, B[6 * k + 4] = vb.y, B[6 * k + 5] = vb.z;
  }
  return B;
}

// The chain scale s of docs/SPEC.md §11.3 (max(1, max‖qᵢ‖, ‖p_M‖)) of a space chain.
[[maybe_unused]] double chain_scale(const double* S, size_t n, const double* M) {
  double s = 1.0;
  for (size_t i = 0; i < n; ++i) {
    V3 w = v3(S[6 * i], S[6 * i + 1], S[6 * i + 2]), v = v3(S[6 * i + 3], S[6 * i + 4], S[6 * i + 5]);
    double nw = nrm(w);
    if (nw > 0 && std::isfinite(nw)) s = std::max(s, nrm(cross((1.0 / nw) * w, v)) / nw);
  }
  return std::max(s, nrm(v3(M[12], M[13], M[14])));
}
#if MR_FUZZ_DIFF
// --- fuzz_diff of the analytic IK: the knife edges (fuzz/README.md "The analytic IK") ----
//
// docs/SPEC.md §11 decides counts and flags by thresholds: a double root at |c| ≥ 1 − 1e-12,
// a continuum at 1e-9·s, exact at 1e-9·s, parallel SP2 axes at 1e-12, one SP2 pair at
// γ² ≤ 1e-12·‖u‖². Two backends rounding differently may fall on either side of one; a
// difference is accepted only when the harness, recomputing the quantity, finds it within
// a factor of 100 of its threshold (near()), and is a finding anywhere else.
bool near(double x, double t) { return std::isfinite(x) && x >= t / 100 && x <= t * 100; }

V3 V3of(const In& a) { return v3(a.block[0], a.block[1], a.block[2]); }
V3 unit(V3 a) {
  const double n = nrm(a);
  return n > 0 && std::isfinite(n) ? (1.0 / n) * a : a;
}
// Rot(ω̂, q, θ) p.
V3 rot(V3 w, V3 q, double th, V3 p) {
  const V3 u = p - q;
  return q + std::cos(th) * u + std::sin(th) * cross(w, u) + (1 - std::cos(th)) * dot(w, u) * w;
}
double perp(V3 w, V3 u) { return nrm(u - dot(w, u) * w); }

struct SpKnife {
  bool structure = false;   // near a count / continuum / category threshold
  bool ill = false;         // the angles are ill-conditioned (values not compared)
  double s = 1.0;
};

// SP4's quantities for (ω̂, q, ĥ, p, d) at scale s.
void sp4_knife(V3 w, V3 q, V3 h, V3 p, double d, double s, SpKnife& k) {
  const V3 u = p - q, upar = dot(w, u) * w, uperp = u - upar;
  const double A = dot(h, uperp), B = dot(h, cross(w, u)), C = dot(h, upar);
  const double rho = std::hypot(A, B);
  const double cc = (d - dot(h, q) - C) / rho;
  if (near(rho, 1e-9 * s)) k.structure = true;
  if (rho < 1e-4 * s) k.ill = true;
  if (near(1 - std::fabs(cc), 1e-12) || std::fabs(1 - std::fabs(cc)) < 1e-10) k.structure = true;
  if (std::fabs(1 - std::fabs(cc)) < 1e-6) k.ill = true;
  if (std::fabs(cc) > 1 && near(rho * (std::fabs(cc) - 1), 1e-9 * s)) k.structure = true;
}

SpKnife subproblem_knife(int kk, const In* v, double scalar) {
  SpKnife k;
  if (kk == 1) {
    const V3 w = unit(V3of(v[0])), q = V3of(v[1]), u = V3of(v[2]) - q, t = V3of(v[3]) - q;
    k.s = std::max({1.0, nrm(u), nrm(t)});
    const double up = perp(w, u), vp = perp(w, t);
    if (near(up, 1e-9 * k.s) || near(vp, 1e-9 * k.s)) k.structure = true;
    if (up < 1e-4 * k.s || vp < 1e-4 * k.s) k.ill = true;
    const double res = std::hypot(up - vp, dot(w, u - t));
    if (near(res, 1e-9 * k.s)) k.structure = true;
  } else if (kk == 2) {
    const V3 w1 = unit(V3of(v[0])), w2 = unit(V3of(v[1])), q = V3of(v[2]);
    const V3 u = V3of(v[3]) - q, t = V3of(v[4]) - q;
    k.s = std::max({1.0, nrm(u), nrm(t)});
    const double ncr = nrm(cross(w1, w2));
    if (near(ncr, 1e-12) || ncr < 1e-10) k.structure = true;
    if (ncr < 1e-4) k.ill = true;
    const double c12 = dot(w1, w2), den = 1 - c12 * c12;
    const double a = (dot(w1, t) - c12 * dot(w2, u)) / den, b = (dot(w2, u) - c12 * dot(w1, t)) / den;
    const double g2 = (dot(u, u) - a * a - b * b - 2 * a * b * c12) / (ncr * ncr);
    const double uu = dot(u, u);
    const double slack = 100 * (1e-12 * uu + 1e-15 * (uu + dot(t, t)) / (ncr * ncr));
    if (std::fabs(g2 - 1e-12 * uu) <= slack) k.structure = true;
    if (std::fabs(g2) < 1e-6 * uu + slack) k.ill = true;
    const double up = perp(w2, u), vp = perp(w1, t);
    if (near(up, 1e-9 * k.s) || near(vp, 1e-9 * k.s)) k.structure = true;
    if (up < 1e-4 * k.s || vp < 1e-4 * k.s) k.ill = true;
    if (std::fabs(nrm(u) - nrm(t)) > 1e-9 * k.s / 100) {
      // A least-squares pair: its residual may sit at the exact threshold.
      if (near(std::fabs(nrm(u) - nrm(t)), 1e-9 * k.s)) k.structure = true;
      k.ill = true;
    }
  } else if (kk == 3) {
    const V3 w = unit(V3of(v[0])), q = V3of(v[1]), p = V3of(v[2]), tg = V3of(v[3]);
    const double L = nrm(tg - q), un = nrm(p - q);
    k.s = std::max({1.0, un, L, scalar});
    if (near(L, 1e-9 * k.s)) k.structure = true;
    if (L < 1e-4 * k.s) k.ill = true;
    const V3 h = (1.0 / L) * (tg - q);
    const double d = dot(h, q) + (un * un + L * L - scalar * scalar) / (2 * L);
    sp4_knife(w, q, h, p, d, k.s, k);
  } else {
    const V3 w = unit(V3of(v[0])), q = V3of(v[1]), h = unit(V3of(v[2])), p = V3of(v[3]);
    k.s = std::max({1.0, nrm(p - q), std::fabs(scalar)});
    sp4_knife(w, q, h, p, scalar, k.s, k);
  }
  return k;
}

// The equation's residual at one solution (harness arithmetic), to find an exact flag at
// its threshold.
double sp_residual(int kk, const In* v, double scalar, double a, double b) {
  if (kk == 1) return nrm(rot(unit(V3of(v[0])), V3of(v[1]), a, V3of(v[2])) - V3of(v[3]));
  if (kk == 2) {
    const V3 q = V3of(v[2]);
    const V3 x = rot(unit(V3of(v[1])), q, b, V3of(v[3]));
    return nrm(rot(unit(V3of(v[0])), q, a, x) - V3of(v[4]));
  }
  if (kk == 3)
    return std::fabs(nrm(rot(unit(V3of(v[0])), V3of(v[1]), a, V3of(v[2])) - V3of(v[3])) - scalar);
  return std::fabs(dot(unit(V3of(v[2])), rot(unit(V3of(v[0])), V3of(v[1]), a, V3of(v[3]))) - scalar);
}

// An axis input (ω, ω₁, ω₂, h) whose norm is below 1e-150 (its squared norm underflows):
// the C++ library normalises it as x · (1/‖x‖), which is NaN or off by the rounding of a
// subnormal reciprocal, where the crate divides (fuzz/open-findings/README.md). Not
// compared unless MR_FUZZ_DIFF_TINY_AXES is set, until the C++ side divides too.
bool tiny_axis(int kk, const In* v) {
  static const bool compare_them = std::getenv("MR_FUZZ_DIFF_TINY_AXES") != nullptr;
  if (compare_them) return false;
  std::vector<int> axes = kk == 2 ? std::vector<int>{0, 1} : kk == 4 ? std::vector<int>{0, 2}
                                                                     : std::vector<int>{0};
  for (int i : axes) {
    const double n = std::max({std::fabs(v[i].block[0]), std::fabs(v[i].block[1]),
                               std::fabs(v[i].block[2])});
    if (n > 0 && n < 1e-150) return true;
  }
  return false;
}

double angdiff(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 2 * M_PI);
  return std::min(d, 2 * M_PI - d);
}

void compare_subproblem(const char* fn, int kk, const Ctx& c, const In* v, double scalar,
                        const SpResult& cr) {
  SpResult pr;
  std::string cat = "ok";
  try {
    arma::vec a[5];
    for (int i = 0; i < (kk == 2 ? 5 : 4); ++i) a[i] = V(v[i]);
    if (kk == 2) {
      mr::Subproblem2Solutions r = mr::Subproblem2(a[0], a[1], a[2], a[3], a[4]);
      pr.count = r.count;
      for (int i = 0; i < 2; ++i) pr.t1[i] = r.theta[i][0], pr.t2[i] = r.theta[i][1];
      pr.exact = r.exact, pr.continuum = r.continuum;
    } else {
      mr::SubproblemSolutions r = kk == 1   ? mr::Subproblem1(a[0], a[1], a[2], a[3])
                                  : kk == 3 ? mr::Subproblem3(a[0], a[1], a[2], a[3], scalar)
                                            : mr::Subproblem4(a[0], a[1], a[2], a[3], scalar);
      pr.count = r.count;
      for (int i = 0; i < 2; ++i) pr.t1[i] = r.theta[i];
      pr.exact = r.exact, pr.continuum = r.continuum;
    }
  } catch (const mr::dimension_mismatch&) {
    cat = "dimension_mismatch";
  } catch (const mr::invalid_value&) {
    cat = "invalid_argument";
  } catch (const std::exception& e) {
    cat = std::string("other exception (") + e.what() + ")";
  }
  if (excluded().count(fn) || tiny_axis(kk, v)) return;
  // Called only when the C ABI succeeded (the caller returns on its errors, compared here
  // through a C++ call that must then fail too: see compare_subproblem_error).
  const bool finite_small = !c.nonfinite && c.magnitude <= 1e6;
  SpKnife k = subproblem_knife(kk, v, scalar);
  if (cat != "ok") {
    if (k.structure) return;  // parallel axes at 1e-12
    difference(fn, "category ok (C ABI) vs " + cat.substr(0, 60) + " (C++)", "");
    return;
  }
  if (!finite_small) return;
  if (cr.count != pr.count || cr.continuum != pr.continuum) {
    if (k.structure) return;
    char b[160];
    std::snprintf(b, sizeof b, "C ABI %zu solutions (continuum %d) vs C++ %zu (continuum %d)",
                  cr.count, cr.continuum, pr.count, pr.continuum);
    difference(fn, "solution count or continuum", b);
    return;
  }
  if (cr.exact != pr.exact) {
    bool edge = k.structure;
    for (const SpResult* r : std::initializer_list<const SpResult*>{&cr, &pr})
      for (size_t i = 0; i < r->count; ++i)
        if (near(sp_residual(kk, v, scalar, r->t1[i], r->t2[i]), 1e-9 * k.s)) edge = true;
    if (!edge) {
      difference(fn, "exact flag", std::string("C ABI ") + (cr.exact ? "exact" : "not exact") +
                                       ", C++ " + (pr.exact ? "exact" : "not exact"));
      return;
    }
  }
  if (k.ill || k.structure) return;
  // The angle sets, modulo 2π, in any order.
  const double tol = 1e-7;
  auto pair_d = [&](size_t i, size_t j) {
    return std::max(angdiff(cr.t1[i], pr.t1[j]), angdiff(cr.t2[i], pr.t2[j]));
  };
  bool match = cr.count == 1 ? pair_d(0, 0) <= tol
                             : (pair_d(0, 0) <= tol && pair_d(1, 1) <= tol) ||
                                   (pair_d(0, 1) <= tol && pair_d(1, 0) <= tol);
  if (!match) {
    char b[240];
    std::snprintf(b, sizeof b, "C ABI (%.17g, %.17g | %.17g, %.17g) vs C++ (%.17g, %.17g | %.17g, %.17g)",
                  cr.t1[0], cr.t2[0], cr.t1[1], cr.t2[1], pr.t1[0], pr.t2[0], pr.t1[1], pr.t2[1]);
    difference(fn, "angles differ", b);
  }
}

// A C ABI failure: C++ must fail with the same category (parallel SP2 axes at the edge
// excepted).
void compare_subproblem_error(const char* fn, int kk, const In* v, double scalar, mr_status st) {
  std::string cat = "ok";
  try {
    arma::vec a[5];
    for (int i = 0; i < (kk == 2 ? 5 : 4); ++i) a[i] = V(v[i]);
    if (kk == 1) mr::Subproblem1(a[0], a[1], a[2], a[3]);
    else if (kk == 2) mr::Subproblem2(a[0], a[1], a[2], a[3], a[4]);
    else if (kk == 3) mr::Subproblem3(a[0], a[1], a[2], a[3], scalar);
    else mr::Subproblem4(a[0], a[1], a[2], a[3], scalar);
  } catch (const mr::dimension_mismatch&) {
    cat = "dimension_mismatch";
  } catch (const mr::invalid_value&) {
    cat = "invalid_argument";
  } catch (const std::exception& e) {
    cat = std::string("other exception (") + e.what() + ")";
  }
  if (excluded().count(fn) || tiny_axis(kk, v)) return;
  if (cat == category(st)) return;
  if (subproblem_knife(kk, v, scalar).structure) return;
  difference(fn, std::string("category ") + category(st) + " (C ABI) vs " + cat.substr(0, 60) + " (C++)",
             std::string("C ABI: ") + mr_last_error());
}
#endif
#if MR_FUZZ_DIFF
void compare_subproblem(const char* fn, int k, const Ctx& c, const In* v, double scalar,
                        const SpResult& cr);
struct AikCase {
  unsigned form = 0;
  std::vector<double> M, S, lower, upper, T, ref;
  size_t n = 0, rows = 6, cols = 6;
  bool lim_given = false, has_ref = false, within_only = false, family = false;
  double tol = 0;
};
void compare_analytic(const Ctx& c, const AikCase& k, mr_status st_new, unsigned cfam,
                      mr_status st_solve, const double* theta, const unsigned* flags,
                      size_t count);
#endif


// Code 56: IKinAnalytic. A mode byte: % 4 == 0 the raw bytes (a form byte % 3, a joint
// count, the 6×n screws and M: mostly uncovered chains, invalid_argument), 1-3 a covered
// family built from the bytes (family_chain; a form byte % 2, body screws = [Ad_M⁻¹]S).
// Then: a limits byte (bit 0: lower and upper follow as vectors of n, else ±∞), a
// tolerance byte (% 8: 0 the default 0, 1e-6, 1e-9, 1e-3, 1e-2, 1.00001e-2 (refused),
// −1e-6 (refused), a value), a target byte (bit 0: FK of 6 decoded angles, else 16 values
// made rigid when the mode byte of that fixed input is odd), a query byte (bit 0 a
// reference vector of n follows, bit 1 within_limits_only, bit 2 (fuzz_capi) the reference
// aliases theta_out, bit 3 clone the handle and free the original before solving), and in
// fuzz_capi an output byte (% 8: 0 capacity 8, 1 the size query NULL/NULL/0, 2 a capacity
// 1-7 from the next byte, 3 theta_out NULL with capacity 8, 4 flags_out NULL, 5 flags_out
// inside theta_out, 6 count_out NULL, 7 capacity 0 with both buffers) and a byte whose bit
// 0 passes solver_out NULL and bit 1 family_out NULL.
void run_analytic_ik(Ctx& c) {
  const uint8_t mode = c.src.u8();
  const unsigned kind = mode % 4;
  unsigned form;
  size_t n = 6;
  In s, m;
  std::vector<double> Sv, Mv;
  if (kind == 0) {
    form = c.src.u8() % 3;
    n = c.src.count();
    if (n > kMaxJoints) return;
    s = c.mat(6, n);
    m = c.fixed(16);
    // fuzz_diff: an odd mode byte makes M a rigid transform (rigid_frame), so that rigid
    // home frames, the only ones compared, do get fuzzed.
    if (in_diff_mode() && (m.mode & 1)) rigid_frame(m.block.get());
  } else {
    form = c.src.u8() % 2;
    family_chain(c, kind, Sv, Mv);
    if (form == 1) Sv = to_body(Sv, Mv);
    s = make_in(Sv, 6, 6);
    m = make_in(Mv, 16, 1);
    for (double x : Sv) (void)(std::isfinite(x) ? c.magnitude = std::max(c.magnitude, std::fabs(x)) : (c.nonfinite = true, 0.0));
    for (double x : Mv) (void)(std::isfinite(x) ? c.magnitude = std::max(c.magnitude, std::fabs(x)) : (c.nonfinite = true, 0.0));
  }
  const size_t nj = s.cols;
  const uint8_t limb = c.src.u8();
  In lo, up;
  if (limb & 1) {
    lo = c.vec(nj);
    up = c.vec(nj);
  } else {
    lo = make_in(std::vector<double>(nj, -INFINITY), nj, 1);
    up = make_in(std::vector<double>(nj, INFINITY), nj, 1);
  }
  const uint8_t tolb = c.src.u8() % 8;
  static const double kTol[] = {0.0, 1e-6, 1e-9, 1e-3, 1e-2, 1.00001e-2, -1e-6, 0.0};
  const double tol = tolb == 7 ? c.value() : kTol[tolb];
  const uint8_t tb = c.src.u8();
  In t;
  if (tb & 1) {
    std::vector<double> th(6);
    for (double& x : th) x = c.value();
    std::vector<double> T(16, kSentinel);
    mr_status fs = (form == 1 ? mr_fkin_body : mr_fkin_space)(
        m.block.get(), s.block.get(), 6, nj, th.data(), th.size(), T.data());
    if (fs != MR_STATUS_OK || nj != 6 || s.rows != 6) {
      T.assign(16, 0.0);
      T[0] = T[5] = T[10] = T[15] = 1.0;
    }
    t = make_in(T, 16, 1);
  } else {
    t = c.fixed(16);
    if (t.mode & 1) rigid_rotation(t.block.get(), 4);
  }
  const uint8_t qb = c.src.u8();
  In ref;
  const bool has_ref = qb & 1;
  if (has_ref) ref = c.vec(nj);
  const bool within_only = qb & 2;
  const bool ref_alias = !in_diff_mode() && (qb & 4) && has_ref;
  const bool do_clone = qb & 8;
  const uint8_t ob = in_diff_mode() ? 0 : c.src.u8() % 8;
  const uint8_t nb = in_diff_mode() ? 0 : c.src.u8();

  // The constructor (its own inputs' stated sizes: the reference's, decoded above, count
  // for the solve).
  c.huge_input = s.huge || lo.huge || up.huge;
  mr_analytic_ik_solver* h = kSentinelHandle;
  mr_status st = mr_analytic_ik_solver_new(form, m.ptr(), s.ptr(), s.srows, s.scols, lo.ptr(),
                                           lo.slen(), up.ptr(), up.slen(), tol,
                                           (nb & 1) ? nullptr : &h);
  check_contract("AnalyticIkSolver", c, st);
  if (st == MR_STATUS_OK && (nb & 1)) fail("AnalyticIkSolver", "succeeded with solver_out NULL");
  if (st != MR_STATUS_OK && std::getenv("MR_FUZZ_AIK_TRACE"))
    std::fprintf(stderr, "aik: kind %u form %u constructor %d: %s\n", kind, form, int(st), mr_last_error());
  if (st != MR_STATUS_OK) {
    if (h != kSentinelHandle) fail("AnalyticIkSolver", "a failing constructor wrote the handle");
#if MR_FUZZ_DIFF
    if (!(nb & 1)) {
      AikCase k;
      k.form = form;
      k.M.assign(m.block.get(), m.block.get() + m.len);
      k.S.assign(s.block.get(), s.block.get() + s.len);
      k.rows = s.rows;
      k.cols = s.cols;
      k.n = nj;
      k.lower.assign(lo.block.get(), lo.block.get() + lo.len);
      k.upper.assign(up.block.get(), up.block.get() + up.len);
      k.tol = tol;
      k.family = kind != 0;
      compare_analytic(c, k, st, 0, MR_STATUS_OK, nullptr, nullptr, 0);
    }
#endif
    mr_analytic_ik_solver_free(nullptr);
    return;
  }
  unsigned fam = 99;
  mr_status fs = mr_analytic_ik_solver_family(h, (nb & 2) ? nullptr : &fam);
  if ((nb & 2) ? fs != MR_STATUS_NULL_POINTER : (fs != MR_STATUS_OK || fam > 2))
    fail("AnalyticIkSolver", "mr_analytic_ik_solver_family");
  if (mr_analytic_ik_solver_family(nullptr, &fam) != MR_STATUS_NULL_POINTER)
    fail("AnalyticIkSolver", "mr_analytic_ik_solver_family(NULL)");
  if (do_clone) {
    mr_analytic_ik_solver* h2 = kSentinelHandle;
    if (mr_analytic_ik_solver_clone(h, &h2) != MR_STATUS_OK || h2 == kSentinelHandle ||
        h2 == nullptr)
      fail("AnalyticIkSolver", "mr_analytic_ik_solver_clone");
    if (mr_analytic_ik_solver_clone(h, nullptr) != MR_STATUS_NULL_POINTER ||
        mr_analytic_ik_solver_clone(nullptr, &h2) != MR_STATUS_NULL_POINTER)
      fail("AnalyticIkSolver", "mr_analytic_ik_solver_clone(NULL)");
    mr_analytic_ik_solver_free(h);
    h = h2;
  }

  // The solve's outputs.
  size_t cap = 8;
  Out th;
  th.needed = 48;
  th.cap = th.alloc = 48;
  // 12 doubles of slack: flags_out inside it (output byte 5) starts at most 55 doubles in
  // and holds at most 8 unsigned (4 doubles).
  th.base = th.p = c.alloc(48 + 12);
  th.alloc = 48 + 12;
  std::vector<unsigned> fl(8 + 1, 0xA5A5A5A5u);
  unsigned* flp = fl.data();
  size_t cnt = 0xDEAD, *cntp = &cnt;
  double* thp = th.p;
  bool overlap = false;
  switch (ob) {
    case 1: cap = 0, thp = nullptr, flp = nullptr; break;
    case 2: cap = 1 + c.src.u8() % 7; break;
    case 3: thp = nullptr; break;
    case 4: flp = nullptr; break;
    case 5: {
      const size_t off = c.src.u8() % 56;
      flp = reinterpret_cast<unsigned*>(th.base + off);
      overlap = off < 48;
      break;
    }
    case 6: cntp = nullptr; break;
    case 7: cap = 0; break;
    default: break;
  }
  const double* refp = ref.ptr();
  if (ref_alias && refp != nullptr && ref.len <= 48 && thp != nullptr) {
    std::copy(ref.block.get(), ref.block.get() + ref.len, th.base);
    refp = th.base;
  }
  std::vector<double> th_before(th.base, th.base + th.alloc);
  // Only the solve's own inputs count now (the constructor's were checked above).
  c.huge_input = ref.huge;
  c.overlap = overlap;
  c.outs.clear();
  st = mr_analytic_ik_solve(h, t.ptr(), refp, has_ref ? ref.slen() : 0, within_only, thp, flp,
                            cap, cntp);
  const char* fn = "AnalyticIkSolver::solve";
  if (std::getenv("MR_FUZZ_AIK_TRACE")) {
    std::fprintf(stderr, "aik: kind %u form %u family %u solve %d count %zu flags", kind, form,
                 fam, int(st), st == MR_STATUS_OK ? cnt : 0);
    for (size_t i = 0; st == MR_STATUS_OK && cap > 0 && i < cnt; ++i) std::fprintf(stderr, " %u", fl[i]);
    std::fprintf(stderr, "\n");
  }
  if (std::getenv("MR_FUZZ_AIK_DUMP")) {
    // The decoded case, every value round-trippable (%.17g, column-major as passed), to
    // rebuild it in a unit test.
    const auto dump = [](const char* name, const double* x, size_t len) {
      std::fprintf(stderr, "aik-dump %s [", name);
      for (size_t i = 0; x != nullptr && i < len; ++i)
        std::fprintf(stderr, "%s%.17g", i ? ", " : "", x[i]);
      std::fprintf(stderr, "]\n");
    };
    std::fprintf(stderr, "aik-dump form %u tol %.17g within_only %d has_ref %d\n", form, tol,
                 int(within_only), int(has_ref));
    dump("M", m.block.get(), m.len);
    dump("S", s.block.get(), s.len);
    dump("lower", lo.block.get(), lo.len);
    dump("upper", up.block.get(), up.len);
    dump("T", t.block.get(), 16);
    if (has_ref) dump("ref", ref.block.get(), ref.len);
    for (size_t k = 0; st == MR_STATUS_OK && cap > 0 && k < cnt; ++k) {
      std::fprintf(stderr, "aik-dump C ABI solution %zu flags %u:", k, fl[k]);
      for (size_t j = 0; j < 6; ++j) std::fprintf(stderr, " %.17g", th.base[6 * k + j]);
      std::fprintf(stderr, "\n");
    }
  }
  {
    int si = int(st);
    if (si < 0 || si > 6 || st == MR_STATUS_PANIC) fail(fn, std::string("status ") + mr_last_error());
    if ((st == MR_STATUS_OK) != (*mr_last_error() == '\0')) fail(fn, "message vs status");
    if (st != MR_STATUS_OK && std::strncmp(mr_last_error(), "AnalyticIkSolver", 16) != 0)
      fail(fn, std::string("message: ") + mr_last_error());
  }
  const bool ok = st == MR_STATUS_OK;
  if (ok && (c.overlap || c.huge_input)) fail(fn, "succeeded with overlapping outputs or a huge size");
  if (ok && cap > 0 && (thp == nullptr || flp == nullptr))
    fail(fn, "succeeded with a NULL output and a capacity");
  const bool ref_in_theta = refp == th.base;
  // Nothing written on failure, nothing past the count on success, nothing at all for a
  // size query.
  const size_t written = ok && cap > 0 ? 6 * cnt : 0;
  if (!ok || cap == 0) {
    if (cntp != nullptr && !ok && cnt != 0xDEAD) fail(fn, "a failing call wrote the count");
    for (size_t e = 0; e < th.alloc; ++e)
      if (!(th.base[e] == th_before[e] || (std::isnan(th.base[e]) && std::isnan(th_before[e]))))
        fail(fn, "a failing call (or a size query) wrote theta_out");
    if (flp == fl.data())
      for (unsigned f : fl)
        if (f != 0xA5A5A5A5u) fail(fn, "a failing call (or a size query) wrote flags_out");
  }
  if (st == MR_STATUS_BUFFER_TOO_SMALL) {
    if (cap == 0) fail(fn, "buffer_too_small with capacity 0");
    size_t need = 0;
    if (mr_analytic_ik_solve(h, t.ptr(), refp, has_ref ? ref.slen() : 0, within_only, nullptr,
                             nullptr, 0, &need) != MR_STATUS_OK || need <= cap)
      fail(fn, "buffer_too_small but the size query says it fits");
  }
  if (ok) {
    if (cntp == nullptr) fail(fn, "succeeded with count_out NULL");
    if (cnt > 8) fail(fn, "more than 8 solutions");
    if (cap > 0) {
      if (cnt > cap) fail(fn, "count beyond capacity");
      for (size_t e = written; e < th.alloc; ++e)
        if (!(ref_in_theta && e < ref.len) && !(ob == 5 && e >= 48) &&
            !(th.base[e] == th_before[e] || (std::isnan(th.base[e]) && std::isnan(th_before[e]))))
          fail(fn, "wrote theta_out past the count");
      if (flp == fl.data())
        for (size_t e = cnt; e < fl.size(); ++e)
          if (fl[e] != 0xA5A5A5A5u) fail(fn, "wrote flags_out past the count");
      // flags_out may sit inside theta_out's block (output byte 5, not overlapping).
      unsigned flk[8];
      std::memcpy(flk, flp, cnt * sizeof(unsigned));
      for (size_t k = 0; k < cnt; ++k) {
        const unsigned fk = flk[k];
        if (fk & ~7u) fail(fn, "unknown flag bits");
        if (within_only && !(fk & MR_AIK_WITHIN_LIMITS)) fail(fn, "within_limits_only kept one outside");
        for (size_t j = 0; j < 6; ++j) {
          const double x = th.base[6 * k + j];
          if (!std::isfinite(x)) {
            std::string all;
            for (size_t e = 0; e < 6; ++e) all += " " + std::to_string(th.base[6 * k + e]);
            fail(fn, "a non-finite joint value: solution " + std::to_string(k) + ":" + all +
                         " flags " + std::to_string(fk) + ", family " + std::to_string(fam));
          }
          if ((fk & MR_AIK_WITHIN_LIMITS) && (limb & 1) && lo.len == 6 && up.len == 6 &&
              !(x >= lo.block[j] - 1e-12 * (1 + std::fabs(x)) &&
                x <= up.block[j] + 1e-12 * (1 + std::fabs(x))))
            fail(fn, "flagged within_limits outside the limits");
        }
      }
    }
  }
#if MR_FUZZ_DIFF
  if (ob == 0 && !(nb & 1)) {
    AikCase k;
    k.form = form;
    k.M.assign(m.block.get(), m.block.get() + m.len);
    k.S.assign(s.block.get(), s.block.get() + s.len);
    k.rows = s.rows;
    k.cols = s.cols;
    k.n = nj;
    k.lower.assign(lo.block.get(), lo.block.get() + lo.len);
    k.upper.assign(up.block.get(), up.block.get() + up.len);
    k.tol = tol;
    k.family = kind != 0;
    k.lim_given = limb & 1;
    k.T.assign(t.block.get(), t.block.get() + 16);
    k.has_ref = has_ref;
    if (has_ref) k.ref.assign(ref.block.get(), ref.block.get() + ref.len);
    k.within_only = within_only;
    compare_analytic(c, k, MR_STATUS_OK, fam, st, th.base, fl.data(), ok ? cnt : 0);
  }
#endif
  mr_analytic_ik_solver_free(h);
}
#if MR_FUZZ_DIFF
struct CppAik {
  std::string cat = "ok";
  std::string what;  // the C++ exception's message
  int family = -1;
  std::vector<mr::AnalyticIkSolution> sols;
};

std::string g_cpp_what;
std::string cpp_category(const std::function<void()>& f) {
  g_cpp_what.clear();
  try {
    f();
  } catch (const mr::dimension_mismatch& e) {
    g_cpp_what = e.what();
    return "dimension_mismatch";
  } catch (const mr::invalid_value& e) {
    g_cpp_what = e.what();
    return "invalid_argument";
  } catch (const mr::singular_error& e) {
    g_cpp_what = e.what();
    return "singular";
  } catch (const std::exception& e) {
    g_cpp_what = e.what();
    return std::string("other exception (") + e.what() + ")";
  }
  return "ok";
}

// The C++ solver for the case, with detection tolerance `tol` (the C ABI's 0 is C++'s
// default 1e-6) and target T (solved only when `solve`).
CppAik cpp_aik(const AikCase& k, double tol, const std::vector<double>& T, bool solve) {
  CppAik r;
  std::unique_ptr<mr::AnalyticIkSolver> s;
  r.cat = cpp_category([&] {
    arma::mat M(const_cast<double*>(k.M.data()), 4, 4, false, true);
    arma::mat S(const_cast<double*>(k.S.data()), k.rows, k.cols);
    arma::vec lo(k.lower), up(k.upper);
    mr::AnalyticIkOptions o;
    o.detection_tolerance = tol == 0.0 ? 1e-6 : tol;
    s.reset(new mr::AnalyticIkSolver(k.form == 0 ? mr::IkForm::Space : mr::IkForm::Body, M, S,
                                     lo, up, o));
  });
  r.what = g_cpp_what;
  if (r.cat != "ok") return r;
  r.family = int(s->family());
  if (!solve) return r;
  r.cat = cpp_category([&] {
    mr::AnalyticIkQuery q;
    // The C ABI's reference_len 0 is "no reference" (an empty C++ reference would be a
    // dimension mismatch).
    if (k.has_ref && !k.ref.empty()) q.reference = arma::vec(k.ref);
    q.within_limits_only = k.within_only;
    r.sols = s->solve(arma::mat(const_cast<double*>(T.data()), 4, 4, false, true), q);
  });
  r.what = g_cpp_what;
  return r;
}

// T · exp of a small twist (ε·s in translation, ε in rotation, a fixed direction per `dir`).
std::vector<double> perturbed_target(const std::vector<double>& T, double eps, double s, int dir) {
  const V3 w = dir == 0 ? v3(0.6, -0.48, 0.64) : v3(-0.36, 0.8, 0.48);
  const V3 p = dir == 0 ? v3(-0.48, 0.6, 0.64) : v3(0.8, 0.36, -0.48);
  double R[9];
  rodrigues(eps * w, R);
  std::vector<double> out(T);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double x = 0;
      for (int l = 0; l < 3; ++l) x += T[i + 4 * l] * R[3 * l + j];
      out[i + 4 * j] = x;
    }
    out[12 + i] = T[12 + i] + eps * s * (i == 0 ? p.x : i == 1 ? p.y : p.z);
  }
  return out;
}

double turn_diff(double a, double b, double turn) {
  double d = std::fmod(std::fabs(a - b), turn);
  return std::min(d, turn - d);
}

// Each solution of `a` has one of `b` within tol (modulo a turn per joint), and the
// flags of the matched pair agree (flags compared when `flags`). Returns the largest
// matched distance (∞ when one has no match).
double match_sets(const std::vector<std::array<double, 6>>& a, const std::vector<unsigned>& fa,
                  const std::vector<std::array<double, 6>>& b, const std::vector<unsigned>& fb,
                  const double* turn, double tol, bool flags, bool* flag_diff) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    double best = INFINITY;
    size_t bj = 0;
    for (size_t j = 0; j < b.size(); ++j) {
      double d = 0;
      for (int e = 0; e < 6; ++e) d = std::max(d, turn_diff(a[i][e], b[j][e], turn[e]));
      if (d < best) best = d, bj = j;
    }
    worst = std::max(worst, best);
    if (flags && best <= tol && fa[i] != fb[bj] && flag_diff) *flag_diff = true;
  }
  return worst;
}

std::vector<std::array<double, 6>> sol_angles(const CppAik& r) {
  std::vector<std::array<double, 6>> v;
  for (const auto& s : r.sols) v.push_back(s.theta);
  return v;
}
std::vector<unsigned> sol_flags(const CppAik& r) {
  std::vector<unsigned> v;
  for (const auto& s : r.sols)
    v.push_back((s.exact ? 1u : 0u) | (s.continuum ? 2u : 0u) | (s.within_limits ? 4u : 0u));
  return v;
}

// Whether C++'s answer keeps its structure (count and flags) under target perturbations
// of `eps` (two directions, both signs): false means the target sits within reach of a
// threshold, where the two backends may rightly differ.
bool stable_structure(const AikCase& k, const CppAik& base, double eps, double s) {
  const std::vector<unsigned> f0 = sol_flags(base);
  for (int dir = 0; dir < 2; ++dir)
    for (double sg : {1.0, -1.0}) {
      CppAik r = cpp_aik(k, k.tol, perturbed_target(k.T, sg * eps, s, dir), true);
      if (r.cat != base.cat || r.sols.size() != base.sols.size()) return false;
      std::vector<unsigned> f = sol_flags(r);
      std::vector<unsigned> a = f0, b = f;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a != b) return false;
    }
  return true;
}

// The largest component of SPEC §9's error from FK(θ) to T (rotation and position, C++
// arithmetic; NaN when it cannot be computed).
double fk_error(const AikCase& k, const std::array<double, 6>& th) {
  try {
    arma::mat M(const_cast<double*>(k.M.data()), 4, 4), S(const_cast<double*>(k.S.data()), 6, 6);
    arma::vec t(th.data(), 6);
    const arma::mat F = k.form == 0 ? mr::FKinSpace(M, S, t) : mr::FKinBody(M, S, t);
    const arma::mat T(const_cast<double*>(k.T.data()), 4, 4);
    // SPEC §9's error: the rotation log(R_T R_Fᵀ) (space frame) and p_T − p_F.
    const arma::mat Re = T.submat(0, 0, 2, 2) * F.submat(0, 0, 2, 2).t();
    const double w = arma::abs(mr::so3ToVec(mr::MatrixLog3(Re))).max();
    const double v = arma::abs(T.submat(0, 3, 2, 3) - F.submat(0, 3, 2, 3)).max();
    return std::max(w, v);
  } catch (const std::exception&) {
    return NAN;
  }
}

void compare_analytic(const Ctx& c, const AikCase& k, mr_status st_new, unsigned cfam,
                      mr_status st_solve, const double* theta, const unsigned* flags,
                      size_t count) {
  const char* fn = "IKinAnalytic";
  if (excluded().count(fn)) return;
  // A screw axis below 1e-150 (not zero): the C++ library's x · (1/‖x‖) again (tiny_axis).
  if (!std::getenv("MR_FUZZ_DIFF_TINY_AXES") && k.rows == 6)
    for (size_t j = 0; j < k.cols; ++j) {
      const double a = std::max({std::fabs(k.S[6 * j]), std::fabs(k.S[6 * j + 1]),
                                 std::fabs(k.S[6 * j + 2])});
      if (a > 0 && a < 1e-150) return;
    }
  if (k.form > 1) return;  // C++ cannot state another form
  // A home frame M that is not a rigid transform (to 1e-9, bottom row (0, 0, 0, 1)): the
  // solver inverts it and (body form) takes [Ad_M] of the screws as for a rigid one, so the
  // two backends need not agree on what it means (as for the dynamics' Mlist frames).
  if (k.M.size() == 16 && !(rotation_or_nonfinite(k.M.data(), 4) && rigid_bottom_row(k.M.data())))
    return;
  const bool solve = st_new == MR_STATUS_OK;
  CppAik r = cpp_aik(k, k.tol, k.T, solve && st_solve != MR_STATUS_BUFFER_TOO_SMALL);
  // The constructor's outcome and the family. The detection compares deviations with τ:
  // a chain within a factor of 100 of it (C++'s verdict changes between τ/100 and 100τ) may
  // rightly be detected differently. The deviations themselves carry rounding of ~1e-15·s
  // (axes that meet exactly in one order of operations are 1e-15·s apart in another), so
  // the upper end of the window is at least 1e-12: under a tolerance far below rounding
  // (a subnormal τ) the verdict on axes that meet up to rounding is rounding's.
  auto detection_edge = [&]() {
    const double t = k.tol == 0.0 ? 1e-6 : k.tol;
    if (!(t > 0 && t <= 1e-2)) return false;
    CppAik lo = cpp_aik(k, t / 100, k.T, false),
           hi = cpp_aik(k, std::min(1e-2, std::max(t * 100, 1e-12)), k.T, false);
    return lo.cat != hi.cat || lo.family != hi.family;
  };
  const std::string cnew = solve ? "ok" : category(st_new);
  const std::string pnew = solve ? (r.family >= 0 ? "ok" : r.cat) : r.cat;
  if (cnew != pnew) {
    if (c.magnitude > 1e100 || detection_edge()) return;
    difference(fn, "constructor category " + cnew + " (C ABI) vs " + pnew.substr(0, 60) + " (C++)",
               std::string("C ABI: ") + (solve ? "(constructed)" : mr_last_error()) +
                   "; C++: " + r.what);
    return;
  }
  if (!solve) return;
  if (int(cfam) != r.family) {
    if (c.magnitude > 1e100 || detection_edge()) return;
    difference(fn, "family", std::to_string(cfam) + " (C ABI) vs " + std::to_string(r.family) + " (C++)");
    return;
  }
  if (st_solve == MR_STATUS_BUFFER_TOO_SMALL) return;
  const std::string cs = category(st_solve);
  if (cs != r.cat) {
    // A target at the rigidity test's threshold (§9's rule) may rightly go either way.
    const bool edge = !stable_structure(k, r, 1e-7, 1.0);
    if (edge || c.magnitude > 1e100) return;
    difference(fn, "solve category " + cs + " (C ABI) vs " + r.cat.substr(0, 60) + " (C++)",
               std::string("C ABI: ") + mr_last_error() + "; C++: " + r.what);
    return;
  }
  if (st_solve != MR_STATUS_OK) return;
  // Every joint value C++ returns is finite (SPEC §11.3), whatever the inputs' magnitude
  // (the C ABI's are checked in run_analytic_ik).
  for (size_t i = 0; i < r.sols.size(); ++i)
    for (double x : r.sols[i].theta)
      if (!std::isfinite(x)) {
        std::string all;
        for (double y : r.sols[i].theta) all += " " + std::to_string(y);
        difference(fn, "a non-finite joint value (C++)",
                   "C++ solution " + std::to_string(i) + ":" + all);
        return;
      }
  if (c.nonfinite || c.magnitude > 1e3) return;
  const double s = chain_scale(k.form == 0 ? k.S.data() : k.S.data(), k.n, k.M.data());
  double turn[6];
  for (int e = 0; e < 6; ++e) {
    const double nw = std::sqrt(k.S[6 * e] * k.S[6 * e] + k.S[6 * e + 1] * k.S[6 * e + 1] +
                                k.S[6 * e + 2] * k.S[6 * e + 2]);
    turn[e] = 2 * M_PI / nw;
  }
  if (std::getenv("MR_FUZZ_AIK_TRACE")) {
    std::fprintf(stderr, "aik: C++ family %d, %zu solutions:", r.family, r.sols.size());
    for (const auto& x : r.sols)
      std::fprintf(stderr, " [%g %g %g %g %g %g e%d c%d w%d]", x.theta[0], x.theta[1], x.theta[2],
                   x.theta[3], x.theta[4], x.theta[5], x.exact, x.continuum, x.within_limits);
    std::fprintf(stderr, "\n");
  }
  if (std::getenv("MR_FUZZ_AIK_DUMP"))
    for (size_t i = 0; i < r.sols.size(); ++i) {
      std::fprintf(stderr, "aik-dump C++ solution %zu flags %u:", i, sol_flags(r)[i]);
      for (double x : r.sols[i].theta) std::fprintf(stderr, " %.17g", x);
      std::fprintf(stderr, "\n");
    }
  std::vector<std::array<double, 6>> ca(count);
  std::vector<unsigned> cf(flags, flags + count);
  for (size_t i = 0; i < count; ++i)
    for (int e = 0; e < 6; ++e) ca[i][e] = theta[6 * i + e];
  const auto pa = sol_angles(r);
  const auto pf = sol_flags(r);
  // A solution flagged exact meets the target within 1e-9·s (SPEC §11.3 step 2): checked
  // with C++'s FK for both backends' solutions, with a factor 2 of slack (the error is
  // recomputed in another order of operations, which moves it by rounding, ~1e-15·s, only).
  for (int side = 0; side < 2; ++side) {
    const auto& set = side == 0 ? ca : pa;
    const auto& fs = side == 0 ? cf : pf;
    for (size_t i = 0; i < set.size(); ++i) {
      const double e = fk_error(k, set[i]);
      if ((fs[i] & 1) && e > 2e-9 * s) {
        char b[200];
        std::snprintf(b, sizeof b, "%s solution %zu: FK error %g (s = %g)",
                      side == 0 ? "C ABI" : "C++", i, e, s);
        difference(fn, "an exact solution misses the target", b);
        return;
      }
    }
  }
  const double tol = 1e-9 * s;
  bool fdiff = false;
  const double d1 = match_sets(ca, cf, pa, pf, turn, tol, true, &fdiff);
  const double d2 = match_sets(pa, pf, ca, cf, turn, tol, true, &fdiff);
  if (count == pa.size() && d1 <= tol && d2 <= tol && !fdiff) return;
  // A difference: accepted at a knife edge (C++'s count or flags change when the target
  // moves by 1e-7·s, a factor 100 beyond the 1e-9·s thresholds), or for angles that the
  // target determines only loosely (C++'s own answer moves, under a 1e-12 perturbation,
  // by at least a hundredth of the difference).
  if (!stable_structure(k, r, 1e-7, s)) return;
  // The refinement's own threshold (SPEC §11.3 step 1: an error above 1e-6·s is an
  // unreachable branch, returned unrefined): a solution whose FK error is within a factor
  // of 100 of it may be refined in one backend and not in the other.
  for (const auto* set : std::initializer_list<const std::vector<std::array<double, 6>>*>{&ca, &pa})
    for (const auto& th : *set) {
      const double e = fk_error(k, th);
      if (!(e < 1e-8 * s) && !(e > 1e-4 * s)) return;
    }
  // within_limits at a limit's knife edge: a joint within rounding (1e-12·(1 + |θ|)) of a
  // finite limit is inside or outside by the last bits of the wrap's arithmetic (the crate
  // pulls a value a hair outside a bound back onto it, C++ leaves it), e.g.
  // fuzz/regressions/diff/IKinAnalytic-within-limits-count-1-vs-0: limits [−0, −0] and a
  // continuum's free θ₄ = 5e-324 taken from the reference. Such a flag, and with
  // within_limits_only the count, may differ. C++'s solutions are looked at without the
  // filter (the C ABI's are those it returned).
  if ((count != pa.size() || fdiff) && k.lim_given && k.lower.size() == 6 && k.upper.size() == 6) {
    AikCase all = k;
    all.within_only = false;
    const CppAik ra = cpp_aik(all, k.tol, k.T, true);
    auto at_edge = [&](const std::array<double, 6>& th) {
      for (int e = 0; e < 6; ++e)
        for (double lim : {k.lower[e], k.upper[e]})
          if (std::isfinite(lim) && std::fabs(th[e] - lim) <= 1e-12 * (1 + std::fabs(th[e])))
            return true;
      return false;
    };
    bool edge = false;
    for (const auto& th : ca) edge = edge || at_edge(th);
    for (const auto& x : ra.sols) edge = edge || at_edge(x.theta);
    if (edge) {
      // Only the within_limits bit may differ: the sets must match otherwise.
      bool other = false;
      const std::vector<unsigned> fa = sol_flags(ra);
      for (size_t i = 0; i < ca.size(); ++i) {
        bool found = false;
        for (size_t j = 0; j < ra.sols.size() && !found; ++j) {
          double d = 0;
          for (int e = 0; e < 6; ++e) d = std::max(d, turn_diff(ca[i][e], ra.sols[j].theta[e], turn[e]));
          found = d <= tol && (cf[i] & 3u) == (fa[j] & 3u);
        }
        if (!found) other = true;
      }
      if (!other) return;
    }
  }
  char b[300];
  if (count != pa.size() || fdiff) {
    std::string cfs, pfs;
    for (unsigned f : cf) cfs += std::to_string(f) + " ";
    for (unsigned f : pf) pfs += std::to_string(f) + " ";
    std::snprintf(b, sizeof b, "C ABI %zu solutions (flags %s) vs C++ %zu (flags %s); match %g / %g",
                  count, cfs.c_str(), pa.size(), pfs.c_str(), d1, d2);
    difference(fn, count != pa.size() ? "solution count" : "solution flags", b);
    return;
  }
  // Two solutions flagged exact need only meet the target within 1e-9·s each: on a chain
  // that fits its family only within τ (refined by Gauss–Newton, which stops anywhere below
  // that), they may differ by that error over the Jacobian's conditioning. Accepted when
  // every exact one of both sets meets the target (2e-9·s in C++'s arithmetic) and they
  // still match within 1e-5.
  {
    bool all_meet = true;
    for (int side = 0; side < 2 && all_meet; ++side) {
      const auto& set = side == 0 ? ca : pa;
      const auto& fs = side == 0 ? cf : pf;
      for (size_t i = 0; i < set.size() && all_meet; ++i)
        if ((fs[i] & 1) && !(fk_error(k, set[i]) <= 2e-9 * s)) all_meet = false;
    }
    if (all_meet && std::max(d1, d2) <= 1e-5) return;
  }
  double moved = 0;
  for (int dir = 0; dir < 2; ++dir) {
    CppAik p = cpp_aik(k, k.tol, perturbed_target(k.T, 1e-12, s, dir), true);
    if (p.cat != "ok" || p.sols.size() != r.sols.size()) return;
    moved = std::max(moved, match_sets(pa, pf, sol_angles(p), sol_flags(p), turn, INFINITY, false, nullptr));
  }
  const double d = std::max(d1, d2);
  if (d <= 100 * moved) return;
  double ec = 0, ep = 0;
  for (const auto& th : ca) ec = std::max(ec, fk_error(k, th));
  for (const auto& th : pa) ep = std::max(ep, fk_error(k, th));
  std::snprintf(b, sizeof b,
                "solutions differ by %g (tol %g; C++ moves %g under a 1e-12 perturbation; "
                "largest FK error C ABI %g, C++ %g)",
                d, tol, moved, ec, ep);
  difference(fn, "solution angles", b);
}
#endif

// The functions, in the order of capi/tests/functions.txt (the reference's 47, then the five
// derivatives), then the boundary functions (code 52); the first byte modulo
// kFunctionCodes picks one.
constexpr unsigned kFunctionCodes = 58;
int run(Ctx& c, unsigned which) {
  mr_status st = MR_STATUS_OK;
  switch (which) {
#define CHECK_CALL(fn) check_contract(fn, c, st)
    case 0: {  // NearZero
      double z = c.value();
      bool b, nul;
      bool* p = c.flag(b, nul);
      st = mr_near_zero(z, p);
      CHECK_CALL("NearZero");
      if (st == MR_STATUS_OK) {
        Out o;
        double* d = c.alloc(1);
        *d = b ? 1.0 : 0.0;
        o.p = o.base = d;
        o.needed = 1;
        DIFF("NearZero", {&o}, mr::NearZero(z));
      }
      break;
    }
    case 1: {  // Normalize
      size_t n = c.src.count();
      if (n > kMaxRows) return 0;
      In v = c.vec(n);
      Out o;
      c.out(o, v.len);
      st = mr_normalize(v.ptr(), v.slen(), o.p, o.cap);
      CHECK_CALL("Normalize");
      DIFF("Normalize", {&o}, mr::Normalize(V(v)));
      break;
    }
#define FIXED1(id, name, cfn, nin, nout, cppexpr)  \
    case id: {                                     \
      In a = c.fixed(nin);                         \
      Out o;                                       \
      c.fixed_out(o, nout);                        \
      st = cfn(a.ptr(), o.p);                      \
      CHECK_CALL(name);                            \
      DIFF(name, {&o}, cppexpr);                   \
      break;                                       \
    }
    FIXED1(2, "RotInv", mr_rot_inv, 9, 9, mr::RotInv(A3(a)))
    FIXED1(3, "VecToso3", mr_vec_to_so3, 3, 9, mr::VecToso3(V(a)))
    FIXED1(4, "so3ToVec", mr_so3_to_vec, 9, 3, mr::so3ToVec(A3(a)))
    case 5: {  // AxisAng3
      In a = c.fixed(3);
      Out o, t;
      c.fixed_out(o, 3);
      double* tp = c.scalar(t);
      if (!in_diff_mode() && c.src.u8() % 8 == 7) {  // theta inside the axis buffer
        tp = o.base + (c.src.u8() % 3);
        c.overlap = o.p != nullptr;
        c.outs.pop_back();
      }
      st = mr_axis_ang3(a.ptr(), o.p, tp);
      CHECK_CALL("AxisAng3");
      DIFF("AxisAng3", (std::vector<const Out*>{&o, &t}), mr::AxisAng3(V(a)));
      break;
    }
    FIXED1(6, "MatrixExp3", mr_matrix_exp3, 9, 9, mr::MatrixExp3(A3(a)))
    case 7:
    case 17: {  // MatrixLog3, MatrixLog6
      bool se3 = which == 17;
      size_t ld = se3 ? 4 : 3;
      In a = c.fixed(se3 ? 16 : 9);
      // fuzz_diff: an odd mode byte makes the rotation block a rotation (rigid_rotation).
      if (in_diff_mode() && (a.mode & 1)) rigid_rotation(a.block.get(), ld);
      Out o;
      c.fixed_out(o, se3 ? 16 : 9);
      st = se3 ? mr_matrix_log6(a.ptr(), o.p) : mr_matrix_log3(a.ptr(), o.p);
      const char* name = se3 ? "MatrixLog6" : "MatrixLog3";
      CHECK_CALL(name);
      // The logarithm is compared on SO(3) (and for non-finite input, §6 rule 6); off it the
      // backends' closed forms (§6 rule 5) part, and fixtures pin their values instead.
      if (rotation_or_nonfinite(a.block.get(), ld)) {
        if (se3) DIFF(name, {&o}, mr::MatrixLog6(A4(a)));
        else DIFF(name, {&o}, mr::MatrixLog3(A3(a)));
      }
      break;
    }
    case 8: {  // RpToTrans
      In r = c.fixed(9), p = c.fixed(3);
      Out o;
      c.fixed_out(o, 16);
      st = mr_rp_to_trans(r.ptr(), p.ptr(), o.p);
      CHECK_CALL("RpToTrans");
      DIFF("RpToTrans", {&o}, mr::RpToTrans(A3(r), V(p)));
      break;
    }
    case 9: {  // TransToRp
      In t = c.fixed(16);
      Out r, p;
      c.fixed_out(r, 9);
      c.fixed_out(p, 3);
      if (!in_diff_mode() && c.src.u8() % 8 == 7) {  // p inside (or next to) R's buffer
        size_t off = c.src.u8() % 10;
        c.outs.pop_back();
        c.outs.pop_back();
        r.base = r.p = c.alloc(off + 3 > 9 ? off + 3 : 9);
        r.alloc = off + 3 > 9 ? off + 3 : 9;
        p.p = p.base = r.base + off;
        p.alloc = 0;
        c.outs.push_back(&r);
        c.overlap = off < 9;
      }
      st = mr_trans_to_rp(t.ptr(), r.p, p.p);
      CHECK_CALL("TransToRp");
      DIFF("TransToRp", (std::vector<const Out*>{&r, &p}), mr::TransToRp(A4(t)));
      break;
    }
    FIXED1(10, "TransInv", mr_trans_inv, 16, 16, mr::TransInv(A4(a)))
    FIXED1(11, "VecTose3", mr_vec_to_se3, 6, 16, mr::VecTose3(V(a)))
    FIXED1(12, "se3ToVec", mr_se3_to_vec, 16, 6, mr::se3ToVec(A4(a)))
    FIXED1(13, "Adjoint", mr_adjoint, 16, 36, mr::Adjoint(A4(a)))
    case 14: {  // ScrewToAxis
      In q = c.fixed(3), s = c.fixed(3);
      double h = c.value();
      Out o;
      c.fixed_out(o, 6);
      st = mr_screw_to_axis(q.ptr(), s.ptr(), h, o.p);
      CHECK_CALL("ScrewToAxis");
      DIFF("ScrewToAxis", {&o}, mr::ScrewToAxis(V(q), V(s), h));
      break;
    }
    case 15: {  // AxisAng6
      In a = c.fixed(6);
      Out o, t;
      c.fixed_out(o, 6);
      double* tp = c.scalar(t);
      if (!in_diff_mode() && c.src.u8() % 8 == 7) {
        tp = o.base + (c.src.u8() % 6);
        c.overlap = o.p != nullptr;
        c.outs.pop_back();
      }
      st = mr_axis_ang6(a.ptr(), o.p, tp);
      CHECK_CALL("AxisAng6");
      DIFF("AxisAng6", (std::vector<const Out*>{&o, &t}), mr::AxisAng6(V(a)));
      break;
    }
    FIXED1(16, "MatrixExp6", mr_matrix_exp6, 16, 16, mr::MatrixExp6(A4(a)))
    case 18:
    case 19: {  // ProjectToSO3, ProjectToSE3
      bool se3 = which == 19;
      In a = c.fixed(se3 ? 16 : 9);
      Out o;
      c.fixed_out(o, se3 ? 16 : 9);
      st = se3 ? mr_project_to_se3(a.ptr(), o.p) : mr_project_to_so3(a.ptr(), o.p);
      const char* name = se3 ? "ProjectToSE3" : "ProjectToSO3";
      CHECK_CALL(name);
#if MR_FUZZ_DIFF
      // The projection is U·Vᵀ of an SVD (the last column of U negated when det < 0): unique
      // only when the 3×3 block's singular values are apart from each other and from 0.
      if (projection_is_unique(a.block.get(), se3 ? 4 : 3)) {
        if (se3) DIFF(name, {&o}, mr::ProjectToSE3(A4(a)));
        else DIFF(name, {&o}, mr::ProjectToSO3(A3(a)));
      }
#endif
      break;
    }
    FIXED1(20, "DistanceToSO3", mr_distance_to_so3, 9, 1, mr::DistanceToSO3(A3(a)))
    FIXED1(21, "DistanceToSE3", mr_distance_to_se3, 16, 1, mr::DistanceToSE3(A4(a)))
    case 22:
    case 23: {  // TestIfSO3, TestIfSE3
      bool se3 = which == 23;
      In a = c.fixed(se3 ? 16 : 9);
      bool b, nul;
      bool* p = c.flag(b, nul);
      st = se3 ? mr_test_if_se3(a.ptr(), p) : mr_test_if_so3(a.ptr(), p);
      const char* name = se3 ? "TestIfSE3" : "TestIfSO3";
      CHECK_CALL(name);
      if (st == MR_STATUS_OK) {
        Out o;
        o.p = o.base = c.alloc(1);
        *o.p = b ? 1.0 : 0.0;
        o.needed = 1;
        DIFF(name, {&o}, se3 ? mr::TestIfSE3(A4(a)) : mr::TestIfSO3(A3(a)));
      }
      break;
    }
    case 24:
    case 25: {  // FKinBody, FKinSpace
      bool space = which == 25;
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In m = c.fixed(16);
      In s = c.mat(6, n);
      In th = c.vec(n);
      Out o;
      c.fixed_out(o, 16);
      st = (space ? mr_fkin_space : mr_fkin_body)(m.ptr(), s.ptr(), s.srows, s.scols, th.ptr(),
                                                  th.slen(), o.p);
      const char* name = space ? "FKinSpace" : "FKinBody";
      CHECK_CALL(name);
      DIFF(name, {&o}, space ? mr::FKinSpace(A4(m), A(s), V(th)) : mr::FKinBody(A4(m), A(s), V(th)));
      break;
    }
    case 26:
    case 27: {  // JacobianBody, JacobianSpace
      bool space = which == 27;
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In s = c.mat(6, n);
      In th = c.vec(n);
      Out o;
      c.out(o, 6 * s.cols);
      st = (space ? mr_jacobian_space : mr_jacobian_body)(s.ptr(), s.srows, s.scols, th.ptr(),
                                                          th.slen(), o.p, o.cap);
      const char* name = space ? "JacobianSpace" : "JacobianBody";
      CHECK_CALL(name);
      DIFF(name, {&o}, space ? mr::JacobianSpace(A(s), V(th)) : mr::JacobianBody(A(s), V(th)));
      break;
    }
    case 28:
    case 29: {  // IKinBody, IKinSpace
      bool space = which == 29;
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In s = c.mat(6, n);
      In m = c.fixed(16), t = c.fixed(16);
      if (in_diff_mode() && (m.mode & 1)) rigid_rotation(m.block.get(), 4);
      if (in_diff_mode() && (t.mode & 1)) rigid_rotation(t.block.get(), 4);
      In th0 = c.vec(n);
      double eomg = c.value(), ev = c.value();
      Out o, okout;
      c.out(o, s.cols);
      bool ok, nul;
      bool* okp = c.flag(ok, nul);
      if (!in_diff_mode() && o.alloc > 0 && o.p != nullptr && c.src.u8() % 8 == 7) {
        size_t off = c.src.u8() % (8 * o.alloc);
        okp = reinterpret_cast<bool*>(o.base) + off;
        c.overlap = off < 8 * o.needed;
      }
      st = (space ? mr_ikin_space : mr_ikin_body)(s.ptr(), s.srows, s.scols, m.ptr(), t.ptr(),
                                                  th0.ptr(), th0.slen(), eomg, ev, o.p, o.cap, okp);
      const char* name = space ? "IKinSpace" : "IKinBody";
      CHECK_CALL(name);
      if (st == MR_STATUS_OK) {
        okout.p = okout.base = c.alloc(1);
        *okout.p = (okp != nullptr && *okp) ? 1.0 : 0.0;
        okout.needed = 1;
      }
#if MR_FUZZ_DIFF
      // Newton–Raphson amplifies rounding differences wherever the Jacobian is near
      // singular or the start is far, so the two backends' iterates may part: outputs that
      // differ are accepted when either backend did not converge, or when both converged
      // and each answer solves the task (ik_solves) or has an FK that rounding decides
      // (fk_determined); the outcome (ok or the error category)
      // is always compared, and equal answers are never questioned.
      auto ik_accept = [&](const Flat& r) {
        bool c_ok = st == MR_STATUS_OK && okout.p != nullptr && *okout.p == 1.0;
        bool cpp_ok = r.size() == 2 && r[1].size() == 1 && r[1][0] == 1.0;
        if (!(c_ok && cpp_ok)) return true;
        arma::vec c_th(o.p, o.needed), cpp_th(r[0]);
        if (!fk_determined(A(s), c_th, eomg, ev) || !fk_determined(A(s), cpp_th, eomg, ev))
          return true;
        return ik_solves(space, A(s), A4(m), A4(t), c_th, eomg, ev) &&
               ik_solves(space, A(s), A4(m), A4(t), cpp_th, eomg, ev);
      };
      // The error twist is a logarithm (compared on SE(3) only, as MatrixLog6 is).
      if (rotation_or_nonfinite(m.block.get(), 4) && rotation_or_nonfinite(t.block.get(), 4) &&
          rigid_bottom_row(m.block.get()) && rigid_bottom_row(t.block.get()))
      compare(name, c, st, {&o, &okout},
              [&]() -> Flat {
                return F(space ? mr::IKinSpace(A(s), A4(m), A4(t), V(th0), eomg, ev)
                               : mr::IKinBody(A(s), A4(m), A4(t), V(th0), eomg, ev));
              },
              ik_accept);
#endif
      break;
    }
    FIXED1(30, "ad", mr_ad, 6, 36, mr::ad(V(a)))
    case 31:
    case 32:
    case 33:
    case 34:
    case 35:
    case 36: {  // InverseDynamics, MassMatrix, VelQuadraticForces, GravityForces,
                // EndEffectorForces, ForwardDynamics
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In th = c.vec(n);
      In dth = (which == 31 || which == 33 || which == 36) ? c.vec(n) : In{};
      In third = (which == 31 || which == 36) ? c.vec(n) : In{};  // ddthetalist / taulist
      In g = (which == 31 || which == 34 || which == 36) ? c.fixed(3) : In{};
      In ftip = (which == 31 || which == 35 || which == 36) ? c.fixed(6) : In{};
      In ml = c.frames(n + 1);
      In gl = c.list(6, n);
      In s = c.mat(6, n);
      Out o;
      c.out(o, which == 32 ? s.cols * s.cols : s.cols);
      const char* name = "";
      switch (which) {
        case 31:
          name = "InverseDynamics";
          st = mr_inverse_dynamics(th.ptr(), th.slen(), dth.ptr(), dth.slen(), third.ptr(),
                                   third.slen(), g.ptr(), ftip.ptr(), ml.ptr(), ml.scols,
                                   gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols, o.p, o.cap);
          break;
        case 32:
          name = "MassMatrix";
          st = mr_mass_matrix(th.ptr(), th.slen(), ml.ptr(), ml.scols, gl.ptr(), gl.scols,
                              s.ptr(), s.srows, s.scols, o.p, o.cap);
          break;
        case 33:
          name = "VelQuadraticForces";
          st = mr_vel_quadratic_forces(th.ptr(), th.slen(), dth.ptr(), dth.slen(), ml.ptr(),
                                       ml.scols, gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols,
                                       o.p, o.cap);
          break;
        case 34:
          name = "GravityForces";
          st = mr_gravity_forces(th.ptr(), th.slen(), g.ptr(), ml.ptr(), ml.scols, gl.ptr(),
                                 gl.scols, s.ptr(), s.srows, s.scols, o.p, o.cap);
          break;
        case 35:
          name = "EndEffectorForces";
          st = mr_end_effector_forces(th.ptr(), th.slen(), ftip.ptr(), ml.ptr(), ml.scols,
                                      gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols, o.p, o.cap);
          break;
        default:
          name = "ForwardDynamics";
          st = mr_forward_dynamics(th.ptr(), th.slen(), dth.ptr(), dth.slen(), third.ptr(),
                                   third.slen(), g.ptr(), ftip.ptr(), ml.ptr(), ml.scols,
                                   gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols, o.p, o.cap);
          break;
      }
      // A frame or inertia list whose stated row count is not 16/36 is not expressible in
      // the C ABI (the rows are implied): such inputs only test the C++ side's shape checks,
      // so they are not compared.
      bool comparable = ml.rows == 16 && gl.rows == 36;
      CHECK_CALL(name);
#if MR_FUZZ_DIFF
      if (comparable) {
        auto M = L(ml, 4);
        auto G = L(gl, 6);
        switch (which) {
          case 31: DIFF(name, {&o}, mr::InverseDynamics(V(th), V(dth), V(third), V(g), V(ftip), M, G, A(s))); break;
          case 32: DIFF(name, {&o}, mr::MassMatrix(V(th), M, G, A(s))); break;
          case 33: DIFF(name, {&o}, mr::VelQuadraticForces(V(th), V(dth), M, G, A(s))); break;
          case 34: DIFF(name, {&o}, mr::GravityForces(V(th), V(g), M, G, A(s))); break;
          case 35: DIFF(name, {&o}, mr::EndEffectorForces(V(th), V(ftip), M, G, A(s))); break;
          default: DIFF(name, {&o}, mr::ForwardDynamics(V(th), V(dth), V(third), V(g), V(ftip), M, G, A(s))); break;
        }
      }
#else
      (void)comparable;
#endif
      break;
    }
    case 37: {  // EulerStep
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In th = c.vec(n), dth = c.vec(n), ddth = c.vec(n);
      double dt = c.value();
      Out a, b;
      c.out2(a, th.len, b, th.len);
      st = mr_euler_step(th.ptr(), th.slen(), dth.ptr(), dth.slen(), ddth.ptr(), ddth.slen(), dt,
                         a.p, a.cap, b.p, b.cap);
      CHECK_CALL("EulerStep");
      DIFF("EulerStep", (std::vector<const Out*>{&a, &b}), mr::EulerStep(V(th), V(dth), V(ddth), dt));
      break;
    }
    case 38: {  // InverseDynamicsTrajectory
      size_t n = c.src.count(), rows = c.src.count();
      if (n > kMaxJoints || rows > kMaxRows) return 0;
      In th = c.mat(rows, n), dth = c.mat(rows, n), ddth = c.mat(rows, n);
      In g = c.fixed(3);
      In ft = c.mat(rows, 6);
      In ml = c.frames(n + 1), gl = c.list(6, n), s = c.mat(6, n);
      Out o;
      c.out(o, th.rows * s.cols);
      st = mr_inverse_dynamics_trajectory(th.ptr(), th.srows, th.scols, dth.ptr(), dth.srows,
                                          dth.scols, ddth.ptr(), ddth.srows, ddth.scols, g.ptr(),
                                          ft.ptr(), ft.srows, ft.scols, ml.ptr(), ml.scols,
                                          gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols, o.p,
                                          o.cap);
      CHECK_CALL("InverseDynamicsTrajectory");
      if (ml.rows == 16 && gl.rows == 36)
        DIFF("InverseDynamicsTrajectory", {&o},
             mr::InverseDynamicsTrajectory(A(th), A(dth), A(ddth), V(g), A(ft), L(ml, 4), L(gl, 6), A(s)));
      break;
    }
    case 39: {  // ForwardDynamicsTrajectory
      size_t n = c.src.count(), rows = c.src.count();
      if (n > kMaxJoints || rows > kMaxRows) return 0;
      In th = c.vec(n), dth = c.vec(n);
      In tau = c.mat(rows, n);
      In g = c.fixed(3);
      In ft = c.mat(rows, 6);
      In ml = c.frames(n + 1), gl = c.list(6, n), s = c.mat(6, n);
      double dt = c.value();
      uint64_t int_res = c.src.count();
      // Bounded work in the harness too: at most 20000 Euler steps of ForwardDynamics.
      if (int_res <= 1000000 && int_res * std::max<size_t>(rows, 1) > 20000) return 0;
      Out a, b;
      c.out2(a, tau.rows * s.cols, b, tau.rows * s.cols);
      st = mr_forward_dynamics_trajectory(th.ptr(), th.slen(), dth.ptr(), dth.slen(), tau.ptr(),
                                          tau.srows, tau.scols, g.ptr(), ft.ptr(), ft.srows,
                                          ft.scols, ml.ptr(), ml.scols, gl.ptr(), gl.scols,
                                          s.ptr(), s.srows, s.scols, dt, size_t(int_res), a.p,
                                          a.cap, b.p, b.cap);
      CHECK_CALL("ForwardDynamicsTrajectory");
#if MR_FUZZ_DIFF
      if (ml.rows == 16 && gl.rows == 36 && fits_int(int_res))
        compare("ForwardDynamicsTrajectory", c, st, {&a, &b},
                [&]() -> Flat {
                  return F(mr::ForwardDynamicsTrajectory(V(th), V(dth), A(tau), V(g), A(ft),
                                                         L(ml, 4), L(gl, 6), A(s), dt,
                                                         int(int_res)));
                },
                [&](const Flat& r) {
                  return sensitive(c, r, [&]() -> Flat {
                    return F(mr::ForwardDynamicsTrajectory(nudged(V(th)), nudged(V(dth)), A(tau),
                                                           V(g), A(ft), L(ml, 4), L(gl, 6), A(s),
                                                           dt, int(int_res)));
                  });
                });
#endif
      break;
    }
    case 40:
    case 41: {  // CubicTimeScaling, QuinticTimeScaling
      double tf = c.value(), t = c.value();
      Out o;
      double* p = c.scalar(o);
      bool quintic = which == 41;
      st = quintic ? mr_quintic_time_scaling(tf, t, p) : mr_cubic_time_scaling(tf, t, p);
      const char* name = quintic ? "QuinticTimeScaling" : "CubicTimeScaling";
      CHECK_CALL(name);
      DIFF(name, {&o}, quintic ? mr::QuinticTimeScaling(tf, t) : mr::CubicTimeScaling(tf, t));
      break;
    }
    case 42: {  // JointTrajectory
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In a = c.vec(n), b = c.vec(n);
      double tf = c.value();
      uint64_t steps = c.src.count(), method = c.src.count();
      uint64_t needed = (steps <= kMaxOut && a.len <= kMaxOut) ? steps * a.len : kMaxOut + 1;
      Out o;
      c.out(o, size_t(std::min<uint64_t>(needed, kMaxOut)));
      if (needed > kMaxOut) o.needed = size_t(-1);
      st = mr_joint_trajectory(a.ptr(), a.slen(), b.ptr(), b.slen(), tf, size_t(steps),
                               unsigned(method), o.p, o.cap);
      CHECK_CALL("JointTrajectory");
      if (needed <= kMaxOut && fits_int(steps) && fits_int(method))
        DIFF("JointTrajectory", {&o}, mr::JointTrajectory(V(a), V(b), tf, int(steps), int(method)));
      break;
    }
    case 43:
    case 44: {  // ScrewTrajectory, CartesianTrajectory
      bool cart = which == 44;
      In a = c.fixed(16), b = c.fixed(16);
      if (in_diff_mode() && (a.mode & 1)) rigid_rotation(a.block.get(), 4);
      if (in_diff_mode() && (b.mode & 1)) rigid_rotation(b.block.get(), 4);
      double tf = c.value();
      uint64_t steps = c.src.count(), method = c.src.count();
      uint64_t needed = steps <= kMaxOut / 16 ? steps * 16 : kMaxOut + 1;
      Out o;
      c.out(o, size_t(std::min<uint64_t>(needed, kMaxOut)));
      st = (cart ? mr_cartesian_trajectory : mr_screw_trajectory)(
          a.ptr(), b.ptr(), tf, size_t(steps), unsigned(method), o.p, o.cap);
      const char* name = cart ? "CartesianTrajectory" : "ScrewTrajectory";
      CHECK_CALL(name);
      // Both take a logarithm of the rotation from start to end: compared for frames in
      // SE(3) (a rotation, and the bottom row (0, 0, 0, 1), which the C ABI multiplies
      // through as the reference's 4×4 products do and the C++ library takes as given).
      if (needed <= kMaxOut && fits_int(steps) && fits_int(method) &&
          rotation_or_nonfinite(a.block.get(), 4) && rotation_or_nonfinite(b.block.get(), 4) &&
          rigid_bottom_row(a.block.get()) && rigid_bottom_row(b.block.get()))
        DIFF(name, {&o},
             cart ? mr::CartesianTrajectory(A4(a), A4(b), tf, int(steps), int(method))
                  : mr::ScrewTrajectory(A4(a), A4(b), tf, int(steps), int(method)));
      break;
    }
    case 45: {  // ComputedTorque
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In th = c.vec(n), dth = c.vec(n), ei = c.vec(n);
      In g = c.fixed(3);
      In ml = c.frames(n + 1), gl = c.list(6, n), s = c.mat(6, n);
      In thd = c.vec(n), dthd = c.vec(n), ddthd = c.vec(n);
      double kp = c.value(), ki = c.value(), kd = c.value();
      Out o;
      c.out(o, s.cols);
      st = mr_computed_torque(th.ptr(), th.slen(), dth.ptr(), dth.slen(), ei.ptr(), ei.slen(),
                              g.ptr(), ml.ptr(), ml.scols, gl.ptr(), gl.scols, s.ptr(), s.srows,
                              s.scols, thd.ptr(), thd.slen(), dthd.ptr(), dthd.slen(),
                              ddthd.ptr(), ddthd.slen(), kp, ki, kd, o.p, o.cap);
      CHECK_CALL("ComputedTorque");
      if (ml.rows == 16 && gl.rows == 36)
        DIFF("ComputedTorque", {&o},
             mr::ComputedTorque(V(th), V(dth), V(ei), V(g), L(ml, 4), L(gl, 6), A(s), V(thd),
                                V(dthd), V(ddthd), kp, ki, kd));
      break;
    }
    case 46: {  // SimulateControl
      size_t n = c.src.count(), rows = c.src.count();
      if (n > kMaxJoints || rows > kMaxRows) return 0;
      In th = c.vec(n), dth = c.vec(n);
      In g = c.fixed(3);
      In ft = c.mat(rows, 6);
      In ml = c.frames(n + 1), gl = c.list(6, n), s = c.mat(6, n);
      In thd = c.mat(rows, n), dthd = c.mat(rows, n), ddthd = c.mat(rows, n);
      In gt = c.fixed(3);
      In mtl = c.frames(n + 1), gtl = c.list(6, n);
      double kp = c.value(), ki = c.value(), kd = c.value(), dt = c.value();
      uint64_t int_res = c.src.count();
      if (int_res <= 1000000 && int_res * std::max<size_t>(rows, 1) > 20000) return 0;
      Out a, b;
      c.out2(a, thd.rows * s.cols, b, thd.rows * s.cols);
      st = mr_simulate_control(th.ptr(), th.slen(), dth.ptr(), dth.slen(), g.ptr(), ft.ptr(),
                               ft.srows, ft.scols, ml.ptr(), ml.scols, gl.ptr(), gl.scols, s.ptr(),
                               s.srows, s.scols, thd.ptr(), thd.srows, thd.scols, dthd.ptr(),
                               dthd.srows, dthd.scols, ddthd.ptr(), ddthd.srows, ddthd.scols,
                               gt.ptr(), mtl.ptr(), mtl.scols, gtl.ptr(), gtl.scols, kp, ki, kd,
                               dt, size_t(int_res), a.p, a.cap, b.p, b.cap);
      CHECK_CALL("SimulateControl");
#if MR_FUZZ_DIFF
      if (ml.rows == 16 && gl.rows == 36 && mtl.rows == 16 && gtl.rows == 36 && fits_int(int_res))
        compare("SimulateControl", c, st, {&a, &b},
                [&]() -> Flat {
                  return F(mr::SimulateControl(V(th), V(dth), V(g), A(ft), L(ml, 4), L(gl, 6),
                                               A(s), A(thd), A(dthd), A(ddthd), V(gt), L(mtl, 4),
                                               L(gtl, 6), kp, ki, kd, dt, int(int_res)));
                },
                [&](const Flat& r) {
                  return sensitive(c, r, [&]() -> Flat {
                    return F(mr::SimulateControl(nudged(V(th)), nudged(V(dth)), V(g), A(ft),
                                                 L(ml, 4), L(gl, 6), A(s), A(thd), A(dthd),
                                                 A(ddthd), V(gt), L(mtl, 4), L(gtl, 6), kp, ki,
                                                 kd, dt, int(int_res)));
                  });
                });
#endif
      break;
    }
    case 47: {  // InverseDynamicsDerivatives
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In th = c.vec(n), dth = c.vec(n), ddth = c.vec(n);
      In g = c.fixed(3), ftip = c.fixed(6);
      In ml = c.frames(n + 1), gl = c.list(6, n), s = c.mat(6, n);
      Out a, b;
      c.out2(a, s.cols * s.cols, b, s.cols * s.cols);
      st = mr_inverse_dynamics_derivatives(th.ptr(), th.slen(), dth.ptr(), dth.slen(), ddth.ptr(),
                                           ddth.slen(), g.ptr(), ftip.ptr(), ml.ptr(), ml.scols,
                                           gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols, a.p,
                                           a.cap, b.p, b.cap);
      CHECK_CALL("InverseDynamicsDerivatives");
      if (ml.rows == 16 && gl.rows == 36)
        DIFF("InverseDynamicsDerivatives", (std::vector<const Out*>{&a, &b}),
             mr::InverseDynamicsDerivatives(V(th), V(dth), V(ddth), V(g), V(ftip), L(ml, 4),
                                            L(gl, 6), A(s)));
      break;
    }
    case 48:
    case 49: {  // ForwardDynamicsDerivatives, EulerStepDerivatives
      const bool step = which == 49;
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In th = c.vec(n), dth = c.vec(n), tau = c.vec(n);
      In g = c.fixed(3), ftip = c.fixed(6);
      In ml = c.frames(n + 1), gl = c.list(6, n), s = c.mat(6, n);
      const size_t k = s.cols;
      if (step) {
        double dt = c.value();
        Out a, b;
        c.out2(a, 4 * k * k, b, 2 * k * k);
        st = mr_euler_step_derivatives(th.ptr(), th.slen(), dth.ptr(), dth.slen(), tau.ptr(),
                                       tau.slen(), g.ptr(), ftip.ptr(), ml.ptr(), ml.scols,
                                       gl.ptr(), gl.scols, s.ptr(), s.srows, s.scols, dt, a.p,
                                       a.cap, b.p, b.cap);
        CHECK_CALL("EulerStepDerivatives");
        if (ml.rows == 16 && gl.rows == 36)
          DIFF("EulerStepDerivatives", (std::vector<const Out*>{&a, &b}),
               mr::EulerStepDerivatives(V(th), V(dth), V(tau), V(g), V(ftip), L(ml, 4), L(gl, 6),
                                        A(s), dt));
      } else {
        Out a, b, m;
        c.out(a, k * k);
        c.out(b, k * k);
        c.out(m, k * k);
        st = mr_forward_dynamics_derivatives(th.ptr(), th.slen(), dth.ptr(), dth.slen(),
                                             tau.ptr(), tau.slen(), g.ptr(), ftip.ptr(), ml.ptr(),
                                             ml.scols, gl.ptr(), gl.scols, s.ptr(), s.srows,
                                             s.scols, a.p, a.cap, b.p, b.cap, m.p, m.cap);
        CHECK_CALL("ForwardDynamicsDerivatives");
        if (ml.rows == 16 && gl.rows == 36)
          DIFF("ForwardDynamicsDerivatives", (std::vector<const Out*>{&a, &b, &m}),
               mr::ForwardDynamicsDerivatives(V(th), V(dth), V(tau), V(g), V(ftip), L(ml, 4),
                                              L(gl, 6), A(s)));
      }
      break;
    }
    case 50:
    case 51: {  // JacobianSpaceDot, JacobianBodyDot
      const bool space = which == 50;
      size_t n = c.src.count();
      if (n > kMaxJoints) return 0;
      In s = c.mat(6, n);
      In th = c.vec(n), dth = c.vec(n);
      Out o;
      c.out(o, 6 * s.cols);
      st = (space ? mr_jacobian_space_dot : mr_jacobian_body_dot)(
          s.ptr(), s.srows, s.scols, th.ptr(), th.slen(), dth.ptr(), dth.slen(), o.p, o.cap);
      const char* name = space ? "JacobianSpaceDot" : "JacobianBodyDot";
      CHECK_CALL(name);
      DIFF(name, {&o},
           space ? mr::JacobianSpaceDot(A(s), V(th), V(dth)) : mr::JacobianBodyDot(A(s), V(th), V(dth)));
      break;
    }
    // --- The analytic IK (docs/SPEC.md §11), codes 52-56 -------------------------------
    case 52:
    case 53:
    case 54:
    case 55: {  // Subproblem1, Subproblem2, Subproblem3, Subproblem4
      const int k = int(which) - 51;
      const char* name = kSubproblemNames[k - 1];
      // The vectors in the C ABI's argument order; SP3's δ and SP4's d after them.
      const int nvec = (k == 2) ? 5 : 4;
      In v[5];
      for (int i = 0; i < nvec; ++i) v[i] = c.fixed(3);
      const double scalar = (k == 3 || k == 4) ? c.value() : 0.0;
      // The result struct lives in a sentinel-filled block of doubles (so check_contract
      // sees whether a failing call wrote it); fuzz_capi may pass NULL instead.
      Out o;
      c.fixed_out(o, k == 2 ? kSp2Doubles : kSp1Doubles);
      void* outp = o.p;
      switch (k) {
        case 1: st = mr_subproblem1(v[0].ptr(), v[1].ptr(), v[2].ptr(), v[3].ptr(),
                                    static_cast<mr_subproblem_solutions*>(outp)); break;
        case 2: st = mr_subproblem2(v[0].ptr(), v[1].ptr(), v[2].ptr(), v[3].ptr(), v[4].ptr(),
                                    static_cast<mr_subproblem2_solutions*>(outp)); break;
        case 3: st = mr_subproblem3(v[0].ptr(), v[1].ptr(), v[2].ptr(), v[3].ptr(), scalar,
                                    static_cast<mr_subproblem_solutions*>(outp)); break;
        default: st = mr_subproblem4(v[0].ptr(), v[1].ptr(), v[2].ptr(), v[3].ptr(), scalar,
                                     static_cast<mr_subproblem_solutions*>(outp)); break;
      }
      CHECK_CALL(name);
#if MR_FUZZ_DIFF
      if (st != MR_STATUS_OK) compare_subproblem_error(name, k, v, scalar, st);
#endif
      if (st != MR_STATUS_OK) break;
      SpResult cr = sp_from_c(k, outp);
      check_sp_result(name, cr);
#if MR_FUZZ_DIFF
      compare_subproblem(name, k, c, v, scalar, cr);
#endif
      break;
    }
    case 56: {  // IKinAnalytic: mr_analytic_ik_solver_new + mr_analytic_ik_solve
      run_analytic_ik(c);
      return 0;
    }
    default: {  // the boundary functions: any status value, any message capacity
      int s = int(c.src.raw64() & 0xffffffffu);
      const char* str = mr_status_str(s);
      if (str == nullptr) fail("mr_status_str", "NULL");
      if ((s < 0 || s > 6) && std::strcmp(str, "unknown status") != 0)
        fail("mr_status_str", "out-of-range value " + std::to_string(s));
      char buf[64];
      size_t cap = c.src.u8() % 65;
      std::memset(buf, 'x', sizeof buf);
      size_t len = mr_last_error_message(cap ? buf : nullptr, cap);
      if (len != std::strlen(mr_last_error())) fail("mr_last_error_message", "length");
      if (cap > 0 && buf[std::min(len, cap - 1)] != '\0') fail("mr_last_error_message", "terminator");
      return 0;
    }
  }
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
#if MR_FUZZ_DIFF
  g_data = data;
  g_size = size;
#endif
  Ctx c(data + 1, size - 1);
  return run(c, data[0] % kFunctionCodes);
}
