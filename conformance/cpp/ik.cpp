// The IK property cases (see ik.hpp): per case the error category when expected_error is
// given; otherwise success as expected, θ within the limits and, when success is true, the
// forward kinematics of θ (mr::FKinSpace / mr::FKinBody of the backend, not the solver's
// own) within the tolerance as KDL's diffRelative measures it, and θ within near_tol of
// thetalist_near when that is given.
#include "ik.hpp"

#include "analytic.hpp"

#include <modern_robotics/modern_robotics.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace mrconf {

namespace {

const char* const kFlags[] = {"robot", "random",     "near",  "body",        "redundant",
                              "continuous", "norms", "edge", "unreachable", "error"};
constexpr double kFkSlack = 1e-12;

struct Bad : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double num(const json& v, const std::string& what) {
  auto x = number(v);
  if (!x) throw Bad(what + ": " + v.dump() + " is not a number");
  return *x;
}

arma::vec nums(const json& v, const std::string& what, double null_value = NAN,
               bool allow_null = false) {
  if (!v.is_array()) throw Bad(what + " missing or not a list");
  arma::vec out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    out(i) = (allow_null && v[i].is_null()) ? null_value : num(v[i], what);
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

mr::IkOptions options(const json& o) {
  if (!o.is_object() || !o.contains("tolerance")) throw Bad("options.tolerance missing");
  mr::IkOptions opts;
  const json& t = o.at("tolerance");
  if (t.contains("components") && !t.contains("eomg")) {
    opts.tolerance.kind = mr::IkTolerance::Kind::Components;
    opts.tolerance.components = num(t.at("components"), "tolerance.components");
  } else if (t.contains("eomg") && t.contains("ev")) {
    opts.tolerance.kind = mr::IkTolerance::Kind::Norms;
    opts.tolerance.eomg = num(t.at("eomg"), "tolerance.eomg");
    opts.tolerance.ev = num(t.at("ev"), "tolerance.ev");
  } else {
    throw Bad("options.tolerance: give components, or eomg and ev");
  }
  opts.max_iterations.reset();
  opts.max_time_s.reset();
  if (o.contains("max_iterations")) opts.max_iterations = o.at("max_iterations").get<std::size_t>();
  if (o.contains("max_time_s")) opts.max_time_s = num(o.at("max_time_s"), "max_time_s");
  if (o.contains("seed")) opts.seed = o.at("seed").get<std::uint64_t>();
  return opts;
}

std::string category_of(const std::exception& e) {
  if (dynamic_cast<const mr::dimension_mismatch*>(&e)) return "dimension_mismatch";
  if (dynamic_cast<const std::invalid_argument*>(&e)) return "invalid_argument";
  if (dynamic_cast<const std::runtime_error*>(&e)) return "singular";
  return "unknown";
}

// rotation vector of R_dᵀR and R_dᵀ(p − p_d), from the backend's MatrixLog3.
arma::vec diff_relative(const arma::mat& T, const arma::mat& F) {
  const arma::mat Rd = T.submat(0, 0, 2, 2);
  const arma::mat R = F.submat(0, 0, 2, 2);
  const arma::vec w = mr::so3ToVec(mr::MatrixLog3(Rd.t() * R));
  const arma::vec v = Rd.t() * (F.submat(0, 3, 2, 3) - T.submat(0, 3, 2, 3));
  return arma::join_cols(w, v);
}

void run_case(const json& c, CaseCheck& check) {
  if (c.contains("flags")) {
    for (const auto& f : c.at("flags")) {
      bool known = false;
      for (const char* k : kFlags) known = known || (f.is_string() && f.get<std::string>() == k);
      if (!known) return check.fail("flag", "", "unknown flag " + f.dump());
    }
  }
  if (!c.contains("input") || !c.at("input").is_object())
    return check.fail("fixture", "", "\"input\" missing");
  const json& in = c.at("input");
  const bool has_exp = c.contains("expected"), has_err = c.contains("expected_error");
  if (has_exp == has_err)
    return check.fail("fixture", "", "give exactly one of \"expected\" and \"expected_error\"");
  mr::IkForm form;
  arma::mat M, screws, T;
  arma::vec lo, hi, guess;
  mr::IkOptions opts;
  try {
    const std::string f = in.value("form", "");
    if (f != "space" && f != "body") throw Bad("form must be \"space\" or \"body\"");
    form = f == "space" ? mr::IkForm::Space : mr::IkForm::Body;
    const char* key = form == mr::IkForm::Space ? "Slist" : "Blist";
    M = matrix(in.at("M"), "M");
    screws = matrix(in.at(key), key);
    if (screws.n_rows == 0) screws.set_size(6, 0);
    const double inf = std::numeric_limits<double>::infinity();
    lo = nums(in.at("lower"), "lower", -inf, true);
    hi = nums(in.at("upper"), "upper", inf, true);
    T = matrix(in.at("T"), "T");
    guess = nums(in.at("thetalist0"), "thetalist0");
    opts = options(in.at("options"));
  } catch (const std::exception& e) {
    return check.fail("fixture", "", e.what());
  }
  arma::vec theta;
  mr::IkReport report;
  std::string err_cat, err_msg;
  try {
    mr::IkSolver solver(form, M, screws, lo, hi, opts);
    report = solver.solve(T, guess, theta);
  } catch (const std::exception& e) {
    err_cat = category_of(e);
    err_msg = e.what();
  }
  if (has_err) {
    const std::string want = c.at("expected_error").get<std::string>();
    if (err_cat.empty())
      check.fail("error", "", "expected error " + want + " but the call succeeded");
    else if (err_cat != want)
      check.fail("error", "", "expected error " + want + ", got " + err_cat + ": " + err_msg);
    return;
  }
  if (!err_cat.empty()) return check.fail("error", "", "unexpected error " + err_cat + ": " + err_msg);
  const json& exp = c.at("expected");
  if (!exp.contains("success") || !exp.at("success").is_boolean())
    return check.fail("fixture", "", "expected.success missing");
  const bool want = exp.at("success").get<bool>();
  if (report.success != want)
    check.fail("success", "success",
               std::string("success ") + (report.success ? "true" : "false") + " expected " +
                   (want ? "true" : "false") + " (max error " + fmt(report.max_error()) +
                   " after " + std::to_string(report.iterations) + " iterations, " +
                   std::to_string(report.restarts) + " restarts)");
  for (arma::uword i = 0; i < theta.n_elem; ++i)
    if (!(theta(i) >= lo(i) && theta(i) <= hi(i)))
      check.fail("limits", "thetalist",
                 "theta[" + std::to_string(i) + "] = " + fmt(theta(i)) + " outside [" + fmt(lo(i)) +
                     ", " + fmt(hi(i)) + "]");
  if (!(want && report.success)) return;
  const arma::mat F =
      form == mr::IkForm::Space ? mr::FKinSpace(M, screws, theta) : mr::FKinBody(M, screws, theta);
  const arma::vec e = diff_relative(T, F);
  bool ok;
  if (opts.tolerance.kind == mr::IkTolerance::Kind::Components) {
    ok = arma::abs(e).max() <= opts.tolerance.components + kFkSlack;
  } else {
    ok = arma::norm(e.subvec(0, 2)) <= opts.tolerance.eomg + kFkSlack &&
         arma::norm(e.subvec(3, 5)) <= opts.tolerance.ev + kFkSlack;
  }
  check.max_abs = std::max(check.max_abs, arma::abs(e).max());
  if (!ok) check.fail("fk", "thetalist", "FK of the answer misses the target (max component " +
                                             fmt(arma::abs(e).max()) + ")");
  if (exp.contains("thetalist_near")) {
    const double tol = exp.contains("near_tol") ? num(exp.at("near_tol"), "near_tol") : 1e-6;
    arma::vec near;
    try {
      near = nums(exp.at("thetalist_near"), "thetalist_near");
    } catch (const std::exception& ex) {
      return check.fail("fixture", "", ex.what());
    }
    if (near.n_elem != theta.n_elem)
      return check.fail("fixture", "", "thetalist_near has the wrong length");
    for (arma::uword i = 0; i < near.n_elem; ++i)
      if (!(std::abs(theta(i) - near(i)) <= tol))
        check.fail("near", "thetalist",
                   "theta[" + std::to_string(i) + "] = " + fmt(theta(i)) +
                       " is not the nearby solution " + fmt(near(i)));
  }
}

}  // namespace

void run_ik_doc(const std::string& file, const json& doc, IkRun& run) {
  if (doc.contains("kind") && (doc.at("kind") == "subproblem_solutions" || doc.at("kind") == "ik_all_solutions"))
    return run_analytic_doc(file, doc, run.analytic, run.failures, run.errors);
  if (!doc.contains("kind") || doc.at("kind") != "ik_properties") {
    run.errors.push_back({{"file", file}, {"message", "an IKSolver fixture needs \"kind\": \"ik_properties\""}});
    return;
  }
  if (!doc.contains("cases") || !doc.at("cases").is_array()) {
    run.errors.push_back({{"file", file}, {"message", "\"cases\" missing or not a list"}});
    return;
  }
  for (const json& c : doc.at("cases")) {
    CaseCheck check;
    const json id = c.contains("id") ? c.at("id") : json(nullptr);
    const std::string comment = c.value("comment", "");
    run_case(c, check);
    ++run.stats.cases;
    run.stats.max_abs_err = std::max(run.stats.max_abs_err, check.max_abs);
    if (check.passed()) {
      ++run.stats.passed;
      continue;
    }
    ++run.stats.failed;
    for (const auto& f : check.failures) {
      std::cout << "FAIL " << file << " " << kIkFunction << " case " << id.dump() << " ("
                << json(comment).dump() << ") " << f.kind << ": " << f.message << "\n";
      run.failures.push_back({{"file", file},
                              {"function", kIkFunction},
                              {"id", id},
                              {"comment", comment},
                              {"kind", f.kind},
                              {"output", f.output.empty() ? json(nullptr) : json(f.output)},
                              {"index", json::array()},
                              {"actual", nullptr},
                              {"expected", nullptr},
                              {"tolerance", {{"abs", 0.0}, {"rel", 0.0}}},
                              {"message", f.message}});
    }
  }
}

void run_ik_dir(const std::filesystem::path& dir, IkRun& run) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& p : files) {
    ++run.files;
    std::ifstream in(p);
    json doc;
    try {
      doc = json::parse(in);
    } catch (const json::exception& e) {
      run.errors.push_back({{"file", p.string()}, {"message", std::string("not valid JSON: ") + e.what()}});
      continue;
    }
    run_ik_doc(p.string(), doc, run);
  }
}

}  // namespace mrconf
