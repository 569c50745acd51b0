// The robust inverse-kinematics solver (see ik_robust.hpp and docs/SPEC.md §9). It owns no
// algebra: the pose, the tip-point Jacobian, the error twists and the rotation vector come
// from the library's one rigid-body layer (detail/spatial.hpp) and chain kernel
// (detail/chain.hpp), the damped step from the one fixed-size Cholesky (detail/spd.hpp). A
// solve allocates nothing: the workspace (one Jacobian column and joint value per joint) is
// the solver's, sized once by the constructor.
#include "modern_robotics/ik_robust.hpp"

#include "modern_robotics/analytic_ik.hpp"
#include "modern_robotics/detail/ik_checks.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "detail/chain.hpp"
#include "detail/checks.hpp"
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
using detail::ik::kMaxTimeS;

using detail::num;

// The solver's joints as the chain kernel reads them: joint i's prepared screw (the fields
// detail::screw_of made of it, stored by the constructor).
template <class Axes>
struct PreparedAxis {
  const Axes& axes;
  detail::Screw operator()(std::size_t i) const {
    const auto& ax = axes[i];
    detail::Screw sc;
    sc.s = detail::v6_of(ax.s);
    sc.w_hat = {ax.w_hat[0], ax.w_hat[1], ax.w_hat[2]};
    sc.v_hat = {ax.v_hat[0], ax.v_hat[1], ax.v_hat[2]};
    sc.w = ax.w;
    sc.near_prismatic = ax.near_prismatic;
    return sc;
  }
};

// The target-frame error (KDL's diffRelative) of the pose in `cur` against (rd, pd).
void local_error(const double rd[9], const double pd[3], const double r[9], const double p[3],
                 double out[6]) {
  detail::store6(detail::error_in_target(detail::rp_of(rd, pd), detail::rp_of(r, p)), out);
}

bool within(const IkTolerance& tol, const double e[6]) {
  if (tol.kind == IkTolerance::Kind::Components) {
    for (int i = 0; i < 6; ++i)
      if (!(std::abs(e[i]) <= tol.components)) return false;
    return true;
  }
  return detail::norm3(e[0], e[1], e[2]) <= tol.eomg &&
         detail::norm3(e[3], e[4], e[5]) <= tol.ev;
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
  detail::check_shape(F, "M", M, 4, 4);
  detail::check_screw_list(F, list, screws);
  detail::check_count(F, "lower", lower.n_elem, n_, list, "columns");
  detail::check_count(F, "upper", upper.n_elem, n_, list, "columns");
  detail::ik::check_finite(F, "M", M.memptr(), 16);
  detail::ik::check_finite(F, list, screws.memptr(), screws.n_elem);
  detail::ik::check_limits(F, lower, upper, n_);
  detail::ik::check_options(F, options);
  if (options.analytic_seeds) {
    try {
      analytic_ = std::make_shared<const AnalyticIkSolver>(form, M, screws, lower, upper);
    } catch (const invalid_value& e) {
      // The analytic solver's message without its function name (as the crate gives it).
      std::string what = e.what();
      for (const std::string prefix : {"AnalyticIkSolver::new: ", "AnalyticIkSolver: "})
        if (what.compare(0, prefix.size(), prefix) == 0) {
          what = what.substr(prefix.size());
          break;
        }
      throw invalid_value(std::string(F) + ": analytic_seeds: " + what);
    }
    seeds_.assign(8 * n_, 0.0);
  }

  const detail::Rp home = detail::rp_of44(M.memptr());
  detail::store(home, mr_, mp_);
  axes_.resize(n_);
  for (std::size_t c = 0; c < n_; ++c) {
    // A body chain is solved as the space chain S = [Ad_M] B.
    const detail::V6 b = detail::v6_of(screws.colptr(c));
    const detail::Screw sc = detail::screw_of(form == IkForm::Body ? home.ad(b) : b);
    Axis& a = axes_[c];
    detail::store6(sc.s, a.s);
    a.w_hat[0] = sc.w_hat.x, a.w_hat[1] = sc.w_hat.y, a.w_hat[2] = sc.w_hat.z;
    a.v_hat[0] = sc.v_hat.x, a.v_hat[1] = sc.v_hat.y, a.v_hat[2] = sc.v_hat.z;
    a.w = sc.w;
    a.near_prismatic = sc.near_prismatic;
    const double nw = detail::norm3(sc.s.w);
    a.revolute = nw > 0.0;
    const bool pitch_free = a.revolute && std::abs(detail::dot(sc.s.w, sc.s.v)) <=
                                              1e-12 * nw * (nw + detail::norm3(sc.s.v));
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
  const PreparedAxis<std::vector<Axis>> axis{axes_};
  const detail::VecView q{theta.data(), 1};
  const detail::Rp home = detail::rp_of(mr_, mp_);
  // T = e^{[S₁]θ₁} ⋯ e^{[Sₙ]θₙ} M (Eq. 4.14) and, when asked for, the space Jacobian with
  // its linear rows at the tip point (the Jacobian of the space-frame error below).
  const detail::Rp t =
      jac ? detail::jacobian_space_at_tip(home, n_, axis, q,
                                          [jac](std::size_t i) { return (*jac)[i].data(); })
          : detail::poe_space(n_, axis, q) * home;
  detail::store(t, out.r, out.p);
  const detail::V6 e = detail::error_in_space(t, detail::rp_of(rd, pd));
  detail::store6(e, out.e);
  out.cost = 0.5 * detail::dot(e, e);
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
  std::size_t iterations = 0, restarts = 0, next_seed = 0;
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
    if (next_seed < n_seeds_) {
      // IkOptions::analytic_seeds: the analytic solutions before any random restart.
      std::copy(seeds_.begin() + static_cast<std::ptrdiff_t>(next_seed * n_),
                seeds_.begin() + static_cast<std::ptrdiff_t>((next_seed + 1) * n_),
                theta_.begin());
      ++next_seed;
      continue;
    }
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
  detail::check_shape(F, "T", T, 4, 4);
  detail::check_count(F, "guess", guess.n_elem, n_, "the chain", "joints");
  detail::ik::check_finite(F, "T", T.memptr(), 16);
  detail::ik::check_finite(F, "guess", guess.memptr(), n_);
  detail::ik::check_target_and_guess(F, T, guess, lower_.data(), upper_.data(), n_);
  const detail::Rp target = detail::rp_of44(T.memptr());
  double rd[9], pd[3];
  detail::store(target, rd, pd);
  n_seeds_ = 0;
  if (analytic_) {
    // Every analytic solution within the limits, wrapped and sorted nearest the guess.
    std::array<AnalyticIkSolution, 8> buf;
    const std::size_t count = analytic_->solve_raw(target, guess.memptr(), buf);
    for (std::size_t k = 0; k < count; ++k) {
      if (!buf[k].within_limits) continue;
      std::copy(buf[k].theta.begin(), buf[k].theta.end(),
                seeds_.begin() + static_cast<std::ptrdiff_t>(n_seeds_ * n_));
      ++n_seeds_;
    }
  }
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
