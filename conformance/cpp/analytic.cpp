// The analytic IK fixtures (see analytic.hpp). Subproblems: the error category, or the same
// number of angles (pairs), each expected one matched by a distinct returned one modulo 2π
// within 1e-9, equal exact/continuum. IKinAnalytic: the error category, or the family; the
// exact solutions one-to-one with the expected set (modulo 2π within 1e-6, equal flags);
// every exact one meets T within 1e-9 by the backend's own FKinSpace/FKinBody; within_limits
// ones inside the limits; with a reference, non-decreasing distance; unreachable: at least
// one solution, none exact.
#include "analytic.hpp"

#include <modern_robotics/analytic_ik.hpp>
#include <modern_robotics/modern_robotics.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <stdexcept>

namespace mrconf {

namespace {

const char* const kFlags[] = {"random", "edge",   "error",    "non_finite", "robot",
                              "body",   "limits", "singular", "unreachable"};
constexpr double kSpTol = 1e-9;
constexpr double kIkTol = 1e-6;
constexpr double kFkTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;

struct Bad : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double num(const json& v, const std::string& what) {
  auto x = number(v);
  if (!x) throw Bad(what + ": " + v.dump() + " is not a number");
  return *x;
}

arma::vec nums(const json& v, const std::string& what) {
  if (!v.is_array()) throw Bad(what + " missing or not a list");
  arma::vec out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out(i) = num(v[i], what);
  return out;
}

arma::vec limits(const json& c, const char* key, std::size_t n, double inf) {
  if (!c.contains(key)) return arma::vec(n, arma::fill::value(inf));
  const json& v = c.at(key);
  if (!v.is_array()) throw Bad(std::string(key) + " not a list");
  arma::vec out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out(i) = v[i].is_null() ? inf : num(v[i], key);
  return out;
}

arma::mat matrix(const json& v, const std::string& what) {
  if (!v.is_array()) throw Bad(what + " missing or not a list");
  const std::size_t rows = v.size();
  const std::size_t cols = rows ? v[0].size() : 0;
  arma::mat m(rows, cols);
  for (std::size_t i = 0; i < rows; ++i) {
    if (!v[i].is_array() || v[i].size() != cols) throw Bad(what + ": ragged rows");
    for (std::size_t j = 0; j < cols; ++j) m(i, j) = num(v[i][j], what);
  }
  return m;
}

std::string category_of(const std::exception& e) {
  if (dynamic_cast<const mr::dimension_mismatch*>(&e)) return "dimension_mismatch";
  if (dynamic_cast<const std::invalid_argument*>(&e)) return "invalid_argument";
  if (dynamic_cast<const std::runtime_error*>(&e)) return "singular";
  return "unknown";
}

double adiff(double a, double b) {
  double d = std::fmod(a - b, 2 * kPi);
  if (d < 0) d += 2 * kPi;
  return std::min(d, 2 * kPi - d);
}

bool close_mod(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(adiff(a[i], b[i]) <= tol)) return false;
  return true;
}

std::string show(const std::vector<std::vector<double>>& v) {
  json j = v;
  return j.dump();
}

// A one-to-one matching of every expected entry to a distinct actual one (backtracking).
bool matching(std::size_t n, std::size_t m, const std::function<bool(std::size_t, std::size_t)>& ok) {
  std::vector<bool> used(m, false);
  std::function<bool(std::size_t)> go = [&](std::size_t i) {
    if (i == n) return true;
    for (std::size_t j = 0; j < m; ++j)
      if (!used[j] && ok(i, j)) {
        used[j] = true;
        if (go(i + 1)) return true;
        used[j] = false;
      }
    return false;
  };
  return go(0);
}

bool flags_ok(const json& c, CaseCheck& check) {
  if (!c.contains("flags")) return true;
  for (const auto& f : c.at("flags")) {
    bool known = false;
    for (const char* k : kFlags) known = known || (f.is_string() && f.get<std::string>() == k);
    if (!known) {
      check.fail("flag", "", "unknown flag " + f.dump());
      return false;
    }
  }
  return true;
}

// ---- subproblems

void sp_case(const json& c, const std::string& fn, CaseCheck& check) {
  if (!flags_ok(c, check)) return;
  if (!c.contains("input")) return check.fail("fixture", "", "\"input\" missing");
  const json& in = c.at("input");
  std::vector<std::vector<double>> got;
  bool exact = false, cont = false;
  std::string err_cat, err_msg;
  try {
    auto v = [&](const char* k) { return nums(in.at(k), k); };
    if (fn == "Subproblem2") {
      auto s = mr::Subproblem2(v("omega1"), v("omega2"), v("q"), v("p"), v("target"));
      for (std::size_t i = 0; i < s.count; ++i) got.push_back({s.theta[i][0], s.theta[i][1]});
      exact = s.exact;
      cont = s.continuum;
    } else {
      mr::SubproblemSolutions s;
      if (fn == "Subproblem1")
        s = mr::Subproblem1(v("omega"), v("q"), v("p"), v("target"));
      else if (fn == "Subproblem3")
        s = mr::Subproblem3(v("omega"), v("q"), v("p"), v("target"), num(in.at("delta"), "delta"));
      else
        s = mr::Subproblem4(v("omega"), v("q"), v("h"), v("p"), num(in.at("d"), "d"));
      for (std::size_t i = 0; i < s.count; ++i) got.push_back({s.theta[i]});
      exact = s.exact;
      cont = s.continuum;
    }
  } catch (const Bad& e) {
    return check.fail("fixture", "", e.what());
  } catch (const json::exception& e) {
    return check.fail("fixture", "", e.what());
  } catch (const std::exception& e) {
    err_cat = category_of(e);
    err_msg = e.what();
  }
  if (c.contains("expected_error")) {
    const std::string want = c.at("expected_error").get<std::string>();
    if (err_cat.empty()) return check.fail("error", "", "expected error " + want + " but the call succeeded");
    if (err_cat != want) check.fail("error", "", "expected error " + want + ", got " + err_cat + ": " + err_msg);
    return;
  }
  if (!err_cat.empty()) return check.fail("error", "", "unexpected error " + err_cat + ": " + err_msg);
  const json& exp = c.at("expected");
  std::vector<std::vector<double>> want;
  if (exp.contains("pairs"))
    for (const auto& p : exp.at("pairs")) want.push_back({num(p[0], "pair"), num(p[1], "pair")});
  else
    for (const auto& a : exp.at("angles")) want.push_back({num(a, "angle")});
  if (got.size() != want.size()) {
    check.fail("count", "angles", std::to_string(got.size()) + " solutions, expected " +
                                      std::to_string(want.size()) + ": got " + show(got) + ", expected " + show(want));
  } else if (!matching(want.size(), got.size(), [&](std::size_t i, std::size_t j) { return close_mod(want[i], got[j], kSpTol); })) {
    check.fail("value", "angles", "got " + show(got) + ", expected " + show(want) + " (modulo 2π, 1e-9)");
  }
  if (exp.value("exact", !exact) != exact)
    check.fail("flag", "exact", std::string("exact = ") + (exact ? "true" : "false") + ", expected the opposite");
  if (exp.value("continuum", !cont) != cont)
    check.fail("flag", "continuum", std::string("continuum = ") + (cont ? "true" : "false") + ", expected the opposite");
}

// ---- IKinAnalytic

void ik_case(const json& c, CaseCheck& check) {
  if (!flags_ok(c, check)) return;
  if (!c.contains("input")) return check.fail("fixture", "", "\"input\" missing");
  const json& in = c.at("input");
  mr::IkForm form;
  arma::mat M, screws, T;
  arma::vec lower, upper;
  std::optional<arma::vec> reference;
  bool wlo = false;
  mr::AnalyticIkOptions opts;
  try {
    const std::string f = in.at("form").get<std::string>();
    if (f != "space" && f != "body") throw Bad("form must be space or body");
    form = f == "space" ? mr::IkForm::Space : mr::IkForm::Body;
    screws = matrix(in.at(form == mr::IkForm::Space ? "Slist" : "Blist"), "screws");
    M = matrix(in.at("M"), "M");
    T = matrix(in.at("T"), "T");
    lower = limits(in, "lower", screws.n_cols, -std::numeric_limits<double>::infinity());
    upper = limits(in, "upper", screws.n_cols, std::numeric_limits<double>::infinity());
    if (in.contains("reference")) reference = nums(in.at("reference"), "reference");
    wlo = in.value("within_limits_only", false);
    if (in.contains("tolerance")) opts.detection_tolerance = num(in.at("tolerance"), "tolerance");
  } catch (const std::exception& e) {
    return check.fail("fixture", "", e.what());
  }
  std::vector<mr::AnalyticIkSolution> sols;
  std::string family, err_cat, err_msg;
  try {
    mr::AnalyticIkSolver s(form, M, screws, lower, upper, opts);
    mr::AnalyticIkQuery q;
    q.reference = reference;
    q.within_limits_only = wlo;
    sols = s.solve(T, q);
    family = mr::IkFamilyName(s.family());
  } catch (const std::exception& e) {
    err_cat = category_of(e);
    err_msg = e.what();
  }
  if (c.contains("expected_error")) {
    const std::string want = c.at("expected_error").get<std::string>();
    if (err_cat.empty()) return check.fail("error", "", "expected error " + want + " but the call succeeded");
    if (err_cat != want) check.fail("error", "", "expected error " + want + ", got " + err_cat + ": " + err_msg);
    return;
  }
  if (!err_cat.empty()) return check.fail("error", "", "unexpected error " + err_cat + ": " + err_msg);
  const json& exp = c.at("expected");
  if (exp.contains("family") && exp.at("family").get<std::string>() != family)
    check.fail("family", "family", "family " + family + ", expected " + exp.at("family").get<std::string>());
  for (std::size_t k = 0; k < sols.size(); ++k) {
    const auto& s = sols[k];
    arma::vec th(std::vector<double>(s.theta.begin(), s.theta.end()));
    if (s.exact) {
      try {
        arma::mat F = form == mr::IkForm::Space ? mr::FKinSpace(M, screws, th) : mr::FKinBody(M, screws, th);
        const double e = arma::abs(F - T).max();
        check.max_abs = std::max(check.max_abs, e);
        if (!(e <= kFkTol))
          check.fail("fk", "theta", "solution " + std::to_string(k) + " is flagged exact but FK misses T by " + fmt(e));
      } catch (const std::exception& e) {
        check.fail("fk", "", std::string("FK failed: ") + e.what());
      }
    }
    if (s.within_limits)
      for (arma::uword i = 0; i < th.n_elem; ++i)
        if (!(th(i) >= lower(i) && th(i) <= upper(i)))
          check.fail("limits", "theta", "solution " + std::to_string(k) + " flagged within_limits lies outside");
    if (wlo && !s.within_limits)
      check.fail("limits", "within_limits", "a solution not within the limits in a within_limits_only query");
  }
  if (reference) {
    double prev = -1;
    for (const auto& s : sols) {
      double d = 0;
      for (int i = 0; i < 6; ++i) d += (s.theta[i] - (*reference)(i)) * (s.theta[i] - (*reference)(i));
      d = std::sqrt(d);
      if (d < prev - 1e-12) check.fail("order", "", "not sorted by distance to the reference");
      prev = d;
    }
  }
  if (exp.value("unreachable", false)) {
    if (sols.empty()) check.fail("count", "", "an unreachable target gave no solution");
    for (const auto& s : sols)
      if (s.exact) check.fail("flag", "exact", "an unreachable target gave an exact solution");
    return;
  }
  if (sols.size() > 8) check.fail("count", "solutions", "more than 8 solutions");
  std::vector<std::vector<double>> want, got;
  std::vector<std::array<bool, 3>> wf, gf;
  for (const auto& w : exp.at("solutions")) {
    want.push_back(w.at("theta").get<std::vector<double>>());
    wf.push_back({w.at("exact").get<bool>(), w.at("continuum").get<bool>(), w.at("within_limits").get<bool>()});
  }
  // the exact solutions are the expected set; least-squares answers of branches that do not
  // reach may come in addition (not exact)
  for (const auto& s : sols)
    if (s.exact) {
      got.emplace_back(s.theta.begin(), s.theta.end());
      gf.push_back({s.exact, s.continuum, s.within_limits});
    }
  if (got.size() != want.size()) {
    check.fail("count", "solutions", std::to_string(got.size()) + " exact solutions, expected " +
                                         std::to_string(want.size()) + ": got " + show(got));
    return;
  }
  auto ok = [&](std::size_t i, std::size_t j) { return close_mod(want[i], got[j], kIkTol) && wf[i] == gf[j]; };
  if (!matching(want.size(), got.size(), ok)) {
    for (std::size_t i = 0; i < want.size(); ++i) {
      bool any = false;
      for (std::size_t j = 0; j < got.size(); ++j) any = any || ok(i, j);
      if (!any) {
        std::string why = "no returned exact solution within 1e-6 (mod 2π)";
        for (std::size_t j = 0; j < got.size(); ++j)
          if (close_mod(want[i], got[j], kIkTol)) why = "matched by angle to " + std::to_string(j) + " but the flags differ";
        check.fail("value", "solutions", "expected solution " + std::to_string(i) + ": " + why + "; got " + show(got));
      }
    }
    if (check.passed()) check.fail("value", "solutions", "no one-to-one matching of the solutions");
  }
}

void record(const std::string& file, const std::string& fn, const json& c, const CaseCheck& check,
            std::map<std::string, Stats>& stats, std::vector<json>& failures) {
  Stats& st = stats[fn];
  ++st.cases;
  st.max_abs_err = std::max(st.max_abs_err, check.max_abs);
  if (check.passed()) {
    ++st.passed;
    return;
  }
  ++st.failed;
  const json id = c.contains("id") ? c.at("id") : json(nullptr);
  const std::string comment = c.value("comment", "");
  for (const auto& f : check.failures) {
    std::cout << "FAIL " << file << " " << fn << " case " << id.dump() << " (" << json(comment).dump()
              << ") " << f.kind << ": " << f.message << "\n";
    failures.push_back({{"file", file},
                        {"function", fn},
                        {"id", id},
                        {"comment", comment},
                        {"kind", f.kind},
                        {"output", f.output.empty() ? json(nullptr) : json(f.output)},
                        {"index", json::array()},
                        {"actual", nullptr},
                        {"expected", nullptr},
                        {"tolerance", {{"abs", kSpTol}, {"rel", 0.0}}},
                        {"message", f.message}});
  }
}

}  // namespace

void run_analytic_doc(const std::string& file, const json& doc, std::map<std::string, Stats>& stats,
                      std::vector<json>& failures, std::vector<json>& errors) {
  if (!doc.contains("cases") || !doc.at("cases").is_array()) {
    errors.push_back({{"file", file}, {"message", "\"cases\" missing or not a list"}});
    return;
  }
  const std::string kind = doc.value("kind", "");
  for (const json& c : doc.at("cases")) {
    CaseCheck check;
    std::string fn = "IKinAnalytic";
    if (kind == "subproblem_solutions") {
      fn = c.value("function", "");
      if (fn != "Subproblem1" && fn != "Subproblem2" && fn != "Subproblem3" && fn != "Subproblem4") {
        check.fail("fixture", "", "unknown function " + fn);
        if (fn.empty()) fn = "Subproblems";
      } else {
        sp_case(c, fn, check);
      }
    } else {
      ik_case(c, check);
    }
    record(file, fn, c, check, stats, failures);
  }
}

}  // namespace mrconf
