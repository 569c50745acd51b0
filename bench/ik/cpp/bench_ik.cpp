// make bench-ik: times the C++ mr::IkSolver, the C ABI's mr_ik_solve (the Rust solver
// through the C interface) and KDL's ChainIkSolverPos_NR_JL on the queries of
// bench/ik/make_targets.py, one thread, and writes one line per query per solver to
// OUT_PREFIX.<solver>.txt: "time_us success theta_1 ... theta_n". Whether a query counts
// as solved is decided afterwards by bench/ik/report.py from θ alone.
//
//   bench_ik QUERIES OUT_PREFIX
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "modern_robotics.h"
#include "modern_robotics/ik_robust.hpp"

namespace {

struct Queries {
  std::size_t n = 0;
  std::vector<double> lower, upper, guess;
  arma::mat M, Slist;
  std::vector<arma::mat> targets;
};

std::vector<double> line_numbers(std::istream& in) {
  std::string line;
  std::getline(in, line);
  std::istringstream s(line);
  std::vector<double> v;
  double x;
  while (s >> x) v.push_back(x);
  return v;
}

Queries read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Queries q;
  auto head = line_numbers(in);
  q.n = static_cast<std::size_t>(head.at(0));
  const auto count = static_cast<std::size_t>(head.at(1));
  q.lower = line_numbers(in);
  q.upper = line_numbers(in);
  q.guess = line_numbers(in);
  auto m = line_numbers(in);
  auto s = line_numbers(in);
  q.M.set_size(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q.M(i, j) = m.at(4 * i + j);
  q.Slist.set_size(6, q.n);
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = 0; j < q.n; ++j) q.Slist(i, j) = s.at(q.n * i + j);
  for (std::size_t k = 0; k < count; ++k) {
    auto v = line_numbers(in);
    arma::mat t(4, 4);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) t(i, j) = v.at(q.n + 4 * i + j);
    q.targets.push_back(t);
  }
  return q;
}

// The chain as KDL segments: segment i rotates about the space-frame axis of joint i (the
// point on it closest to the origin, q = ω × v) with an identity tip frame, so the product
// of the segments' poses is e^[S1]θ1 ⋯ e^[Sn]θn; a last fixed segment carries M.
KDL::Chain kdl_chain(const Queries& q) {
  KDL::Chain chain;
  for (std::size_t i = 0; i < q.n; ++i) {
    const KDL::Vector w(q.Slist(0, i), q.Slist(1, i), q.Slist(2, i));
    const KDL::Vector v(q.Slist(3, i), q.Slist(4, i), q.Slist(5, i));
    const KDL::Vector p = w * v;
    chain.addSegment(KDL::Segment(KDL::Joint("j" + std::to_string(i), p, w, KDL::Joint::RotAxis),
                                  KDL::Frame::Identity()));
  }
  KDL::Frame m(KDL::Rotation(q.M(0, 0), q.M(0, 1), q.M(0, 2), q.M(1, 0), q.M(1, 1), q.M(1, 2),
                             q.M(2, 0), q.M(2, 1), q.M(2, 2)),
               KDL::Vector(q.M(0, 3), q.M(1, 3), q.M(2, 3)));
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), m));
  return chain;
}

using clock_type = std::chrono::steady_clock;

double us_since(clock_type::time_point t0) {
  return std::chrono::duration<double, std::micro>(clock_type::now() - t0).count();
}

void write_line(std::FILE* f, double us, bool ok, const double* theta, std::size_t n) {
  std::fprintf(f, "%.3f %d", us, ok ? 1 : 0);
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, " %.17g", theta[i]);
  std::fprintf(f, "\n");
}

std::FILE* open_out(const std::string& prefix, const char* solver) {
  std::FILE* f = std::fopen((prefix + "." + solver + ".txt").c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + prefix);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: bench_ik QUERIES OUT_PREFIX\n";
    return 2;
  }
  const Queries q = read(argv[1]);
  const std::string prefix = argv[2];
  const std::size_t n = q.n;
  const arma::vec lo(q.lower), hi(q.upper), guess(q.guess);

  {  // C++ mr::IkSolver, default options (5 ms, 1e-5 per component).
    mr::IkSolver solver(mr::IkForm::Space, q.M, q.Slist, lo, hi);
    arma::vec theta(n);
    for (std::size_t k = 0; k < 50 && k < q.targets.size(); ++k) solver.solve(q.targets[k], guess, theta);
    std::FILE* f = open_out(prefix, "cpp");
    double total = 0;
    std::size_t solved = 0;
    for (const auto& t : q.targets) {
      const auto t0 = clock_type::now();
      const mr::IkReport r = solver.solve(t, guess, theta);
      const double us = us_since(t0);
      total += us;
      solved += r.success;
      write_line(f, us, r.success, theta.memptr(), n);
    }
    std::fclose(f);
    std::fprintf(stderr, "cpp: %zu/%zu reported solved, mean %.1f us\n", solved, q.targets.size(),
                 total / q.targets.size());
  }
  {  // The C ABI (the Rust solver behind mr_ik_solve), default options.
    mr_ik_solver* solver = nullptr;
    if (mr_ik_solver_new(MR_IK_FORM_SPACE, q.M.memptr(), q.Slist.memptr(), 6, n, q.lower.data(), n,
                         q.upper.data(), n, nullptr, &solver) != MR_STATUS_OK) {
      std::cerr << "mr_ik_solver_new: " << mr_last_error() << "\n";
      return 1;
    }
    std::vector<double> theta(n);
    mr_ik_result res;
    for (std::size_t k = 0; k < 50 && k < q.targets.size(); ++k)
      mr_ik_solve(solver, q.targets[k].memptr(), q.guess.data(), n, theta.data(), n, &res);
    std::FILE* f = open_out(prefix, "capi");
    double total = 0;
    std::size_t solved = 0;
    for (const auto& t : q.targets) {
      const auto t0 = clock_type::now();
      const mr_status st = mr_ik_solve(solver, t.memptr(), q.guess.data(), n, theta.data(), n, &res);
      const double us = us_since(t0);
      if (st != MR_STATUS_OK) {
        std::cerr << "mr_ik_solve: " << mr_last_error() << "\n";
        return 1;
      }
      total += us;
      solved += res.success;
      write_line(f, us, res.success, theta.data(), n);
    }
    std::fclose(f);
    mr_ik_solver_free(solver);
    std::fprintf(stderr, "capi: %zu/%zu reported solved, mean %.1f us\n", solved,
                 q.targets.size(), total / q.targets.size());
  }
  {  // KDL ChainIkSolverPos_NR_JL (Newton-Raphson with joint limits), as TRAC-IK's
     // baseline: 100 iterations, eps 1e-5.
    const KDL::Chain chain = kdl_chain(q);
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainIkSolverVel_pinv vel(chain);
    KDL::JntArray qmin(n), qmax(n), q0(n), out(n);
    for (std::size_t i = 0; i < n; ++i) {
      qmin(i) = q.lower[i];
      qmax(i) = q.upper[i];
      q0(i) = q.guess[i];
    }
    KDL::ChainIkSolverPos_NR_JL ik(chain, qmin, qmax, fk, vel, 100, 1e-5);
    std::FILE* f = open_out(prefix, "kdl");
    double total = 0;
    std::size_t solved = 0;
    std::vector<double> theta(n);
    for (const auto& t : q.targets) {
      KDL::Frame target(KDL::Rotation(t(0, 0), t(0, 1), t(0, 2), t(1, 0), t(1, 1), t(1, 2),
                                      t(2, 0), t(2, 1), t(2, 2)),
                        KDL::Vector(t(0, 3), t(1, 3), t(2, 3)));
      const auto t0 = clock_type::now();
      const int rc = ik.CartToJnt(q0, target, out);
      const double us = us_since(t0);
      total += us;
      solved += rc >= 0;
      for (std::size_t i = 0; i < n; ++i) theta[i] = out(i);
      write_line(f, us, rc >= 0, theta.data(), n);
    }
    std::fclose(f);
    std::fprintf(stderr, "kdl: %zu/%zu reported solved, mean %.1f us\n", solved, q.targets.size(),
                 total / q.targets.size());
  }
  return 0;
}
