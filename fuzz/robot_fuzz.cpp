// libFuzzer targets for the URDF importers and the robust IK solver (fuzz/README.md,
// "The robot targets").
//
// One source, two targets:
//
//  * fuzz_robot (MR_FUZZ_DIFF == 0): the C ABI alone, its Rust static library built with
//    sanitizer coverage. Byte 0 picks the mode:
//      - even: a URDF document through mr_robot_from_urdf (or mr_robot_from_urdf_opts with
//        the inertia option where the header has it). A successful import must give a robot
//        every accessor of which works, whose numbers are all finite, whose limits are
//        ordered, and from which a model can be built; a failing one writes nothing and
//        leaves a message starting "RobotFromURDF:".
//      - odd: mr_ik_options, a chain, limits, a target and a guess through mr_ik_solver_new
//        and mr_ik_solve. Options are fuzzed field by field (struct_size, the tolerance kind,
//        budgets such as 1e19 or 1e300 seconds). Every call ends with a known status, never
//        MR_STATUS_PANIC; a failing one writes nothing; a solved θ lies within the limits.
//  * fuzz_robot_diff (MR_FUZZ_DIFF == 1): the same inputs through the C++ library too (its
//    tinyxml2 importer and its IkSolver) against the C ABI (the Rust importer and solver):
//    the same acceptance and error category, and for an imported robot the same names,
//    types, limits and matrices (to 1e-9 relative). Options the C++ API cannot state (a
//    wrong struct_size, an unknown tolerance kind) are not compared.
//
// Every run is bounded: documents are cut at FUZZ_MAX_LEN by libFuzzer, a solve runs with
// an iteration cap of at most kMaxIkIterations whatever budget the input states.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "input.hpp"
#include "modern_robotics.h"

#if MR_FUZZ_DIFF
#include <armadillo>

#include "modern_robotics/modern_robotics.hpp"
#endif

namespace {

constexpr double kSentinel = -12345.678;
constexpr size_t kMaxIkJoints = 8;
constexpr unsigned long long kMaxIkIterations = 300;
// The address an output handle holds before a call: a failing call must leave it there.
char sentinel_byte;
template <class T>
T* sentinel_handle() {
  return reinterpret_cast<T*>(&sentinel_byte);
}

const double kSpecial[] = {0.0,    -0.0,    1.0,    -1.0,  std::numeric_limits<double>::quiet_NaN(),
                           INFINITY, -INFINITY, 1e308, 1e-308, 5e-324,
                           1e19,   1e300,   1e10,   86400.0, 86400.000001,
                           1e-5,   1e-12,   3.141592653589793, -3.141592653589793,
                           6.283185307179586, 0.005, 0.5, 2.0, 1e-300,
                           std::numeric_limits<double>::max(), 1e160, 0.1, -1e-6,
                           1e6,    -2.5,    1.5707963267948966, 9.2e9};

[[noreturn]] void fail(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "FINDING: %s%s%s\n", what, detail.empty() ? "" : ": ", detail.c_str());
  std::abort();
}

// MR_FUZZ_ROBOT_TRACE=1: print each call's outcome to stderr (to see what an input reaches).
bool tracing() {
  static const bool on = std::getenv("MR_FUZZ_ROBOT_TRACE") != nullptr;
  return on;
}

bool known_status(int s) { return s >= MR_STATUS_OK && s <= MR_STATUS_PANIC; }

void check_status(int s, const char* fn) {
  if (!known_status(s)) fail("unknown status", fn);
  if (s == MR_STATUS_PANIC) fail("panic across the C ABI", std::string(fn) + ": " + mr_last_error());
}

// The byte stream (fuzz/input.hpp), decoding special values from kSpecial.
struct Src : mr_fuzz::Input {
  Src(const uint8_t* p, size_t n) : mr_fuzz::Input(p, n, kSpecial) {}
};

bool finite_all(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// ---------------------------------------------------------------------------------------
// The URDF mode.

struct Imported {
  size_t n = 0;
  std::string name, base, tip;
  std::vector<std::string> joints;
  std::vector<int> types;
  std::vector<double> m, slist, blist, mlist, glist, lower, upper, velocity, effort;
};

std::string robot_string(const mr_robot* r, int which, size_t joint = 0) {
  size_t len = 0;
  int s = which == 0   ? mr_robot_name(r, nullptr, 0, &len)
          : which == 1 ? mr_robot_base(r, nullptr, 0, &len)
          : which == 2 ? mr_robot_tip(r, nullptr, 0, &len)
                       : mr_robot_joint_name(r, joint, nullptr, 0, &len);
  check_status(s, "mr_robot_* (length)");
  if (s != MR_STATUS_OK) fail("string length of an imported robot", mr_last_error());
  std::vector<char> buf(len + 1, 'X');
  size_t len2 = 0;
  s = which == 0   ? mr_robot_name(r, buf.data(), buf.size(), &len2)
      : which == 1 ? mr_robot_base(r, buf.data(), buf.size(), &len2)
      : which == 2 ? mr_robot_tip(r, buf.data(), buf.size(), &len2)
                   : mr_robot_joint_name(r, joint, buf.data(), buf.size(), &len2);
  check_status(s, "mr_robot_* (copy)");
  if (s != MR_STATUS_OK || len2 != len || buf[len] != '\0') fail("string copy of an imported robot");
  return std::string(buf.data(), len);
}

std::vector<double> robot_doubles(const mr_robot* r, int which, size_t count) {
  std::vector<double> out(count, kSentinel);
  int s = which == 0   ? mr_robot_m(r, out.data(), count)
          : which == 1 ? mr_robot_slist(r, out.data(), count)
          : which == 2 ? mr_robot_blist(r, out.data(), count)
          : which == 3 ? mr_robot_mlist(r, out.data(), count)
                       : mr_robot_glist(r, out.data(), count);
  check_status(s, "mr_robot_<matrix>");
  if (s != MR_STATUS_OK) fail("matrix accessor of an imported robot", mr_last_error());
  if (count > 0) {
    // One double short must be refused, and write nothing.
    std::vector<double> small(count - 1, kSentinel);
    int t = which == 0   ? mr_robot_m(r, small.data(), count - 1)
            : which == 1 ? mr_robot_slist(r, small.data(), count - 1)
            : which == 2 ? mr_robot_blist(r, small.data(), count - 1)
            : which == 3 ? mr_robot_mlist(r, small.data(), count - 1)
                         : mr_robot_glist(r, small.data(), count - 1);
    check_status(t, "mr_robot_<matrix> short");
    if (t != MR_STATUS_BUFFER_TOO_SMALL) fail("a short buffer accepted");
    for (double x : small)
      if (x != kSentinel) fail("a refused call wrote its output");
  }
  return out;
}

// mr_robot_analytic_ik_solver on an imported robot (docs/SPEC.md §11.4): most robots are
// not a 6R chain of a covered family (invalid_argument, the handle untouched, a message
// naming AnalyticIkSolver); a covered one gives a handle whose family is known, whose
// clone solves like it, and which finds at least one solution, every one finite, for the
// home pose M (FK at θ = 0, a reachable target).
void analytic_of_robot(const mr_robot* r, const Imported& im) {
  mr_analytic_ik_solver* const sentinel = sentinel_handle<mr_analytic_ik_solver>();
  mr_analytic_ik_solver* h = sentinel;
  if (mr_robot_analytic_ik_solver(r, 0.0, nullptr) != MR_STATUS_NULL_POINTER)
    fail("mr_robot_analytic_ik_solver with solver_out NULL");
  if (mr_robot_analytic_ik_solver(nullptr, 0.0, &h) != MR_STATUS_NULL_POINTER || h != sentinel)
    fail("mr_robot_analytic_ik_solver of NULL");
  if (mr_robot_analytic_ik_solver(r, -1.0, &h) != MR_STATUS_INVALID_ARGUMENT || h != sentinel)
    fail("mr_robot_analytic_ik_solver accepted a negative tolerance");
  int s = mr_robot_analytic_ik_solver(r, 0.0, &h);
  check_status(s, "mr_robot_analytic_ik_solver");
  if (tracing())
    std::fprintf(stderr, "analytic: %s %s\n", mr_status_str(s), s ? mr_last_error() : "");
  if (s != MR_STATUS_OK) {
    if (h != sentinel) fail("a failing mr_robot_analytic_ik_solver wrote its output");
    if (s != MR_STATUS_INVALID_ARGUMENT)
      fail("mr_robot_analytic_ik_solver failed outside invalid_argument", mr_status_str(s));
    if (std::strncmp(mr_last_error(), "AnalyticIkSolver", 16) != 0)
      fail("message does not name AnalyticIkSolver", mr_last_error());
    return;
  }
  if (h == sentinel || h == nullptr || im.n != 6) fail("mr_robot_analytic_ik_solver: the handle");
  unsigned fam = 99;
  if (mr_analytic_ik_solver_family(h, &fam) != MR_STATUS_OK || fam > 2)
    fail("mr_analytic_ik_solver_family");
  mr_analytic_ik_solver* c = sentinel;
  if (mr_analytic_ik_solver_clone(h, &c) != MR_STATUS_OK || c == sentinel)
    fail("mr_analytic_ik_solver_clone");
  mr_analytic_ik_solver_free(h);
  size_t count = 99;
  if (mr_analytic_ik_solve(c, im.m.data(), nullptr, 0, false, nullptr, nullptr, 0, &count) !=
          MR_STATUS_OK ||
      count == 0 || count > MR_AIK_MAX_SOLUTIONS)
    fail("mr_analytic_ik_solve size query at the home pose", mr_last_error());
  std::vector<double> theta(6 * MR_AIK_MAX_SOLUTIONS, kSentinel);
  std::vector<unsigned> flags(MR_AIK_MAX_SOLUTIONS, 0xA5A5A5A5u);
  size_t got = 99;
  if (count > 1 && mr_analytic_ik_solve(c, im.m.data(), nullptr, 0, false, theta.data(),
                                        flags.data(), count - 1, &got) !=
                       MR_STATUS_BUFFER_TOO_SMALL)
    fail("mr_analytic_ik_solve: a capacity below the count not refused");
  if (got != 99 || theta[0] != kSentinel || flags[0] != 0xA5A5A5A5u)
    fail("a refused mr_analytic_ik_solve wrote an output");
  if (mr_analytic_ik_solve(c, im.m.data(), nullptr, 0, false, theta.data(), flags.data(),
                           MR_AIK_MAX_SOLUTIONS, &got) != MR_STATUS_OK ||
      got != count)
    fail("mr_analytic_ik_solve at the home pose", mr_last_error());
  for (size_t k = 0; k < 6 * got; ++k)
    if (!std::isfinite(theta[k])) fail("mr_analytic_ik_solve: a non-finite joint value");
  for (size_t k = got; k < MR_AIK_MAX_SOLUTIONS; ++k)
    if (flags[k] != 0xA5A5A5A5u || theta[6 * k] != kSentinel)
      fail("mr_analytic_ik_solve wrote past the count");
  mr_analytic_ik_solver_free(c);
  mr_analytic_ik_solver_free(nullptr);
}

Imported read_robot(const mr_robot* r) {
  Imported im;
  check_status(mr_robot_dof(r, &im.n), "mr_robot_dof");
  const size_t n = im.n;
  im.name = robot_string(r, 0);
  im.base = robot_string(r, 1);
  im.tip = robot_string(r, 2);
  for (size_t j = 0; j < n; ++j) im.joints.push_back(robot_string(r, 3, j));
  im.m = robot_doubles(r, 0, 16);
  im.slist = robot_doubles(r, 1, 6 * n);
  im.blist = robot_doubles(r, 2, 6 * n);
  im.mlist = robot_doubles(r, 3, 16 * (n + 1));
  im.glist = robot_doubles(r, 4, 36 * n);
  im.lower.assign(n, kSentinel);
  im.upper.assign(n, kSentinel);
  im.velocity.assign(n, kSentinel);
  im.effort.assign(n, kSentinel);
  int s = mr_robot_limits(r, im.lower.data(), im.upper.data(), im.velocity.data(),
                          im.effort.data(), n);
  check_status(s, "mr_robot_limits");
  if (s != MR_STATUS_OK) fail("mr_robot_limits", mr_last_error());
  std::vector<mr_joint_type> types(n);
  s = mr_robot_types(r, types.data(), n);
  check_status(s, "mr_robot_types");
  if (s != MR_STATUS_OK) fail("mr_robot_types", mr_last_error());
  for (auto t : types) {
    int v = int(t);
    if (v < 0 || v > 2) fail("joint type out of the enum");
    im.types.push_back(v);
  }
  for (const auto* v : {&im.m, &im.slist, &im.blist, &im.mlist, &im.glist})
    if (!finite_all(*v)) fail("an imported robot holds a NaN or an infinity");
  for (size_t j = 0; j < n; ++j) {
    if (std::isnan(im.lower[j]) || std::isnan(im.upper[j]) || im.lower[j] > im.upper[j])
      fail("imported limits not ordered");
    if (!(im.velocity[j] >= 0) || !(im.effort[j] >= 0)) fail("negative velocity or effort limit");
  }
  mr_model* model = sentinel_handle<mr_model>();
  s = mr_robot_model(r, &model);
  check_status(s, "mr_robot_model");
  if (s != MR_STATUS_OK) fail("mr_robot_model of an imported robot", mr_last_error());
  mr_model_free(model);
  analytic_of_robot(r, im);
  return im;
}

#if MR_FUZZ_DIFF
bool near(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= 1e-9 * (1.0 + std::fabs(a) + std::fabs(b));
}

void compare_list(const char* what, const std::vector<double>& c, const std::vector<double>& cpp) {
  if (c.size() != cpp.size()) fail("C++ vs C ABI: size", what);
  for (size_t k = 0; k < c.size(); ++k)
    if (!near(c[k], cpp[k]))
      fail("C++ vs C ABI: value", std::string(what) + "[" + std::to_string(k) + "] " +
                                      std::to_string(c[k]) + " vs " + std::to_string(cpp[k]));
}

std::vector<double> flat(const arma::mat& m) { return std::vector<double>(m.begin(), m.end()); }
std::vector<double> flat(const std::vector<arma::mat>& ms) {
  std::vector<double> v;
  for (const auto& m : ms) v.insert(v.end(), m.begin(), m.end());
  return v;
}

void compare_robot(const Imported& c, const mr::Robot& r) {
  if (c.n != r.dof()) fail("C++ vs C ABI: dof");
  if (c.name != r.name || c.base != r.base || c.tip != r.tip) fail("C++ vs C ABI: names");
  for (size_t j = 0; j < c.n; ++j) {
    if (c.joints[j] != r.joints[j]) fail("C++ vs C ABI: joint name");
    if (c.types[j] != int(r.types[j])) fail("C++ vs C ABI: joint type");
  }
  compare_list("M", c.m, flat(r.M));
  compare_list("Slist", c.slist, flat(r.Slist));
  compare_list("Blist", c.blist, flat(r.Blist));
  compare_list("Mlist", c.mlist, flat(r.Mlist));
  compare_list("Glist", c.glist, flat(r.Glist));
  compare_list("lower", c.lower, flat(r.lower));
  compare_list("upper", c.upper, flat(r.upper));
  compare_list("velocity", c.velocity, flat(r.velocity));
  compare_list("effort", c.effort, flat(r.effort));
}
#endif

void urdf_mode(Src& in) {
  const uint8_t flags = in.u8();
  std::string base = (flags & 1) ? in.name() : "";
  std::string tip = (flags & 2) ? in.name() : "";
  // The C++ API spells "the default link" as an empty name, the C ABI as NULL: an empty
  // decoded name is the default in both (a link named "" is not addressable from C++).
  const bool has_base = (flags & 1) && !base.empty(), has_tip = (flags & 2) && !tip.empty();
  const bool as_is = (flags & 4) != 0;
  const std::string text = in.rest();

  mr_robot* const sentinel = sentinel_handle<mr_robot>();
  mr_robot* robot = sentinel;  // written only on success
  int s;
#ifdef MR_INERTIA_AS_IS
  mr_urdf_options opts;
  check_status(mr_urdf_options_default(&opts), "mr_urdf_options_default");
  opts.base = has_base ? base.c_str() : nullptr;
  opts.tip = has_tip ? tip.c_str() : nullptr;
  opts.inertia = as_is ? MR_INERTIA_AS_IS : MR_INERTIA_STRICT;
  s = mr_robot_from_urdf_opts(text.c_str(), &opts, &robot);
  check_status(s, "mr_robot_from_urdf_opts");
#else
  (void)as_is;
  s = mr_robot_from_urdf(text.c_str(), has_base ? base.c_str() : nullptr,
                         has_tip ? tip.c_str() : nullptr, &robot);
  check_status(s, "mr_robot_from_urdf");
#endif
  if (tracing()) std::fprintf(stderr, "urdf: %s %s\n", mr_status_str(s), s ? mr_last_error() : "");
  Imported im;
  if (s == MR_STATUS_OK) {
    if (robot == sentinel || robot == nullptr) fail("success without a robot");
    im = read_robot(robot);
    mr_robot_free(robot);
  } else {
    if (robot != sentinel) fail("a failing import wrote its output");
    if (s != MR_STATUS_INVALID_ARGUMENT) fail("an import failed outside invalid_argument", mr_status_str(s));
    if (std::strncmp(mr_last_error(), "RobotFromURDF: ", 15) != 0)
      fail("message does not name RobotFromURDF", mr_last_error());
  }
#if MR_FUZZ_DIFF
  // A text without '<' is a path to the C++ importer: not the same question.
  if (text.find('<') == std::string::npos) return;
  const std::string c_message = s == MR_STATUS_OK ? "" : mr_last_error();
  try {
    mr::UrdfOptions o;
    o.base = base;
    o.tip = tip;
    o.inertia = as_is ? mr::InertiaCheck::as_is : mr::InertiaCheck::strict;
    mr::Robot r = mr::RobotFromURDF(text, o);
    if (s != MR_STATUS_OK) fail("C ABI refused, C++ accepted", c_message);
    compare_robot(im, r);
  } catch (const mr::invalid_value& e) {
    if (s == MR_STATUS_OK) fail("C ABI accepted, C++ refused", e.what());
  } catch (const std::exception& e) {
    fail("C++ threw outside mr::invalid_value", e.what());
  }
#endif
}

// ---------------------------------------------------------------------------------------
// The IK mode.

void ik_mode(Src& in) {
  const unsigned form = in.u8() % 3;  // 2: an invalid form
  const size_t n = in.u8() % (kMaxIkJoints + 1);
  std::vector<double> m(16), screws(6 * n), lower(n), upper(n), t(16), guess(n);
  for (auto& x : m) x = in.value();
  if (in.u8() & 1) {  // mostly a plausible chain: M = I with a fuzzed translation
    for (int k = 0; k < 16; ++k) m[k] = (k % 5 == 0) ? 1.0 : 0.0;
    for (int k = 12; k < 15; ++k) m[k] = in.value();
  }
  for (auto& x : screws) x = in.value();
  for (size_t j = 0; j < n; ++j) {
    lower[j] = in.value();
    upper[j] = in.value();
    const bool order = (in.u8() & 1) != 0;  // read always, so the layout is fixed
    if (order && lower[j] > upper[j]) std::swap(lower[j], upper[j]);
  }
  for (auto& x : t) x = in.value();
  if (in.u8() & 1) {
    for (int k = 0; k < 16; ++k) t[k] = (k % 5 == 0) ? 1.0 : 0.0;
    for (int k = 12; k < 15; ++k) t[k] = in.value();
  }
  for (auto& x : guess) x = in.value();

  mr_ik_options o;
  check_status(mr_ik_options_default(&o), "mr_ik_options_default");
  const uint8_t which = in.u8();
  bool expressible = true;  // by the C++ IkOptions
  if (which & 0x01) {
    o.struct_size = size_t(in.u8());
    expressible = expressible && o.struct_size == sizeof(mr_ik_options);
  }
  if (which & 0x02) {
    o.tolerance_kind = in.u8() % 3;
    expressible = expressible && o.tolerance_kind <= 1;
  }
  if (which & 0x04) o.tolerance = in.value();
  if (which & 0x08) {
    o.eomg = in.value();
    o.ev = in.value();
  }
  if (which & 0x10) o.max_time_s = in.value();
  if (which & 0x20) o.max_iterations = in.raw64() % 5 == 0 ? 0 : in.u8();
  if (which & 0x40) o.seed = in.raw64();
  // Bit 7: seed attempts from the chain's analytic solutions (docs/SPEC.md §11.3): an
  // uncovered chain is then invalid_argument at construction.
  o.analytic_seeds = (which & 0x80) != 0;

  // The options as given: validation only (no solve), so any budget may be tried.
  mr_ik_solver* const sentinel = sentinel_handle<mr_ik_solver>();
  mr_ik_solver* solver = sentinel;
  int s = mr_ik_solver_new(form, m.data(), screws.data(), 6, n, lower.data(), n, upper.data(), n,
                           &o, &solver);
  check_status(s, "mr_ik_solver_new");
  if (tracing())
    std::fprintf(stderr, "ik new: %s %s (n %zu, max_time_s %g, max_iterations %llu, tolerance %g)\n",
                 mr_status_str(s), s ? mr_last_error() : "", n, o.max_time_s,
                 (unsigned long long)o.max_iterations, o.tolerance);
  if (s == MR_STATUS_OK) {
    size_t dof = 99;
    check_status(mr_ik_solver_dof(solver, &dof), "mr_ik_solver_dof");
    if (dof != n) fail("mr_ik_solver_dof");
    mr_ik_solver_free(solver);
  } else if (solver != sentinel) {
    fail("a failing mr_ik_solver_new wrote its output");
  }
#if MR_FUZZ_DIFF
  // With analytic_seeds the constructor runs the family detection. Its lengths are
  // scale-safe in both backends (the crate's scale once overflowed to ∞ for entries ~1e235,
  // fuzz/regressions/robot_diff/analytic-seeds-overflowing-chain), so acceptance is compared
  // at every magnitude, except for an axis whose ω is below 1e-150 (the C++ x · (1/‖x‖)
  // class fuzz_diff leaves out too) or whose point qᵢ = ω̂ × v/‖ω‖ leaves the double range.
  bool odd_axis = false;
  for (size_t j = 0; j < n; ++j) {
    const double* c = &screws[6 * j];
    const double w = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double v = std::max({std::fabs(c[3]), std::fabs(c[4]), std::fabs(c[5])});
    if (w > 0 && !(v / w <= 1e300)) odd_axis = true;
    if (w > 0 && w < 1e-150) odd_axis = true;
  }
  if (o.analytic_seeds && odd_axis) expressible = false;
  if (expressible && form <= 1) {
    mr::IkOptions co;
    co.tolerance.kind = o.tolerance_kind == MR_IK_TOLERANCE_NORMS ? mr::IkTolerance::Kind::Norms
                                                                 : mr::IkTolerance::Kind::Components;
    co.tolerance.components = o.tolerance;
    co.tolerance.eomg = o.eomg;
    co.tolerance.ev = o.ev;
    if (o.max_time_s == 0.0)
      co.max_time_s.reset();
    else
      co.max_time_s = o.max_time_s;
    if (o.max_iterations == 0)
      co.max_iterations.reset();
    else
      co.max_iterations = std::size_t(o.max_iterations);
    co.seed = o.seed;
    co.analytic_seeds = o.analytic_seeds;
    bool cpp_ok = true;
    std::string why;
    try {
      arma::mat M(m.data(), 4, 4), S(screws.data(), 6, n);
      arma::vec lo(lower.data(), n), up(upper.data(), n);
      mr::IkSolver cs(form == 0 ? mr::IkForm::Space : mr::IkForm::Body, M, S, lo, up, co);
    } catch (const mr::invalid_value& e) {
      cpp_ok = false;
      why = e.what();
    } catch (const std::exception& e) {
      fail("C++ IkSolver threw outside mr::invalid_value", e.what());
    }
    if (cpp_ok != (s == MR_STATUS_OK))
      fail("C++ vs C ABI: IkSolver construction", cpp_ok ? mr_last_error() : why);
  }
#endif
  if (s != MR_STATUS_OK) return;

  // Solve with the iteration count capped, whatever the budget: bounded work per input.
  if (o.max_iterations == 0 || o.max_iterations > kMaxIkIterations) o.max_iterations = kMaxIkIterations;
  s = mr_ik_solver_new(form, m.data(), screws.data(), 6, n, lower.data(), n, upper.data(), n, &o,
                       &solver);
  check_status(s, "mr_ik_solver_new (capped)");
  if (s != MR_STATUS_OK) fail("a capped copy of valid options refused", mr_last_error());
  std::vector<double> theta(n + 1, kSentinel);
  mr_ik_result res;
  std::memset(&res, 0xA5, sizeof res);
  mr_ik_result before = res;
  s = mr_ik_solve(solver, t.data(), guess.data(), n, theta.data(), n, &res);
  check_status(s, "mr_ik_solve");
  if (tracing())
    std::fprintf(stderr, "ik solve: %s %s success=%d iterations=%llu\n", mr_status_str(s),
                 s ? mr_last_error() : "", int(res.success), (unsigned long long)res.iterations);
  if (s == MR_STATUS_OK) {
    for (size_t j = 0; j < n; ++j)
      if (!(theta[j] >= lower[j] && theta[j] <= upper[j]))
        fail("IK answer outside the limits",
             "joint " + std::to_string(j) + ": " + std::to_string(theta[j]) + " not in [" +
                 std::to_string(lower[j]) + ", " + std::to_string(upper[j]) + "]");
    if (theta[n] != kSentinel) fail("mr_ik_solve wrote past n");
    if (res.iterations > o.max_iterations) fail("more iterations than the cap");
  } else {
    for (double x : theta)
      if (x != kSentinel) fail("a failing mr_ik_solve wrote θ");
    if (std::memcmp(&res, &before, sizeof res) != 0) fail("a failing mr_ik_solve wrote its result");
  }
  mr_ik_solver_free(solver);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Src in{data, size};
  const uint8_t mode = in.u8();
  if (mode % 2 == 0)
    urdf_mode(in);
  else
    ik_mode(in);
  return 0;
}
