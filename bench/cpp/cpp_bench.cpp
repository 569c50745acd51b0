// Our C++ library (mr::, Armadillo) on the benchmark states: the "cpp" column of make bench.
//
// Reads build/bench/states.json ($MR_BENCH_STATES), checks every state against the Python
// reference's outputs (1e-9, relative above 1; IKinSpace's angles 1e-6, as the fixtures),
// and only then times MatrixExp6, MatrixLog6, FKinSpace, JacobianSpace, IKinSpace,
// InverseDynamics, MassMatrix and ForwardDynamics with Google Benchmark, one call per
// iteration on the next state in turn. The inputs are converted to Armadillo types once,
// before timing: a call's time is the library's, as a caller holding arma types sees it.
//
// With --worker, the same contestants ("cpp": the reference-shaped functions; "cpp_model":
// the reusable mr::Model) are served to the interleaved driver (bench/driver.py) over the
// line protocol of bench/common/worker.hpp instead of being timed by Google Benchmark.
//
// Usage: mr_cpp_bench [--check-only | --worker] [google-benchmark flags]
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <armadillo>
#include <benchmark/benchmark.h>

#include <modern_robotics/model.hpp>
#include <modern_robotics/modern_robotics.hpp>

#include "states.hpp"
#include "worker.hpp"

namespace {

using mrbench::Mat;

constexpr double kTol = 1e-9;
constexpr double kIkTol = 1e-6;

arma::mat to_arma(const Mat& m) {
  arma::mat out(m.rows, m.cols);
  for (std::size_t r = 0; r < m.rows; ++r)
    for (std::size_t c = 0; c < m.cols; ++c) out(r, c) = m(r, c);
  return out;
}

std::vector<arma::mat> to_arma(const std::vector<Mat>& ms) {
  std::vector<arma::mat> out;
  for (const Mat& m : ms) out.push_back(to_arma(m));
  return out;
}

std::vector<arma::vec> to_arma(const std::vector<std::vector<double>>& vs) {
  std::vector<arma::vec> out;
  for (const auto& v : vs) out.emplace_back(v);
  return out;
}

struct ArmaRobot {
  const mrbench::Robot* mr = nullptr;
  arma::mat M, Slist;
  std::vector<arma::mat> Mlist, Glist;
  arma::vec g, Ftip;
  std::vector<arma::vec> th, dth, ddth, tau, th0;
  std::vector<arma::mat> se3mat, T, Tsd;
};

ArmaRobot convert(const mrbench::Robot& r) {
  ArmaRobot a;
  a.mr = &r;
  a.M = to_arma(r.M);
  a.Slist = to_arma(r.Slist);
  a.Mlist = to_arma(r.Mlist);
  a.Glist = to_arma(r.Glist);
  a.g = arma::vec(r.g);
  a.Ftip = arma::zeros<arma::vec>(6);
  a.th = to_arma(r.thetalist);
  a.dth = to_arma(r.dthetalist);
  a.ddth = to_arma(r.ddthetalist);
  a.tau = to_arma(r.taulist);
  a.th0 = to_arma(r.thetalist0);
  a.se3mat = to_arma(r.se3mat);
  a.T = to_arma(r.T);
  a.Tsd = to_arma(r.Tsd);
  return a;
}

void cmp(mrbench::Checker& c, const arma::mat& actual, const Mat& expected, const std::string& at) {
  if (actual.n_rows != expected.rows || actual.n_cols != expected.cols) {
    c(NAN, 0.0, at + " (shape)");
    return;
  }
  for (std::size_t i = 0; i < expected.rows; ++i)
    for (std::size_t j = 0; j < expected.cols; ++j) c(actual(i, j), expected(i, j), at);
}

void cmp(mrbench::Checker& c, const arma::vec& actual, const std::vector<double>& expected, const std::string& at) {
  if (actual.n_elem != expected.size()) {
    c(NAN, 0.0, at + " (size)");
    return;
  }
  for (std::size_t i = 0; i < expected.size(); ++i) c(actual(i), expected[i], at);
}

bool check(const ArmaRobot& a) {
  const mrbench::Robot& r = *a.mr;
  mrbench::Checker ex("MatrixExp6", kTol), lg("MatrixLog6", kTol), fk("FKinSpace", kTol),
      jac("JacobianSpace", kTol), ik("IKinSpace", kIkTol), id("InverseDynamics", kTol), mm("MassMatrix", kTol),
      fd("ForwardDynamics", kTol);
  for (std::size_t s = 0; s < r.count(); ++s) {
    const std::string at = r.name + " state " + std::to_string(s);
    cmp(ex, mr::MatrixExp6(a.se3mat[s]), r.exp6[s], at);
    cmp(lg, mr::MatrixLog6(a.T[s]), r.log6[s], at);
    cmp(fk, mr::FKinSpace(a.M, a.Slist, a.th[s]), r.fk[s], at);
    cmp(jac, mr::JacobianSpace(a.Slist, a.th[s]), r.jac[s], at);
    const auto sol = mr::IKinSpace(a.Slist, a.M, a.Tsd[s], a.th0[s], r.eomg, r.ev);
    cmp(ik, sol.first, r.ik[s], at);
    ik(sol.second ? 1.0 : 0.0, r.ik_success[s] ? 1.0 : 0.0, at + " (success)");
    cmp(id, mr::InverseDynamics(a.th[s], a.dth[s], a.ddth[s], a.g, a.Ftip, a.Mlist, a.Glist, a.Slist), r.id[s], at);
    cmp(mm, mr::MassMatrix(a.th[s], a.Mlist, a.Glist, a.Slist), r.mass[s], at);
    cmp(fd, mr::ForwardDynamics(a.th[s], a.dth[s], a.tau[s], a.g, a.Ftip, a.Mlist, a.Glist, a.Slist), r.fd[s], at);
  }
  bool ok = true;
  for (const mrbench::Checker* c : {&ex, &lg, &fk, &jac, &ik, &id, &mm, &fd}) {
    std::printf("check %-6s %-16s worst %.2e over %zu states: %s\n", r.name.c_str(), c->what.c_str(), c->worst,
                r.count(), c->failures ? "FAIL" : "ok");
    if (c->failures) {
      std::printf("  %zu values off by more than %.0e; first: %s\n", c->failures, c->tol, c->first_failure.c_str());
      ok = false;
    }
  }
  return ok;
}

// The reusable mr::Model against the same reference values.
bool check_model(const ArmaRobot& a) {
  const mrbench::Robot& r = *a.mr;
  mr::Model model(a.M, a.Slist, a.Mlist, a.Glist);
  mrbench::Checker fk("Model FKinSpace", kTol), jac("Model Jacobian", kTol), id("Model InvDyn", kTol),
      mm("Model MassMatrix", kTol), fd("Model FwdDyn", kTol);
  arma::mat t(4, 4), js(6, r.n), m(r.n, r.n);
  arma::vec out(r.n);
  for (std::size_t s = 0; s < r.count(); ++s) {
    const std::string at = r.name + " state " + std::to_string(s);
    model.FKinSpace(a.th[s], t);
    cmp(fk, t, r.fk[s], at);
    model.JacobianSpace(a.th[s], js);
    cmp(jac, js, r.jac[s], at);
    model.InverseDynamics(a.th[s], a.dth[s], a.ddth[s], a.g, a.Ftip, out);
    cmp(id, out, r.id[s], at);
    model.MassMatrix(a.th[s], m);
    cmp(mm, m, r.mass[s], at);
    model.ForwardDynamics(a.th[s], a.dth[s], a.tau[s], a.g, a.Ftip, out);
    cmp(fd, out, r.fd[s], at);
  }
  // The general-inertia path (a G that is not of rigid-body form: the 6x6 fallback),
  // cross-checked against the library's reference-shaped functions on the same states.
  std::vector<arma::mat> glist = a.Glist;
  glist[0](4, 4) += 0.25;
  mr::Model general(a.M, a.Slist, a.Mlist, glist);
  mrbench::Checker gen("Model general G", kTol);
  for (std::size_t s = 0; s < r.count(); s += 8) {
    const std::string at = r.name + " state " + std::to_string(s) + " (general G)";
    general.MassMatrix(a.th[s], m);
    const arma::mat want_m = mr::MassMatrix(a.th[s], a.Mlist, glist, a.Slist);
    for (arma::uword k = 0; k < m.n_elem; ++k) gen(m(k), want_m(k), at);
    general.InverseDynamics(a.th[s], a.dth[s], a.ddth[s], a.g, a.Ftip, out);
    const arma::vec want_id = mr::InverseDynamics(a.th[s], a.dth[s], a.ddth[s], a.g, a.Ftip, a.Mlist, glist, a.Slist);
    cmp(gen, out, std::vector<double>(want_id.begin(), want_id.end()), at);
    general.ForwardDynamics(a.th[s], a.dth[s], a.tau[s], a.g, a.Ftip, out);
    const arma::vec want_fd = mr::ForwardDynamics(a.th[s], a.dth[s], a.tau[s], a.g, a.Ftip, a.Mlist, glist, a.Slist);
    cmp(gen, out, std::vector<double>(want_fd.begin(), want_fd.end()), at);
  }
  bool ok = true;
  for (const mrbench::Checker* c : {&fk, &jac, &id, &mm, &fd, &gen}) {
    std::printf("check %-6s %-16s worst %.2e over %zu states: %s\n", r.name.c_str(), c->what.c_str(), c->worst,
                r.count(), c->failures ? "FAIL" : "ok");
    if (c->failures) {
      std::printf("  %zu values off by more than %.0e; first: %s\n", c->failures, c->tol, c->first_failure.c_str());
      ok = false;
    }
  }
  return ok;
}

// The derivative rows (InverseDynamicsDerivatives, ForwardDynamicsDerivatives) against the
// 34-digit values of the states file, through the free functions and mr::Model.
bool check_derivatives(const ArmaRobot& a) {
  const mrbench::Robot& r = *a.mr;
  mr::Model model(a.M, a.Slist, a.Mlist, a.Glist);
  mrbench::Checker cid("IDDerivatives", kTol), cfd("FDDerivatives", kTol), mid("Model IDDeriv", kTol),
      mfd("Model FDDeriv", kTol);
  arma::mat d0(r.n, r.n), d1(r.n, r.n), d2(r.n, r.n);
  for (std::size_t s = 0; s < r.count(); ++s) {
    const std::string at = r.name + " state " + std::to_string(s);
    const auto id = mr::InverseDynamicsDerivatives(a.th[s], a.dth[s], a.ddth[s], a.g, a.Ftip, a.Mlist, a.Glist, a.Slist);
    cmp(cid, id.first, r.idd_dtheta[s], at);
    cmp(cid, id.second, r.idd_ddtheta[s], at);
    const auto fd = mr::ForwardDynamicsDerivatives(a.th[s], a.dth[s], a.tau[s], a.g, a.Ftip, a.Mlist, a.Glist, a.Slist);
    cmp(cfd, std::get<0>(fd), r.fdd_dtheta[s], at);
    cmp(cfd, std::get<1>(fd), r.fdd_ddtheta[s], at);
    cmp(cfd, std::get<2>(fd), r.fdd_dtau[s], at);
    model.InverseDynamicsDerivatives(a.th[s], a.dth[s], a.ddth[s], a.g, a.Ftip, d0, d1);
    cmp(mid, d0, r.idd_dtheta[s], at);
    cmp(mid, d1, r.idd_ddtheta[s], at);
    model.ForwardDynamicsDerivatives(a.th[s], a.dth[s], a.tau[s], a.g, a.Ftip, d0, d1, d2);
    cmp(mfd, d0, r.fdd_dtheta[s], at);
    cmp(mfd, d1, r.fdd_ddtheta[s], at);
    cmp(mfd, d2, r.fdd_dtau[s], at);
  }
  bool ok = true;
  for (const mrbench::Checker* c : {&cid, &cfd, &mid, &mfd}) {
    std::printf("check %-6s %-16s worst %.2e over %zu states: %s\n", r.name.c_str(), c->what.c_str(), c->worst,
                r.count(), c->failures ? "FAIL" : "ok");
    if (c->failures) {
      std::printf("  %zu values off by more than %.0e; first: %s\n", c->failures, c->tol, c->first_failure.c_str());
      ok = false;
    }
  }
  return ok;
}

struct Cycle {
  std::size_t i = 0, count;
  explicit Cycle(std::size_t c) : count(c) {}
  std::size_t next() {
    const std::size_t s = i;
    if (++i == count) i = 0;
    return s;
  }
};

// Keeps a result alive (Armadillo objects have const members, so they cannot be
// DoNotOptimize'd themselves: their data pointer is, and memory is clobbered).
void sink(const arma::mat& m) {
  const double* p = m.memptr();
  benchmark::DoNotOptimize(p);
  benchmark::ClobberMemory();
}
void sink(const std::pair<arma::vec, bool>& r) {
  sink(r.first);
  bool ok = r.second;
  benchmark::DoNotOptimize(ok);
}
void sink(const std::pair<arma::mat, arma::mat>& r) {
  sink(r.first);
  sink(r.second);
}
void sink(const std::tuple<arma::mat, arma::mat, arma::mat>& r) {
  sink(std::get<0>(r));
  sink(std::get<1>(r));
  sink(std::get<2>(r));
}

template <class F>
void reg(const std::string& name, const ArmaRobot* a, F f) {
  benchmark::RegisterBenchmark(name.c_str(), [a, f](benchmark::State& st) {
    Cycle c(a->th.size());
    for (auto _ : st) {
      sink(f(*a, c.next()));
    }
  });
}

struct ModelBufs {
  mr::Model model;
  arma::mat t, js, m, d0, d1, d2;
  arma::vec out;
  explicit ModelBufs(const ArmaRobot& a)
      : model(a.M, a.Slist, a.Mlist, a.Glist), t(4, 4), js(6, a.mr->n), m(a.mr->n, a.mr->n), d0(a.mr->n, a.mr->n),
        d1(a.mr->n, a.mr->n), d2(a.mr->n, a.mr->n), out(a.mr->n) {}
};

template <class F>
void reg_model(const std::string& name, const ArmaRobot* a, F f) {
  benchmark::RegisterBenchmark(name.c_str(), [a, f](benchmark::State& st) {
    ModelBufs b(*a);
    Cycle c(a->th.size());
    for (auto _ : st) f(*a, c.next(), b);
  });
}

void register_all(const std::vector<ArmaRobot>& robots) {
  for (const ArmaRobot& ar : robots) {
    const std::string p = ar.mr->name + "/";
    const ArmaRobot* a = &ar;
    reg(p + "MatrixExp6", a, [](const ArmaRobot& r, std::size_t s) { return mr::MatrixExp6(r.se3mat[s]); });
    reg(p + "MatrixLog6", a, [](const ArmaRobot& r, std::size_t s) { return mr::MatrixLog6(r.T[s]); });
    reg(p + "FKinSpace", a, [](const ArmaRobot& r, std::size_t s) { return mr::FKinSpace(r.M, r.Slist, r.th[s]); });
    reg(p + "JacobianSpace", a, [](const ArmaRobot& r, std::size_t s) { return mr::JacobianSpace(r.Slist, r.th[s]); });
    reg(p + "IKinSpace", a, [](const ArmaRobot& r, std::size_t s) {
      return mr::IKinSpace(r.Slist, r.M, r.Tsd[s], r.th0[s], r.mr->eomg, r.mr->ev);
    });
    reg(p + "InverseDynamics", a, [](const ArmaRobot& r, std::size_t s) {
      return mr::InverseDynamics(r.th[s], r.dth[s], r.ddth[s], r.g, r.Ftip, r.Mlist, r.Glist, r.Slist);
    });
    reg(p + "MassMatrix", a,
        [](const ArmaRobot& r, std::size_t s) { return mr::MassMatrix(r.th[s], r.Mlist, r.Glist, r.Slist); });
    reg(p + "ForwardDynamics", a, [](const ArmaRobot& r, std::size_t s) {
      return mr::ForwardDynamics(r.th[s], r.dth[s], r.tau[s], r.g, r.Ftip, r.Mlist, r.Glist, r.Slist);
    });

    // The reusable model (the "cpp Model" column of compare.md): outputs preallocated.
    const std::string q = ar.mr->name + "/Model/";
    reg_model(q + "FKinSpace", a, [](const ArmaRobot& r, std::size_t s, ModelBufs& b) {
      b.model.FKinSpace(r.th[s], b.t);
      sink(b.t);
    });
    reg_model(q + "JacobianSpace", a, [](const ArmaRobot& r, std::size_t s, ModelBufs& b) {
      b.model.JacobianSpace(r.th[s], b.js);
      sink(b.js);
    });
    reg_model(q + "InverseDynamics", a, [](const ArmaRobot& r, std::size_t s, ModelBufs& b) {
      b.model.InverseDynamics(r.th[s], r.dth[s], r.ddth[s], r.g, r.Ftip, b.out);
      sink(b.out);
    });
    reg_model(q + "MassMatrix", a, [](const ArmaRobot& r, std::size_t s, ModelBufs& b) {
      b.model.MassMatrix(r.th[s], b.m);
      sink(b.m);
    });
    reg_model(q + "ForwardDynamics", a, [](const ArmaRobot& r, std::size_t s, ModelBufs& b) {
      b.model.ForwardDynamics(r.th[s], r.dth[s], r.tau[s], r.g, r.Ftip, b.out);
      sink(b.out);
    });
  }
}

// The interleaved driver's contestants: the same calls as register_all, each block making
// k calls on the next states in turn.
std::vector<mrbench::Contestant> worker_contestants(const std::vector<ArmaRobot>& robots) {
  std::vector<mrbench::Contestant> out;
  for (const ArmaRobot& ar : robots) {
    const std::string p = ar.mr->name + "/";
    const ArmaRobot* a = &ar;
    const std::size_t n = ar.th.size();
    out.push_back(mrbench::looped(p + "MatrixExp6", "cpp", n, [a](std::size_t s) { sink(mr::MatrixExp6(a->se3mat[s])); }));
    out.push_back(mrbench::looped(p + "MatrixLog6", "cpp", n, [a](std::size_t s) { sink(mr::MatrixLog6(a->T[s])); }));
    out.push_back(
        mrbench::looped(p + "FKinSpace", "cpp", n, [a](std::size_t s) { sink(mr::FKinSpace(a->M, a->Slist, a->th[s])); }));
    out.push_back(mrbench::looped(p + "JacobianSpace", "cpp", n,
                                  [a](std::size_t s) { sink(mr::JacobianSpace(a->Slist, a->th[s])); }));
    out.push_back(mrbench::looped(p + "IKinSpace", "cpp", n, [a](std::size_t s) {
      sink(mr::IKinSpace(a->Slist, a->M, a->Tsd[s], a->th0[s], a->mr->eomg, a->mr->ev));
    }));
    out.push_back(mrbench::looped(p + "InverseDynamics", "cpp", n, [a](std::size_t s) {
      sink(mr::InverseDynamics(a->th[s], a->dth[s], a->ddth[s], a->g, a->Ftip, a->Mlist, a->Glist, a->Slist));
    }));
    out.push_back(mrbench::looped(p + "MassMatrix", "cpp", n, [a](std::size_t s) {
      sink(mr::MassMatrix(a->th[s], a->Mlist, a->Glist, a->Slist));
    }));
    out.push_back(mrbench::looped(p + "ForwardDynamics", "cpp", n, [a](std::size_t s) {
      sink(mr::ForwardDynamics(a->th[s], a->dth[s], a->tau[s], a->g, a->Ftip, a->Mlist, a->Glist, a->Slist));
    }));
    // One model and one set of output buffers per robot, shared by its five rows (only
    // one row runs at a time).
    const auto b = std::make_shared<ModelBufs>(ar);
    out.push_back(mrbench::looped(p + "FKinSpace", "cpp_model", n, [a, b](std::size_t s) {
      b->model.FKinSpace(a->th[s], b->t);
      sink(b->t);
    }));
    out.push_back(mrbench::looped(p + "JacobianSpace", "cpp_model", n, [a, b](std::size_t s) {
      b->model.JacobianSpace(a->th[s], b->js);
      sink(b->js);
    }));
    out.push_back(mrbench::looped(p + "InverseDynamics", "cpp_model", n, [a, b](std::size_t s) {
      b->model.InverseDynamics(a->th[s], a->dth[s], a->ddth[s], a->g, a->Ftip, b->out);
      sink(b->out);
    }));
    out.push_back(mrbench::looped(p + "MassMatrix", "cpp_model", n, [a, b](std::size_t s) {
      b->model.MassMatrix(a->th[s], b->m);
      sink(b->m);
    }));
    out.push_back(mrbench::looped(p + "ForwardDynamics", "cpp_model", n, [a, b](std::size_t s) {
      b->model.ForwardDynamics(a->th[s], a->dth[s], a->tau[s], a->g, a->Ftip, b->out);
      sink(b->out);
    }));
    // The derivative rows.
    out.push_back(mrbench::looped(p + "InverseDynamicsDerivatives", "cpp", n, [a](std::size_t s) {
      sink(mr::InverseDynamicsDerivatives(a->th[s], a->dth[s], a->ddth[s], a->g, a->Ftip, a->Mlist, a->Glist,
                                          a->Slist));
    }));
    out.push_back(mrbench::looped(p + "ForwardDynamicsDerivatives", "cpp", n, [a](std::size_t s) {
      sink(mr::ForwardDynamicsDerivatives(a->th[s], a->dth[s], a->tau[s], a->g, a->Ftip, a->Mlist, a->Glist,
                                          a->Slist));
    }));
    out.push_back(mrbench::looped(p + "InverseDynamicsDerivatives", "cpp_model", n, [a, b](std::size_t s) {
      b->model.InverseDynamicsDerivatives(a->th[s], a->dth[s], a->ddth[s], a->g, a->Ftip, b->d0, b->d1);
      sink(b->d0);
      sink(b->d1);
    }));
    out.push_back(mrbench::looped(p + "ForwardDynamicsDerivatives", "cpp_model", n, [a, b](std::size_t s) {
      b->model.ForwardDynamicsDerivatives(a->th[s], a->dth[s], a->tau[s], a->g, a->Ftip, b->d0, b->d1, b->d2);
      sink(b->d0);
      sink(b->d1);
      sink(b->d2);
    }));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool check_only = false, worker = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--check-only") == 0)
      check_only = true;
    else if (std::strcmp(argv[i], "--worker") == 0)
      worker = true;
    else
      args.push_back(argv[i]);
  }
  static std::vector<mrbench::Robot> states;
  std::vector<ArmaRobot> robots;
  try {
    states = mrbench::load_states(mrbench::states_path());
    for (const mrbench::Robot& r : states) robots.push_back(convert(r));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mr_cpp_bench: %s\n", e.what());
    return 2;
  }
  bool ok = true;
  try {
    for (const ArmaRobot& a : robots) ok = check(a) && ok;
    for (const ArmaRobot& a : robots) ok = check_model(a) && ok;
    for (const ArmaRobot& a : robots) ok = check_derivatives(a) && ok;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mr_cpp_bench: the check threw: %s\n", e.what());
    return 1;
  }
  if (!ok) {
    std::fprintf(stderr, "mr_cpp_bench: the C++ library and the reference disagree; not timing\n");
    if (worker) std::printf("fail the C++ library disagrees with the Python reference; not timing\n");
    return 1;
  }
  std::printf("mr_cpp_bench: the C++ library agrees with the reference on every state\n");
  if (check_only) return 0;
  if (worker) {
    std::fflush(stdout);
    std::vector<mrbench::Contestant> contestants = worker_contestants(robots);
    mrbench::serve(contestants, "worker=cpp");
    return 0;
  }
  register_all(robots);
  int bargc = static_cast<int>(args.size());
  benchmark::Initialize(&bargc, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
