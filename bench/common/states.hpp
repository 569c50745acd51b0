// The benchmark states (build/bench/states.json, written by bench/python/make_states.py),
// read into plain row-major buffers so that every C++ harness (ours on Armadillo,
// Pinocchio on Eigen) starts from the very same numbers.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mrbench {

/// A dense matrix kept row-major, as the JSON file writes it.
struct Mat {
  std::size_t rows = 0;
  std::size_t cols = 0;
  std::vector<double> data;  // row-major
  double operator()(std::size_t r, std::size_t c) const { return data[r * cols + c]; }
};

/// One robot of the states file: its Modern Robotics parameters, the random states and the
/// Python reference's outputs on every state.
struct Robot {
  std::string name;
  std::size_t n = 0;
  std::vector<double> g;  // 3
  Mat M;                  // 4x4
  Mat Slist;              // 6xn
  std::vector<Mat> Mlist; // n+1 of 4x4
  std::vector<Mat> Glist; // n of 6x6
  double eomg = 0.0;
  double ev = 0.0;

  // States, one entry per state.
  std::vector<std::vector<double>> thetalist, dthetalist, ddthetalist, taulist, thetalist0;
  std::vector<Mat> se3mat, T, Tsd;

  // The reference's outputs.
  std::vector<Mat> exp6, log6, fk, jac, mass;
  std::vector<std::vector<double>> id, fd, ik;
  std::vector<bool> ik_success;
  // The derivative rows' 34-digit values (bench/python/derivative_oracle.py), entry (i, k) =
  // d output_i / d input_k: InverseDynamicsDerivatives' dtau/dtheta and dtau/ddtheta,
  // ForwardDynamicsDerivatives' dddtheta/dtheta, dddtheta/ddtheta and dddtheta/dtau = M^-1.
  std::vector<Mat> idd_dtheta, idd_ddtheta, fdd_dtheta, fdd_ddtheta, fdd_dtau;

  std::size_t count() const { return thetalist.size(); }
};

inline Mat to_mat(const nlohmann::json& j) {
  Mat m;
  m.rows = j.size();
  m.cols = m.rows ? j.at(0).size() : 0;
  m.data.reserve(m.rows * m.cols);
  for (const auto& row : j) {
    if (row.size() != m.cols) throw std::runtime_error("states.json: ragged matrix");
    for (const auto& x : row) m.data.push_back(x.get<double>());
  }
  return m;
}

inline std::vector<Mat> to_mats(const nlohmann::json& j) {
  std::vector<Mat> out;
  for (const auto& m : j) out.push_back(to_mat(m));
  return out;
}

inline std::vector<std::vector<double>> to_vecs(const nlohmann::json& j) {
  std::vector<std::vector<double>> out;
  for (const auto& v : j) out.push_back(v.get<std::vector<double>>());
  return out;
}

/// The states file's path: $MR_BENCH_STATES, else build/bench/states.json under the
/// current directory.
inline std::string states_path() {
  const char* env = std::getenv("MR_BENCH_STATES");
  return env && *env ? std::string(env) : std::string("build/bench/states.json");
}

inline std::vector<Robot> load_states(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path + " (run make bench, or set MR_BENCH_STATES)");
  nlohmann::json doc = nlohmann::json::parse(in);
  std::vector<Robot> robots;
  for (const auto& r : doc.at("robots")) {
    Robot rb;
    rb.name = r.at("name").get<std::string>();
    rb.n = r.at("n").get<std::size_t>();
    rb.g = r.at("g").get<std::vector<double>>();
    rb.M = to_mat(r.at("M"));
    rb.Slist = to_mat(r.at("Slist"));
    rb.Mlist = to_mats(r.at("Mlist"));
    rb.Glist = to_mats(r.at("Glist"));
    rb.eomg = doc.at("eomg").get<double>();
    rb.ev = doc.at("ev").get<double>();
    const auto& s = r.at("states");
    rb.thetalist = to_vecs(s.at("thetalist"));
    rb.dthetalist = to_vecs(s.at("dthetalist"));
    rb.ddthetalist = to_vecs(s.at("ddthetalist"));
    rb.taulist = to_vecs(s.at("taulist"));
    rb.thetalist0 = to_vecs(s.at("thetalist0"));
    rb.se3mat = to_mats(s.at("se3mat"));
    rb.T = to_mats(s.at("T"));
    rb.Tsd = to_mats(s.at("Tsd"));
    const auto& e = r.at("expected");
    rb.exp6 = to_mats(e.at("MatrixExp6"));
    rb.log6 = to_mats(e.at("MatrixLog6"));
    rb.fk = to_mats(e.at("FKinSpace"));
    rb.jac = to_mats(e.at("JacobianSpace"));
    rb.mass = to_mats(e.at("MassMatrix"));
    rb.id = to_vecs(e.at("InverseDynamics"));
    rb.fd = to_vecs(e.at("ForwardDynamics"));
    rb.ik = to_vecs(e.at("IKinSpace").at("thetalist"));
    rb.ik_success = e.at("IKinSpace").at("success").get<std::vector<bool>>();
    rb.idd_dtheta = to_mats(e.at("InverseDynamicsDerivatives").at("dtau_dtheta"));
    rb.idd_ddtheta = to_mats(e.at("InverseDynamicsDerivatives").at("dtau_ddtheta"));
    rb.fdd_dtheta = to_mats(e.at("ForwardDynamicsDerivatives").at("dddtheta_dtheta"));
    rb.fdd_ddtheta = to_mats(e.at("ForwardDynamicsDerivatives").at("dddtheta_ddtheta"));
    rb.fdd_dtau = to_mats(e.at("ForwardDynamicsDerivatives").at("dddtheta_dtau"));
    robots.push_back(std::move(rb));
  }
  return robots;
}

inline std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// Records the worst deviation from the reference over a check; |a - e| <= tol * max(1, |e|).
struct Checker {
  Checker(std::string what_, double tol_) : what(std::move(what_)), tol(tol_) {}
  std::string what;
  double tol;
  double worst = 0.0;
  std::size_t failures = 0;
  std::string first_failure;

  void operator()(double actual, double expected, const std::string& where) {
    const double scale = std::fabs(expected) > 1.0 ? std::fabs(expected) : 1.0;
    const double dev = std::fabs(actual - expected) / scale;
    if (!(dev <= tol)) {  // NaN counts as a failure
      if (failures == 0)
        first_failure = where + ": got " + fmt(actual) + ", expected " + fmt(expected);
      ++failures;
    }
    if (dev > worst || std::isnan(dev)) worst = dev;
  }
};

}  // namespace mrbench
