// The robust inverse-kinematics solver (see ik_robust.hpp and docs/SPEC.md). The inner
// loop works on plain fixed-size arrays (3×3 row-major rotations, 6-vectors, a 6×6
// Cholesky factorisation) so that a solve allocates nothing.
#include "modern_robotics/ik_robust.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "detail/spatial.hpp"
#include "detail/spd.hpp"
#include "modern_robotics/errors.hpp"

namespace mr {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDampingBias = 1e-6;
constexpr std::size_t kStallSteps = 8;
constexpr std::size_t kAttemptSteps = 100;
constexpr std::size_t kPolishSteps = 3;
constexpr double kRigidTol = 1e-6;
constexpr double kMaxTimeS = 86400.0;  // the longest time budget, one day

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// c = a·b for row-major 3×3.
void mul33(const double a[9], const double b[9], double c[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
}
// c = a·bᵀ.
void mul33t(const double a[9], const double b[9], double c[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = a[3 * i] * b[3 * j] + a[3 * i + 1] * b[3 * j + 1] + a[3 * i + 2] * b[3 * j + 2];
}
// c = aᵀ·b.
void mult33(const double a[9], const double b[9], double c[9]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c[3 * i + j] = a[i] * b[j] + a[3 + i] * b[3 + j] + a[6 + i] * b[6 + j];
}
void mulv(const double a[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = a[3 * i] * v[0] + a[3 * i + 1] * v[1] + a[3 * i + 2] * v[2];
}
void multv(const double a[9], const double v[3], double out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = a[i] * v[0] + a[3 + i] * v[1] + a[6 + i] * v[2];
}
void cross(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
double norm3(const double a[3]) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// The rotation vector of R (Eq. 3.58–3.61), robust near 0 and π.
void rotation_vector(const double r[9], double out[3]) {
  double w[3] = {0.5 * (r[7] - r[5]), 0.5 * (r[2] - r[6]), 0.5 * (r[3] - r[1])};
  const double s = norm3(w);
  const double c = 0.5 * (r[0] + r[4] + r[8] - 1.0);
  if (!(std::isfinite(s) && std::isfinite(c))) {
    out[0] = out[1] = out[2] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double theta = std::atan2(s, c);
  if (c >= 0.0) {
    const double f = s <= 1e-300 ? 1.0 : theta / s;
    for (int i = 0; i < 3; ++i) out[i] = w[i] * f;
    return;
  }
  // θ > π/2: the axis from B = (R+Rᵀ)/2 − c I = (1 − c) ω̂ω̂ᵀ.
  double b[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[3 * i + j] = 0.5 * (r[3 * i + j] + r[3 * j + i]) - (i == j ? c : 0.0);
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (b[4 * i] > b[4 * k]) k = i;
  const double denom = std::sqrt(std::max(b[4 * k] * (1.0 - c), 0.0));
  if (denom <= 0.0) {
    out[0] = out[1] = out[2] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  double axis[3] = {b[k] / denom, b[3 + k] / denom, b[6 + k] / denom};
  const double na = norm3(axis);
  double sign = (axis[0] * w[0] + axis[1] * w[1] + axis[2] * w[2]) < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < 3; ++i) out[i] = sign * axis[i] / na * theta;
}

// [rotvec(R_dᵀR); R_dᵀ(p − p_d)].
void local_error(const double rd[9], const double pd[3], const double r[9], const double p[3],
                 double out[6]) {
  double rel[9];
  mult33(rd, r, rel);
  rotation_vector(rel, out);
  const double dp[3] = {p[0] - pd[0], p[1] - pd[1], p[2] - pd[2]};
  multv(rd, dp, out + 3);
}

bool within(const IkTolerance& tol, const double e[6]) {
  if (tol.kind == IkTolerance::Kind::Components) {
    for (int i = 0; i < 6; ++i)
      if (!(std::abs(e[i]) <= tol.components)) return false;
    return true;
  }
  const double w = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  const double v = std::sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5]);
  return w <= tol.eomg && v <= tol.ev;
}

std::uint64_t splitmix_next(std::uint64_t& s) {
  s += 0x9E3779B97F4A7C15ULL;
  std::uint64_t z = s;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
double splitmix_uniform(std::uint64_t& s) {
  return static_cast<double>(splitmix_next(s) >> 11) * (1.0 / 9007199254740992.0);
}

void check_options(const char* f, const IkOptions& o) {
  auto ok = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (o.tolerance.kind == IkTolerance::Kind::Components) {
    if (!ok(o.tolerance.components))
      throw invalid_value(std::string(f) + ": tolerance = " + num(o.tolerance.components) +
                          " must be a positive finite number");
  } else if (!(ok(o.tolerance.eomg) && ok(o.tolerance.ev))) {
    throw invalid_value(std::string(f) + ": eomg = " + num(o.tolerance.eomg) +
                        ", ev = " + num(o.tolerance.ev) + " must be positive finite numbers");
  }
  // A budget is nullopt or seconds in (0, one day]: the bound keeps the deadline
  // representable on the nanosecond clock (it overflows past about 9.2e9 s).
  if (o.max_time_s && !(*o.max_time_s > 0.0 && *o.max_time_s <= kMaxTimeS))
    throw invalid_value(std::string(f) + ": max_time_s = " + num(*o.max_time_s) +
                        " must be a number of seconds in (0, 86400] (use std::nullopt for no "
                        "limit)");
  if (o.max_iterations && *o.max_iterations == 0)
    throw invalid_value(std::string(f) + ": max_iterations = 0 (leave it empty for no cap)");
  if (!o.max_time_s && !o.max_iterations)
    throw invalid_value(std::string(f) +
                        ": neither a time budget nor an iteration cap: the search would not end");
}

void check_finite(const char* f, const char* what, const double* x, std::size_t len) {
  for (std::size_t i = 0; i < len; ++i)
    if (!std::isfinite(x[i]))
      throw invalid_value(std::string(f) + ": " + what + "[" + std::to_string(i) + "] = " +
                          num(x[i]) + " is not finite");
}

}  // namespace

double IkReport::max_error() const {
  double m = 0.0;
  for (double e : error) m = std::max(m, std::abs(e));
  return m;
}

IkSolver::IkSolver(IkForm form, const arma::mat& M, const arma::mat& screws,
                   const arma::vec& lower, const arma::vec& upper, const IkOptions& options)
    : n_(screws.n_cols), options_(options) {
  const char* F = "IkSolver";
  const char* list = form == IkForm::Space ? "Slist" : "Blist";
  if (M.n_rows != 4 || M.n_cols != 4)
    throw dimension_mismatch(std::string(F) + ": M must be 4x4 (got " +
                             std::to_string(M.n_rows) + "x" + std::to_string(M.n_cols) + ")");
  if (screws.n_rows != 6)
    throw dimension_mismatch(std::string(F) + ": " + list + " must have 6 rows (got " +
                             std::to_string(screws.n_rows) + "x" +
                             std::to_string(screws.n_cols) + ")");
  if (lower.n_elem != n_ || upper.n_elem != n_)
    throw dimension_mismatch(std::string(F) + ": lower has " + std::to_string(lower.n_elem) +
                             " and upper " + std::to_string(upper.n_elem) + " entries but " +
                             list + " has " + std::to_string(n_) + " columns");
  check_finite(F, "M", M.memptr(), 16);
  check_finite(F, list, screws.memptr(), screws.n_elem);
  for (std::size_t i = 0; i < n_; ++i) {
    const double lo = lower(i), hi = upper(i);
    if (std::isnan(lo) || std::isnan(hi))
      throw invalid_value(std::string(F) + ": joint " + std::to_string(i) + ": a limit is NaN");
    if (lo > hi)
      throw invalid_value(std::string(F) + ": joint " + std::to_string(i) + ": lower = " +
                          num(lo) + " > upper = " + num(hi));
    if (lo == std::numeric_limits<double>::infinity() ||
        hi == -std::numeric_limits<double>::infinity())
      throw invalid_value(std::string(F) + ": joint " + std::to_string(i) + ": limits [" +
                          num(lo) + ", " + num(hi) + "] admit no value");
  }
  check_options(F, options);

  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) mr_[3 * i + j] = M(i, j);
    mp_[i] = M(i, 3);
  }
  axes_.resize(n_);
  for (std::size_t c = 0; c < n_; ++c) {
    double s[6];
    for (int i = 0; i < 6; ++i) s[i] = screws(i, c);
    if (form == IkForm::Body) {
      // S = [Ad_M] B: ω_s = R ω_b, v_s = p × (R ω_b) + R v_b.
      double rw[3], rv[3], pc[3];
      mulv(mr_, s, rw);
      mulv(mr_, s + 3, rv);
      cross(mp_, rw, pc);
      for (int i = 0; i < 3; ++i) {
        s[i] = rw[i];
        s[3 + i] = pc[i] + rv[i];
      }
    }
    Axis& a = axes_[c];
    const detail::Screw sc = detail::screw_of(detail::V6{{s[0], s[1], s[2]}, {s[3], s[4], s[5]}});
    std::copy(s, s + 6, a.s);
    a.w_hat[0] = sc.w_hat.x, a.w_hat[1] = sc.w_hat.y, a.w_hat[2] = sc.w_hat.z;
    a.v_hat[0] = sc.v_hat.x, a.v_hat[1] = sc.v_hat.y, a.v_hat[2] = sc.v_hat.z;
    a.w = sc.w;
    a.near_prismatic = sc.near_prismatic;
    const double nw = detail::norm3(sc.s.w);
    a.revolute = nw > 0.0;
    const double dot = s[0] * s[3] + s[1] * s[4] + s[2] * s[5];
    const bool pitch_free =
        a.revolute && std::abs(dot) <= 1e-12 * nw * (nw + detail::norm3(sc.s.v));
    a.period = pitch_free ? kTwoPi / nw : 0.0;
  }
  lower_.assign(lower.begin(), lower.end());
  upper_.assign(upper.begin(), upper.end());
  jac_.assign(n_, std::array<double, 6>{});
  jac_trial_.assign(n_, std::array<double, 6>{});
  theta_.assign(n_, 0.0);
  trial_.assign(n_, 0.0);
  best_.assign(n_, 0.0);
  held_.assign(n_, 0);
}

void IkSolver::eval(const std::vector<double>& theta, const double rd[9], const double pd[3],
                    std::vector<std::array<double, 6>>* jac, Eval& out) {
  double r[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double p[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n_; ++i) {
    const Axis& ax = axes_[i];
    if (jac) {
      const double* w0 = ax.s;
      const double* v0 = ax.s + 3;
      double w[3], rv[3], pw[3];
      mulv(r, w0, w);
      mulv(r, v0, rv);
      cross(p, w, pw);
      auto& c = (*jac)[i];
      for (int k = 0; k < 3; ++k) {
        c[k] = w[k];
        c[3 + k] = pw[k] + rv[k];
      }
    }
    // e^{[S]θ}: the library's one exponential (Eq. 3.51, 3.88; detail/spatial.hpp).
    detail::Screw sc;
    sc.s = {{ax.s[0], ax.s[1], ax.s[2]}, {ax.s[3], ax.s[4], ax.s[5]}};
    sc.w_hat = {ax.w_hat[0], ax.w_hat[1], ax.w_hat[2]};
    sc.v_hat = {ax.v_hat[0], ax.v_hat[1], ax.v_hat[2]};
    sc.w = ax.w;
    sc.near_prismatic = ax.near_prismatic;
    const detail::Rp e = detail::screw_exp(sc, theta[i]);
    double ri[9];
    for (int k = 0; k < 9; ++k) ri[k] = e.r.a[k / 3][k % 3];
    const double pi[3] = {e.p.x, e.p.y, e.p.z};
    double rp[3];
    mulv(r, pi, rp);
    for (int k = 0; k < 3; ++k) p[k] += rp[k];
    double rn[9];
    mul33(r, ri, rn);
    std::copy(rn, rn + 9, r);
  }
  double rm[3];
  mulv(r, mp_, rm);
  for (int k = 0; k < 3; ++k) p[k] += rm[k];
  double rn[9];
  mul33(r, mr_, rn);
  std::copy(rn, rn + 9, out.r);
  std::copy(p, p + 3, out.p);
  if (jac) {
    for (auto& c : *jac) {
      double wp[3];
      cross(c.data(), p, wp);
      for (int k = 0; k < 3; ++k) c[3 + k] += wp[k];
    }
  }
  double rel[9];
  mul33t(rd, out.r, rel);
  rotation_vector(rel, out.e);
  double cost = 0.0;
  for (int k = 0; k < 3; ++k) out.e[3 + k] = pd[k] - p[k];
  for (int k = 0; k < 6; ++k) cost += out.e[k] * out.e[k];
  out.cost = 0.5 * cost;
}

bool IkSolver::step(const double e[6], double lambda) {
  std::fill(held_.begin(), held_.end(), 0);
  double y[6] = {0, 0, 0, 0, 0, 0};
  for (int round = 0; round < 3; ++round) {
    // J Jᵀ + λI over the joints not held, lower triangle (all detail::Cholesky reads).
    double a[36] = {};
    for (int k = 0; k < 6; ++k) a[7 * k] = lambda;
    for (std::size_t i = 0; i < n_; ++i) {
      if (held_[i]) continue;
      const auto& c = jac_[i];
      for (int col = 0; col < 6; ++col)
        for (int row = col; row < 6; ++row) a[row + 6 * col] += c[row] * c[col];
    }
    detail::Cholesky<6> chol;
    if (!chol.factor(a)) return false;
    std::copy(e, e + 6, y);
    chol.solve(y);
    bool changed = false;
    for (std::size_t i = 0; i < n_; ++i) {
      if (held_[i]) continue;
      const auto& c = jac_[i];
      double d = 0.0;
      for (int k = 0; k < 6; ++k) d += c[k] * y[k];
      const double t = theta_[i];
      if ((t >= upper_[i] && d > 0.0) || (t <= lower_[i] && d < 0.0)) {
        held_[i] = 1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (std::size_t i = 0; i < n_; ++i) {
    double d = 0.0;
    if (!held_[i]) {
      const auto& c = jac_[i];
      for (int k = 0; k < 6; ++k) d += c[k] * y[k];
    }
    trial_[i] = project(i, theta_[i] + d);
  }
  return true;
}

double IkSolver::project(std::size_t i, double t) const {
  const double lo = lower_[i], hi = upper_[i];
  if (!std::isfinite(t)) return t;
  const double turn = axes_[i].period;
  if (turn > 0.0) {
    if (t > hi && std::isfinite(lo)) {
      const double w = t - std::floor((t - lo) / turn) * turn;
      if (w >= lo && w <= hi) t = w;
    } else if (t < lo && std::isfinite(hi)) {
      const double w = t + std::floor((hi - t) / turn) * turn;
      if (w >= lo && w <= hi) t = w;
    }
  }
  return std::clamp(t, lo, hi);
}

void IkSolver::random_start(std::uint64_t& state) {
  for (std::size_t i = 0; i < n_; ++i) {
    const double lo = lower_[i], hi = upper_[i];
    const double span = axes_[i].revolute ? (axes_[i].period > 0.0 ? axes_[i].period : kTwoPi)
                                          : 2.0;
    double a, b;
    const bool fl = std::isfinite(lo), fh = std::isfinite(hi);
    if (fl && fh) {
      a = lo;
      b = hi;
    } else if (fl) {
      a = lo;
      b = lo + span;
    } else if (fh) {
      a = hi - span;
      b = hi;
    } else {
      a = -0.5 * span;
      b = 0.5 * span;
    }
    theta_[i] = std::clamp(a + (b - a) * splitmix_uniform(state), lo, hi);
  }
}

IkReport IkSolver::run(const double rd[9], const double pd[3]) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const std::size_t max_iter =
      options_.max_iterations ? *options_.max_iterations : std::numeric_limits<std::size_t>::max();
  const bool timed = options_.max_time_s.has_value();
  // The budget is at most one day (checked with the options), so the cast to the clock's
  // nanoseconds cannot overflow; the arithmetic is done in double seconds before it.
  const std::chrono::duration<double> budget(timed ? std::min(*options_.max_time_s, kMaxTimeS)
                                                   : 0.0);
  const auto deadline = start + std::chrono::duration_cast<clock::duration>(budget);
  std::uint64_t rng = options_.seed;
  // The first pose evaluated (the guess) is the best so far whatever its cost: a chain whose
  // every pose overflows (cost +∞) still returns a θ within the limits, never a stale one.
  double best_cost = std::numeric_limits<double>::infinity();
  bool have_best = false;
  IkReport report;
  report.error.fill(std::numeric_limits<double>::quiet_NaN());
  std::size_t iterations = 0, restarts = 0;
  Eval cur, next;
  while (true) {
    eval(theta_, rd, pd, &jac_, cur);
    double mu = 1.0;
    std::size_t stall = 0, steps = 0;
    bool out_of_budget = false;
    while (true) {
      double err[6];
      local_error(rd, pd, cur.r, cur.p, err);
      if (!have_best || cur.cost < best_cost || std::isnan(best_cost)) {
        have_best = true;
        best_cost = cur.cost;
        std::copy(err, err + 6, report.error.begin());
        best_ = theta_;
      }
      if (within(options_.tolerance, err)) {
        polish(rd, pd, cur, iterations, max_iter);
        local_error(rd, pd, cur.r, cur.p, err);
        best_ = theta_;
        report.success = within(options_.tolerance, err);
        report.iterations = iterations;
        report.restarts = restarts;
        std::copy(err, err + 6, report.error.begin());
        return report;
      }
      if (iterations >= max_iter || (timed && clock::now() >= deadline)) {
        out_of_budget = true;
        break;
      }
      if (!std::isfinite(cur.cost)) {
        // No step can start from a pose whose error overflows: the evaluation counts as a
        // step, so the iteration cap bounds even a chain whose every pose overflows.
        ++iterations;
        break;
      }
      if (stall >= kStallSteps || steps >= kAttemptSteps) break;
      ++iterations;
      ++steps;
      const double lambda = mu * (cur.cost + kDampingBias);
      if (!step(cur.e, lambda)) break;
      // The trial's Jacobian comes with its pose: an accepted step needs no second pass.
      eval(trial_, rd, pd, &jac_trial_, next);
      if (next.cost < cur.cost) {
        stall = next.cost < cur.cost * 0.999 ? 0 : stall + 1;
        std::swap(theta_, trial_);
        std::swap(jac_, jac_trial_);
        cur = next;
        mu = std::max(mu * 0.1, 1.0);
      } else {
        ++stall;
        mu *= 10.0;
      }
    }
    if (out_of_budget) break;
    ++restarts;
    random_start(rng);
  }
  report.success = false;
  report.iterations = iterations;
  report.restarts = restarts;
  return report;
}

void IkSolver::polish(const double rd[9], const double pd[3], Eval& cur, std::size_t& iterations,
                      std::size_t max_iter) {
  Eval next;
  for (std::size_t k = 0; k < kPolishSteps; ++k) {
    if (iterations >= max_iter || cur.cost == 0.0) return;
    ++iterations;
    double scale = 0.0;
    for (const auto& c : jac_)
      for (double x : c) scale += x * x;
    if (!step(cur.e, 1e-12 * (scale + 1.0))) return;
    eval(trial_, rd, pd, &jac_trial_, next);
    if (next.cost >= cur.cost || std::isnan(next.cost)) return;
    std::swap(theta_, trial_);
    std::swap(jac_, jac_trial_);
    cur = next;
  }
}

IkReport IkSolver::solve(const arma::mat& T, const arma::vec& guess, arma::vec& theta) {
  const char* F = "IkSolver::solve";
  if (T.n_rows != 4 || T.n_cols != 4)
    throw dimension_mismatch(std::string(F) + ": T must be 4x4 (got " + std::to_string(T.n_rows) +
                             "x" + std::to_string(T.n_cols) + ")");
  if (guess.n_elem != n_)
    throw dimension_mismatch(std::string(F) + ": guess has " + std::to_string(guess.n_elem) +
                             " entries but the chain has " + std::to_string(n_) + " joints");
  check_finite(F, "T", T.memptr(), 16);
  check_finite(F, "guess", guess.memptr(), n_);
  double rd[9], pd[3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rd[3 * i + j] = T(i, j);
    pd[i] = T(i, 3);
  }
  double rtr[9];
  mult33(rd, rd, rtr);
  double off = 0.0;
  for (int k = 0; k < 9; ++k) {
    const double d = rtr[k] - ((k % 4 == 0) ? 1.0 : 0.0);
    off += d * d;
  }
  off = std::sqrt(off);
  const double bottom =
      std::abs(T(3, 0)) + std::abs(T(3, 1)) + std::abs(T(3, 2)) + std::abs(T(3, 3) - 1.0);
  const double det = rd[0] * (rd[4] * rd[8] - rd[5] * rd[7]) -
                     rd[1] * (rd[3] * rd[8] - rd[5] * rd[6]) +
                     rd[2] * (rd[3] * rd[7] - rd[4] * rd[6]);
  if (!(off <= kRigidTol && bottom <= kRigidTol && det > 0.0))
    throw invalid_value(std::string(F) + ": T is not a rigid transform (|RtR - I| = " + num(off) +
                        ", det R = " + num(det) + ", bottom row off by " + num(bottom) + ")");
  for (std::size_t i = 0; i < n_; ++i)
    if (!(guess(i) >= lower_[i] && guess(i) <= upper_[i]))
      throw invalid_value(std::string(F) + ": guess[" + std::to_string(i) + "] = " +
                          num(guess(i)) + " is outside the limits [" + num(lower_[i]) + ", " +
                          num(upper_[i]) + "]");
  std::copy(guess.begin(), guess.end(), theta_.begin());
  const IkReport report = run(rd, pd);
  if (theta.n_elem != n_) theta.set_size(n_);
  std::copy(best_.begin(), best_.end(), theta.begin());
  return report;
}

std::pair<arma::vec, IkReport> IkSolver::solve(const arma::mat& T, const arma::vec& guess) {
  arma::vec theta(n_);
  IkReport r = solve(T, guess, theta);
  return {theta, r};
}

std::pair<arma::vec, IkReport> IKinSpaceLimited(const arma::mat& Slist, const arma::mat& M,
                                                const arma::mat& T, const arma::vec& thetalist0,
                                                const arma::vec& lower, const arma::vec& upper,
                                                const IkOptions& options) {
  IkSolver s(IkForm::Space, M, Slist, lower, upper, options);
  return s.solve(T, thetalist0);
}

std::pair<arma::vec, IkReport> IKinBodyLimited(const arma::mat& Blist, const arma::mat& M,
                                               const arma::mat& T, const arma::vec& thetalist0,
                                               const arma::vec& lower, const arma::vec& upper,
                                               const IkOptions& options) {
  IkSolver s(IkForm::Body, M, Blist, lower, upper, options);
  return s.solve(T, thetalist0);
}

}  // namespace mr
