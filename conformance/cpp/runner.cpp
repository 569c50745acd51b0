/// \file runner.cpp
/// \brief The C++ conformance runner: runs every fixture (format 1, docs/SPEC.md §4)
/// through the `mr::` API of docs/SPEC.md §1 and reports every failing element.
///
///     mr_conformance_cpp  [FIXTURE_DIR_OR_FILE] [--json OUT.json] [--backend NAME] [--quiet]
///     mr_conformance_capi ...   (the same source, built against modern_robotics::rust)
///
/// Written only against <modern_robotics/modern_robotics.hpp>, so it compiles unchanged
/// against the C++ library (modern_robotics::cpp) and against the header-only layer over
/// the C ABI (modern_robotics::rust). See conformance/RUNNERS.md.
#include <modern_robotics/modern_robotics.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "check.hpp"
#include "inputs.hpp"
#include "urdf.hpp"
#include "ik.hpp"

#ifndef MR_CONFORMANCE_BACKEND
#define MR_CONFORMANCE_BACKEND "cpp"
#endif

namespace fs = std::filesystem;
using mrconf::json;
using mrconf::Out;

namespace {

using mrconf::CategoryError;
using mrconf::FixtureError;
using mrconf::Inputs;

Out matrix(const arma::mat& m) {
  std::vector<double> d;
  d.reserve(m.n_elem);
  for (arma::uword i = 0; i < m.n_rows; ++i)
    for (arma::uword j = 0; j < m.n_cols; ++j) d.push_back(m(i, j));
  return Out::of_matrix(m.n_rows, m.n_cols, std::move(d));
}

Out vector(const arma::vec& v) {
  return Out::of_vector(std::vector<double>(v.begin(), v.end()));
}

Out frames(const std::vector<arma::mat>& list) {
  std::vector<Out> out;
  out.reserve(list.size());
  for (const auto& m : list) out.push_back(matrix(m));
  return Out::of_frames(std::move(out));
}

using Outputs = std::vector<std::pair<std::string, Out>>;
using Call = std::function<Outputs(const Inputs&)>;

Outputs one(Out o) { return {{"result", std::move(o)}}; }

/// One entry per function of the reference (47), keyed by the textbook name.
const std::map<std::string, Call>& dispatch() {
  static const std::map<std::string, Call> table = {
      // --- Chapter 3: rigid-body motions ---
      {"NearZero", [](const Inputs& in) { return one(Out::of_bool(mr::NearZero(in.num("z")))); }},
      {"Normalize", [](const Inputs& in) { return one(vector(mr::Normalize(in.vec("V")))); }},
      {"RotInv", [](const Inputs& in) { return one(matrix(mr::RotInv(in.mat("R")))); }},
      {"VecToso3", [](const Inputs& in) { return one(matrix(mr::VecToso3(in.vec("omg")))); }},
      {"so3ToVec", [](const Inputs& in) { return one(vector(mr::so3ToVec(in.mat("so3mat")))); }},
      {"AxisAng3",
       [](const Inputs& in) {
         auto r = mr::AxisAng3(in.vec("expc3"));
         return Outputs{{"omghat", vector(r.first)}, {"theta", Out::of_scalar(r.second)}};
       }},
      {"MatrixExp3", [](const Inputs& in) { return one(matrix(mr::MatrixExp3(in.mat("so3mat")))); }},
      {"MatrixLog3", [](const Inputs& in) { return one(matrix(mr::MatrixLog3(in.mat("R")))); }},
      {"RpToTrans",
       [](const Inputs& in) {
         const arma::mat R = in.mat("R");
         const arma::vec p = in.vec("p");
         return one(matrix(mr::RpToTrans(R, p)));
       }},
      {"TransToRp",
       [](const Inputs& in) {
         auto r = mr::TransToRp(in.mat("T"));
         return Outputs{{"R", matrix(r.first)}, {"p", vector(r.second)}};
       }},
      {"TransInv", [](const Inputs& in) { return one(matrix(mr::TransInv(in.mat("T")))); }},
      {"VecTose3", [](const Inputs& in) { return one(matrix(mr::VecTose3(in.vec("V")))); }},
      {"se3ToVec", [](const Inputs& in) { return one(vector(mr::se3ToVec(in.mat("se3mat")))); }},
      {"Adjoint", [](const Inputs& in) { return one(matrix(mr::Adjoint(in.mat("T")))); }},
      {"ScrewToAxis",
       [](const Inputs& in) {
         const arma::vec q = in.vec("q");
         const arma::vec s = in.vec("s");
         const double h = in.num("h");
         return one(vector(mr::ScrewToAxis(q, s, h)));
       }},
      {"AxisAng6",
       [](const Inputs& in) {
         auto r = mr::AxisAng6(in.vec("expc6"));
         return Outputs{{"S", vector(r.first)}, {"theta", Out::of_scalar(r.second)}};
       }},
      {"MatrixExp6", [](const Inputs& in) { return one(matrix(mr::MatrixExp6(in.mat("se3mat")))); }},
      {"MatrixLog6", [](const Inputs& in) { return one(matrix(mr::MatrixLog6(in.mat("T")))); }},
      {"ProjectToSO3", [](const Inputs& in) { return one(matrix(mr::ProjectToSO3(in.mat("mat")))); }},
      {"ProjectToSE3", [](const Inputs& in) { return one(matrix(mr::ProjectToSE3(in.mat("mat")))); }},
      {"DistanceToSO3",
       [](const Inputs& in) { return one(Out::of_scalar(mr::DistanceToSO3(in.mat("mat")))); }},
      {"DistanceToSE3",
       [](const Inputs& in) { return one(Out::of_scalar(mr::DistanceToSE3(in.mat("mat")))); }},
      {"TestIfSO3", [](const Inputs& in) { return one(Out::of_bool(mr::TestIfSO3(in.mat("mat")))); }},
      {"TestIfSE3", [](const Inputs& in) { return one(Out::of_bool(mr::TestIfSE3(in.mat("mat")))); }},
      {"ad", [](const Inputs& in) { return one(matrix(mr::ad(in.vec("V")))); }},

      // --- Chapter 4: forward kinematics ---
      {"FKinBody",
       [](const Inputs& in) {
         const arma::mat M = in.mat("M");
         const arma::mat B = in.mat("Blist");
         const arma::vec th = in.vec("thetalist");
         return one(matrix(mr::FKinBody(M, B, th)));
       }},
      {"FKinSpace",
       [](const Inputs& in) {
         const arma::mat M = in.mat("M");
         const arma::mat S = in.mat("Slist");
         const arma::vec th = in.vec("thetalist");
         return one(matrix(mr::FKinSpace(M, S, th)));
       }},

      // --- Chapter 5: velocity kinematics ---
      {"JacobianBody",
       [](const Inputs& in) {
         const arma::mat B = in.mat("Blist");
         const arma::vec th = in.vec("thetalist");
         return one(matrix(mr::JacobianBody(B, th)));
       }},
      {"JacobianSpace",
       [](const Inputs& in) {
         const arma::mat S = in.mat("Slist");
         const arma::vec th = in.vec("thetalist");
         return one(matrix(mr::JacobianSpace(S, th)));
       }},

      // --- Chapter 6: inverse kinematics ---
      {"IKinBody",
       [](const Inputs& in) {
         const arma::mat B = in.mat("Blist");
         const arma::mat M = in.mat("M");
         const arma::mat T = in.mat("T");
         const arma::vec th0 = in.vec("thetalist0");
         const double eomg = in.num("eomg");
         const double ev = in.num("ev");
         auto r = mr::IKinBody(B, M, T, th0, eomg, ev);
         return Outputs{{"thetalist", vector(r.first)}, {"success", Out::of_bool(r.second)}};
       }},
      {"IKinSpace",
       [](const Inputs& in) {
         const arma::mat S = in.mat("Slist");
         const arma::mat M = in.mat("M");
         const arma::mat T = in.mat("T");
         const arma::vec th0 = in.vec("thetalist0");
         const double eomg = in.num("eomg");
         const double ev = in.num("ev");
         auto r = mr::IKinSpace(S, M, T, th0, eomg, ev);
         return Outputs{{"thetalist", vector(r.first)}, {"success", Out::of_bool(r.second)}};
       }},

      // --- Chapter 8: dynamics ---
      {"InverseDynamics",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         ddth = in.vec("ddthetalist"), g = in.vec("g"), ftip = in.vec("Ftip");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         return one(vector(mr::InverseDynamics(th, dth, ddth, g, ftip, ml, gl, S)));
       }},
      {"MassMatrix",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         return one(matrix(mr::MassMatrix(th, ml, gl, S)));
       }},
      {"VelQuadraticForces",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         return one(vector(mr::VelQuadraticForces(th, dth, ml, gl, S)));
       }},
      {"GravityForces",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), g = in.vec("g");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         return one(vector(mr::GravityForces(th, g, ml, gl, S)));
       }},
      {"EndEffectorForces",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), ftip = in.vec("Ftip");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         return one(vector(mr::EndEffectorForces(th, ftip, ml, gl, S)));
       }},
      {"ForwardDynamics",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         tau = in.vec("taulist"), g = in.vec("g"), ftip = in.vec("Ftip");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         return one(vector(mr::ForwardDynamics(th, dth, tau, g, ftip, ml, gl, S)));
       }},
      {"EulerStep",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         ddth = in.vec("ddthetalist");
         const double dt = in.num("dt");
         auto r = mr::EulerStep(th, dth, ddth, dt);
         return Outputs{{"thetalist", vector(r.first)}, {"dthetalist", vector(r.second)}};
       }},
      {"InverseDynamicsTrajectory",
       [](const Inputs& in) {
         const arma::mat S = in.mat("Slist");
         const std::size_t n = S.n_cols;
         const arma::mat th = in.mat("thetamat", n), dth = in.mat("dthetamat", n),
                         ddth = in.mat("ddthetamat", n), ftip = in.mat("Ftipmat", 6);
         const arma::vec g = in.vec("g");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         return one(matrix(mr::InverseDynamicsTrajectory(th, dth, ddth, g, ftip, ml, gl, S)));
       }},
      {"ForwardDynamicsTrajectory",
       [](const Inputs& in) {
         const arma::mat S = in.mat("Slist");
         const std::size_t n = S.n_cols;
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"), g = in.vec("g");
         const arma::mat tau = in.mat("taumat", n), ftip = in.mat("Ftipmat", 6);
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const double dt = in.num("dt");
         const int int_res = in.integer("intRes");
         auto r = mr::ForwardDynamicsTrajectory(th, dth, tau, g, ftip, ml, gl, S, dt, int_res);
         return Outputs{{"thetamat", matrix(r.first)}, {"dthetamat", matrix(r.second)}};
       }},

      // --- Chapter 9: trajectory generation ---
      {"CubicTimeScaling",
       [](const Inputs& in) {
         const double Tf = in.num("Tf"), t = in.num("t");
         return one(Out::of_scalar(mr::CubicTimeScaling(Tf, t)));
       }},
      {"QuinticTimeScaling",
       [](const Inputs& in) {
         const double Tf = in.num("Tf"), t = in.num("t");
         return one(Out::of_scalar(mr::QuinticTimeScaling(Tf, t)));
       }},
      {"JointTrajectory",
       [](const Inputs& in) {
         const arma::vec a = in.vec("thetastart"), b = in.vec("thetaend");
         const double Tf = in.num("Tf");
         const int N = in.integer("N"), method = in.integer("method");
         return one(matrix(mr::JointTrajectory(a, b, Tf, N, method)));
       }},
      {"ScrewTrajectory",
       [](const Inputs& in) {
         const arma::mat a = in.mat("Xstart"), b = in.mat("Xend");
         const double Tf = in.num("Tf");
         const int N = in.integer("N"), method = in.integer("method");
         return one(frames(mr::ScrewTrajectory(a, b, Tf, N, method)));
       }},
      {"CartesianTrajectory",
       [](const Inputs& in) {
         const arma::mat a = in.mat("Xstart"), b = in.mat("Xend");
         const double Tf = in.num("Tf");
         const int N = in.integer("N"), method = in.integer("method");
         return one(frames(mr::CartesianTrajectory(a, b, Tf, N, method)));
       }},

      // --- Chapter 11: control ---
      {"ComputedTorque",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         eint = in.vec("eint"), g = in.vec("g");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         const arma::vec thd = in.vec("thetalistd"), dthd = in.vec("dthetalistd"),
                         ddthd = in.vec("ddthetalistd");
         const double Kp = in.num("Kp"), Ki = in.num("Ki"), Kd = in.num("Kd");
         return one(vector(
             mr::ComputedTorque(th, dth, eint, g, ml, gl, S, thd, dthd, ddthd, Kp, Ki, Kd)));
       }},
      {"SimulateControl",
       [](const Inputs& in) {
         const arma::mat S = in.mat("Slist");
         const std::size_t n = S.n_cols;
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"), g = in.vec("g");
         const arma::mat ftip = in.mat("Ftipmat", 6);
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat thd = in.mat("thetamatd", n), dthd = in.mat("dthetamatd", n),
                         ddthd = in.mat("ddthetamatd", n);
         const arma::vec gt = in.vec("gtilde");
         const auto mtl = in.mats("Mtildelist"), gtl = in.mats("Gtildelist");
         const double Kp = in.num("Kp"), Ki = in.num("Ki"), Kd = in.num("Kd"),
                      dt = in.num("dt");
         const int int_res = in.integer("intRes");
         auto r = mr::SimulateControl(th, dth, g, ftip, ml, gl, S, thd, dthd, ddthd, gt, mtl, gtl,
                                      Kp, Ki, Kd, dt, int_res);
         return Outputs{{"taumat", matrix(r.first)}, {"thetamat", matrix(r.second)}};
       }},
  };
  return table;
}

/// Beyond the reference: the derivatives of the kinematics and dynamics (docs/SPEC.md §10),
/// dispatched as the reference's functions are (inputs by the reference's names; several
/// outputs by name, as EulerStep's).
const std::map<std::string, Call>& derivatives_dispatch() {
  static const std::map<std::string, Call> table = {
      {"JacobianSpaceDot",
       [](const Inputs& in) {
         const arma::mat S = in.mat("Slist");
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist");
         return one(matrix(mr::JacobianSpaceDot(S, th, dth)));
       }},
      {"JacobianBodyDot",
       [](const Inputs& in) {
         const arma::mat B = in.mat("Blist");
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist");
         return one(matrix(mr::JacobianBodyDot(B, th, dth)));
       }},
      {"InverseDynamicsDerivatives",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         ddth = in.vec("ddthetalist"), g = in.vec("g"), ftip = in.vec("Ftip");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         auto r = mr::InverseDynamicsDerivatives(th, dth, ddth, g, ftip, ml, gl, S);
         return Outputs{{"dtau_dtheta", matrix(r.first)}, {"dtau_ddtheta", matrix(r.second)}};
       }},
      {"ForwardDynamicsDerivatives",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         tau = in.vec("taulist"), g = in.vec("g"), ftip = in.vec("Ftip");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         auto r = mr::ForwardDynamicsDerivatives(th, dth, tau, g, ftip, ml, gl, S);
         return Outputs{{"dddtheta_dtheta", matrix(std::get<0>(r))},
                        {"dddtheta_ddtheta", matrix(std::get<1>(r))},
                        {"dddtheta_dtau", matrix(std::get<2>(r))}};
       }},
      {"EulerStepDerivatives",
       [](const Inputs& in) {
         const arma::vec th = in.vec("thetalist"), dth = in.vec("dthetalist"),
                         tau = in.vec("taulist"), g = in.vec("g"), ftip = in.vec("Ftip");
         const auto ml = in.mats("Mlist"), gl = in.mats("Glist");
         const arma::mat S = in.mat("Slist");
         const double dt = in.num("dt");
         auto r = mr::EulerStepDerivatives(th, dth, tau, g, ftip, ml, gl, S, dt);
         return Outputs{{"A", matrix(r.first)}, {"B", matrix(r.second)}};
       }},
  };
  return table;
}

/// The call of a fixture function: one of the reference's 47, a derivative or a URDF
/// function; null for an unknown name.
const Call* find_call(const std::string& function) {
  if (auto it = dispatch().find(function); it != dispatch().end()) return &it->second;
  if (auto it = derivatives_dispatch().find(function); it != derivatives_dispatch().end())
    return &it->second;
  if (auto it = mrconf::urdf_dispatch().find(function); it != mrconf::urdf_dispatch().end())
    return &it->second;
  return nullptr;
}

/// The outcome of one call: outputs, or an error category, or a failure to report.
struct Outcome {
  bool ok = false;
  Outputs outputs;
  std::string category;       ///< set when the call raised a shared category
  std::string message;        ///< the exception's message
  std::string fixture_error;  ///< set when the fixture is unusable
  std::string other_error;    ///< set for any exception outside the three categories
};

Outcome invoke(const Call& call, const Inputs& in) {
  Outcome o;
  try {
    o.outputs = call(in);
    o.ok = true;
  } catch (const CategoryError& e) {
    o.category = e.category;
    o.message = e.message;
  } catch (const FixtureError& e) {
    o.fixture_error = e.message;
  } catch (const mr::dimension_mismatch& e) {
    o.category = "dimension_mismatch";
    o.message = e.what();
  } catch (const mr::invalid_value& e) {
    o.category = "invalid_argument";
    o.message = e.what();
  } catch (const mr::singular_error& e) {
    o.category = "singular";
    o.message = e.what();
  } catch (const std::exception& e) {
    o.other_error = std::string("exception outside the mr:: categories: ") + e.what();
  } catch (...) {
    o.other_error = "unknown exception";
  }
  return o;
}

struct Options {
  std::string fixtures = "fixtures";
  std::string json_path;
  std::string backend = MR_CONFORMANCE_BACKEND;
  bool quiet = false;
};

struct Run {
  std::string backend;
  std::size_t files = 0;
  std::map<std::string, mrconf::Stats> stats;
  json failures = json::array();
  json errors = json::array();

  void error(const std::string& file, const std::string& message) {
    std::cerr << "ERROR " << file << ": " << message << "\n";
    errors.push_back({{"file", file}, {"message", message}});
  }
};

// Adds the results of the IK property cases (ik.hpp) to the run.
void merge_ik(Run& run, const mrconf::IkRun& ik) {
  run.files += ik.files;
  for (const auto& [name, a] : ik.analytic) {
    mrconf::Stats& s = run.stats[name];
    s.cases += a.cases;
    s.passed += a.passed;
    s.failed += a.failed;
    s.max_abs_err = std::max(s.max_abs_err, a.max_abs_err);
  }
  if (ik.stats.cases == 0 && ik.errors.empty()) {
    for (const auto& f : ik.failures) run.failures.push_back(f);
    return;
  }
  mrconf::Stats& s = run.stats[mrconf::kIkFunction];
  s.cases += ik.stats.cases;
  s.passed += ik.stats.passed;
  s.failed += ik.stats.failed;
  s.max_abs_err = std::max(s.max_abs_err, ik.stats.max_abs_err);
  for (const auto& f : ik.failures) run.failures.push_back(f);
  for (const auto& e : ik.errors) run.error(e.at("file").get<std::string>(), e.at("message").get<std::string>());
}

std::string index_text(const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t i = 0; i < idx.size(); ++i) s += (i ? ", " : "") + std::to_string(idx[i]);
  return s;
}

void run_case(Run& run, const std::string& file, const std::string& function, const json& c,
              mrconf::Tol file_tol) {
  static const json empty = json::object();
  const json& obj = c.is_object() ? c : empty;
  const json id = obj.contains("id") ? obj.at("id") : json(nullptr);
  const std::string comment =
      obj.contains("comment") && obj.at("comment").is_string() ? obj.at("comment").get<std::string>() : "";
  mrconf::CaseCheck check;
  mrconf::Tol tol = file_tol;

  bool flags_ok = true;
  if (obj.contains("flags")) {
    const json& fl = obj.at("flags");
    if (!fl.is_array()) {
      flags_ok = false;
      check.fail("fixture", "", "\"flags\" is not a list");
    } else {
      for (const json& f : fl)
        if (!f.is_string() || !mrconf::one_of(f.get<std::string>(), mrconf::kFlags)) {
          flags_ok = false;
          check.fail("flag", "", "unknown flag " + f.dump());
        }
    }
  }
  if (obj.contains("tolerance")) {
    auto [t, err] = mrconf::Tol::parse(obj.at("tolerance"), file_tol);
    if (err.empty())
      tol = t;
    else
      check.fail("fixture", "", err);
  }
  const bool has_input = obj.contains("input") && obj.at("input").is_object();
  const bool has_expected = obj.contains("expected");
  const bool has_error = obj.contains("expected_error");
  if (!flags_ok) {
    // An unknown flag fails the case without running it.
  } else if (!has_input) {
    check.fail("fixture", "", "\"input\" missing or not an object");
  } else if (has_expected && has_error) {
    check.fail("fixture", "", "both \"expected\" and \"expected_error\"");
  } else if (!has_expected && !has_error) {
    check.fail("fixture", "", "neither \"expected\" nor \"expected_error\"");
  } else {
    const Inputs in(obj.at("input"));
    const Outcome o = invoke(*find_call(function), in);
    if (!o.fixture_error.empty()) {
      check.fail("fixture", "", o.fixture_error);
    } else if (!o.other_error.empty()) {
      check.fail("exception", "", o.other_error);
    } else if (has_error) {
      const json& cat = obj.at("expected_error");
      if (!cat.is_string() || !mrconf::one_of(cat.get<std::string>(), mrconf::kCategories)) {
        check.fail("fixture", "", "unknown error category " + cat.dump());
      } else if (o.ok) {
        check.fail("error", "", "expected error " + cat.get<std::string>() + " but the call succeeded");
      } else if (o.category != cat.get<std::string>()) {
        check.fail("error", "",
                   "expected error " + cat.get<std::string>() + ", got " + o.category + ": " + o.message);
      }
    } else if (!o.ok) {
      check.fail("error", "", "unexpected error " + o.category + ": " + o.message);
    } else {
      const json& exp = obj.at("expected");
      if (!exp.is_object() || exp.empty()) {
        check.fail("fixture", "", "\"expected\" is not a non-empty object");
      } else {
        for (auto it = exp.begin(); it != exp.end(); ++it) {
          const Out* actual = nullptr;
          std::string names;
          for (const auto& [k, v] : o.outputs) {
            names += (names.empty() ? "" : ", ") + k;
            if (k == it.key()) actual = &v;
          }
          if (actual)
            check.compare(it.key(), *actual, it.value(), tol);
          else
            check.fail("fixture", it.key(),
                       function + " has no output '" + it.key() + "' (outputs: " + names + ")");
        }
      }
    }
  }

  mrconf::Stats& s = run.stats[function];
  ++s.cases;
  s.max_abs_err = std::max(s.max_abs_err, check.max_abs);
  s.max_rel_err = std::max(s.max_rel_err, check.max_rel);
  if (check.passed()) {
    ++s.passed;
    return;
  }
  ++s.failed;
  for (const auto& f : check.failures) {
    std::cout << "FAIL " << file << " " << function << " case " << id.dump() << " ("
              << json(comment).dump() << ")";
    if (!f.output.empty()) std::cout << " " << f.output;
    if (!f.output.empty() && !f.index.empty()) std::cout << "[" << index_text(f.index) << "]";
    std::cout << ":";
    if (f.kind == "value") std::cout << " actual " << f.actual.dump() << " expected " << f.expected.dump();
    std::cout << " tol(abs " << mrconf::fmt(tol.abs) << ", rel " << mrconf::fmt(tol.rel) << ") "
              << f.kind << ": " << f.message << "\n";
    run.failures.push_back({{"file", file},
                            {"function", function},
                            {"id", id},
                            {"comment", comment},
                            {"kind", f.kind},
                            {"output", f.output.empty() ? json(nullptr) : json(f.output)},
                            {"index", f.index},
                            {"actual", f.actual},
                            {"expected", f.expected},
                            {"tolerance", {{"abs", mrconf::num_json(tol.abs)},
                                           {"rel", mrconf::num_json(tol.rel)}}},
                            {"message", f.message}});
  }
  if (check.suppressed > 0)
    std::cout << "FAIL " << file << " " << function << " case " << id.dump() << " ("
              << json(comment).dump() << "): ... and " << check.suppressed
              << " more failing elements\n";
}

void run_file(Run& run, const fs::path& path) {
  const std::string file = path.string();
  ++run.files;
  std::ifstream in(path);
  if (!in) return run.error(file, "cannot read");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    return run.error(file, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("format") || !doc.at("format").is_number_integer() ||
      doc.at("format").get<long>() != 1)
    return run.error(file, "not a format-1 fixture (\"format\": 1 missing)");
  if (!doc.contains("function") || !doc.at("function").is_string())
    return run.error(file, "\"function\" missing");
  const std::string function = doc.at("function").get<std::string>();
  if (function == mrconf::kIkFunction || function == "Subproblems" || function == "IKinAnalytic") {
    mrconf::IkRun ik;
    mrconf::run_ik_doc(file, doc, ik);
    return merge_ik(run, ik);
  }
  if (!find_call(function)) return run.error(file, "unknown function '" + function + "'");
  mrconf::Tol file_tol;
  if (doc.contains("tolerance")) {
    auto [t, err] = mrconf::Tol::parse(doc.at("tolerance"), file_tol);
    if (!err.empty()) return run.error(file, err);
    file_tol = t;
  }
  if (!doc.contains("cases") || !doc.at("cases").is_array())
    return run.error(file, "\"cases\" missing or not a list");
  for (const json& c : doc.at("cases")) run_case(run, file, function, c, file_tol);
}

[[noreturn]] void usage(const char* argv0) {
  std::cerr << "usage: " << argv0
            << " [FIXTURE_DIR_OR_FILE] [--json OUT.json] [--backend NAME] [--quiet]\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  Options opts;
  int positional = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      opts.json_path = argv[++i];
    } else if (a == "--backend" && i + 1 < argc) {
      opts.backend = argv[++i];
    } else if (a == "--quiet" || a == "-q") {
      opts.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      usage(argv[0]);
    } else if (++positional > 1) {
      usage(argv[0]);
    } else {
      opts.fixtures = a;
    }
  }

  Run run;
  run.backend = opts.backend;
  if (dispatch().size() != 47)
    run.error(argv[0], "the runner dispatches " + std::to_string(dispatch().size()) +
                           " functions, not the reference's 47");
  const fs::path root(opts.fixtures);
  std::error_code ec;
  if (fs::is_regular_file(root, ec)) {
    run_file(run, root);
  } else if (fs::is_directory(root, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(root, ec))
      if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) run.error(opts.fixtures, "no *.json fixture files");
    for (const auto& f : files) run_file(run, f);
    // Beyond the reference: robots imported from URDF (fixtures/urdf/), then the IK
    // property cases (fixtures/ik/), each run when its directory exists.
    std::vector<fs::path> urdf_files;
    if (fs::is_directory(root / "urdf", ec))
      for (const auto& e : fs::directory_iterator(root / "urdf", ec))
        if (e.is_regular_file() && e.path().extension() == ".json") urdf_files.push_back(e.path());
    std::sort(urdf_files.begin(), urdf_files.end());
    for (const auto& f : urdf_files) run_file(run, f);
    mrconf::IkRun ik;
    mrconf::run_ik_dir(root / "ik", ik);
    merge_ik(run, ik);
  } else {
    run.error(opts.fixtures, "cannot read: not a file or directory");
  }

  std::size_t cases = 0, passed = 0;
  for (const auto& [name, s] : run.stats) {
    cases += s.cases;
    passed += s.passed;
  }
  const std::size_t failed = cases - passed;
  if (cases == 0 && run.errors.empty()) run.error(opts.fixtures, "no cases");
  if (!opts.quiet) {
    for (const auto& [name, s] : run.stats) {
      char line[256];
      std::snprintf(line, sizeof line,
                    "%-28s %5zu cases %5zu passed %5zu failed  max abs %.2e  max rel %.2e",
                    name.c_str(), s.cases, s.passed, s.failed, s.max_abs_err, s.max_rel_err);
      std::cout << line << "\n";
    }
  }
  std::cout << run.backend << ": " << run.files << " files, " << cases << " cases, " << passed
            << " passed, " << failed << " failed, " << run.errors.size() << " errors\n";

  if (!opts.json_path.empty()) {
    json functions = json::object();
    for (const auto& [name, s] : run.stats)
      functions[name] = {{"cases", s.cases},
                         {"passed", s.passed},
                         {"failed", s.failed},
                         {"max_abs_err", s.max_abs_err},
                         {"max_rel_err", s.max_rel_err}};
    const json doc = {{"backend", run.backend},
                      {"fixtures", opts.fixtures},
                      {"summary",
                       {{"files", run.files},
                        {"cases", cases},
                        {"passed", passed},
                        {"failed", failed},
                        {"errors", run.errors.size()}}},
                      {"functions", functions},
                      {"failures", run.failures},
                      {"errors", run.errors}};
    const fs::path out(opts.json_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path(), ec);
    std::ofstream os(out);
    os << doc.dump(2) << "\n";
    if (!os) {
      std::cerr << "ERROR cannot write " << opts.json_path << "\n";
      return 2;
    }
  }
  return failed == 0 && run.errors.empty() ? 0 : 1;
}
