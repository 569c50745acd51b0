// The C++ side of make bench-ik: the C++ mr::IkSolver (contestant "cpp"), the C ABI's
// mr_ik_solve (the Rust solver through the C interface, "capi") and KDL's
// ChainIkSolverPos_NR_JL ("kdl") on the queries of bench/ik/make_targets.py, one thread.
//
//   bench_ik --worker QUERIES     a persistent worker of bench/ik/driver.py: reads the
//                                 queries once, prints "ready", then answers one line per
//                                 command on stdin:
//        info                            -> info key=value ...
//        list                            -> contestants cpp capi kdl
//        run CONTESTANT FIRST COUNT OUT  -> ok CPU_NS WALL_NS SOLVED
//        quit
//     "run" solves queries FIRST .. FIRST+COUNT-1 and appends one line per query to the
//     file OUT ("-": discard, a warm-up): "time_us success theta_1 ... theta_n", the query's
//     wall time; the answer carries the thread CPU time of the whole chunk
//     (CLOCK_THREAD_CPUTIME_ID), the sum of the wall times (ns) and how many the solver
//     reported solved. A bad command gets "err <why>".
//   bench_ik QUERIES OUT_PREFIX   every query once through each contestant in turn, into
//                                 OUT_PREFIX.<contestant>.txt (the same lines).
//
// Whether a query counts as solved is decided afterwards by bench/ik/report.py from θ alone.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "queries.hpp"
#include "modern_robotics.h"
#include "modern_robotics/ik_robust.hpp"

namespace {

using mrbench_ik::Queries;
using mrbench_ik::read;
using mrbench_ik::thread_cpu_ns;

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


const char* const kContestants[] = {"cpp", "capi", "kdl"};

// What one chunk of queries gave: per query the wall time (µs), the solver's flag and θ.
struct Chunk {
  long long cpu_ns = 0;
  std::vector<double> us;
  std::vector<int> ok;
  std::vector<double> theta;  // count × n
};

// The three solvers, built once; outputs are allocated before any clock starts.
class Bench {
 public:
  explicit Bench(Queries queries)
      : q_(std::move(queries)),
        n_(q_.n),
        lo_(q_.lower),
        hi_(q_.upper),
        guess_(q_.guess),
        cpp_(mr::IkForm::Space, q_.M, q_.Slist, lo_, hi_),
        chain_(kdl_chain(q_)),
        fk_(chain_),
        vel_(chain_),
        qmin_(n_),
        qmax_(n_),
        q0_(n_),
        kdl_out_(n_),
        cpp_theta_(n_) {
    // The C ABI, default options.
    if (mr_ik_solver_new(MR_IK_FORM_SPACE, q_.M.memptr(), q_.Slist.memptr(), 6, n_,
                         q_.lower.data(), n_, q_.upper.data(), n_, nullptr,
                         &capi_) != MR_STATUS_OK)
      throw std::runtime_error(std::string("mr_ik_solver_new: ") + mr_last_error());
    for (std::size_t i = 0; i < n_; ++i) {
      qmin_(i) = q_.lower[i];
      qmax_(i) = q_.upper[i];
      q0_(i) = q_.guess[i];
    }
    // KDL ChainIkSolverPos_NR_JL (Newton-Raphson with joint limits), as TRAC-IK's
    // baseline: 100 iterations, eps 1e-5.
    kdl_ = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(chain_, qmin_, qmax_, fk_, vel_, 100,
                                                          1e-5);
    for (const auto& t : q_.targets)
      frames_.emplace_back(KDL::Rotation(t(0, 0), t(0, 1), t(0, 2), t(1, 0), t(1, 1), t(1, 2),
                                         t(2, 0), t(2, 1), t(2, 2)),
                           KDL::Vector(t(0, 3), t(1, 3), t(2, 3)));
  }
  Bench(const Bench&) = delete;
  Bench& operator=(const Bench&) = delete;
  ~Bench() { mr_ik_solver_free(capi_); }

  std::size_t n() const { return n_; }
  std::size_t size() const { return q_.targets.size(); }

  Chunk run(const std::string& contestant, std::size_t first, std::size_t count) {
    if (first > size() || count > size() - first)
      throw std::invalid_argument("queries " + std::to_string(first) + "+" +
                                  std::to_string(count) + " outside the " +
                                  std::to_string(size()) + " queries");
    Chunk c;
    c.us.assign(count, 0.0);
    c.ok.assign(count, 0);
    c.theta.assign(count * n_, 0.0);
    if (contestant == "cpp") {
      const long long t0 = thread_cpu_ns();
      for (std::size_t k = 0; k < count; ++k) {
        const auto w0 = clock_type::now();
        const mr::IkReport r = cpp_.solve(q_.targets[first + k], guess_, cpp_theta_);
        c.us[k] = us_since(w0);
        c.ok[k] = r.success;
        for (std::size_t i = 0; i < n_; ++i) c.theta[k * n_ + i] = cpp_theta_[i];
      }
      c.cpu_ns = thread_cpu_ns() - t0;
    } else if (contestant == "capi") {
      mr_ik_result res;
      const long long t0 = thread_cpu_ns();
      for (std::size_t k = 0; k < count; ++k) {
        const auto w0 = clock_type::now();
        const mr_status st = mr_ik_solve(capi_, q_.targets[first + k].memptr(), q_.guess.data(),
                                         n_, &c.theta[k * n_], n_, &res);
        c.us[k] = us_since(w0);
        if (st != MR_STATUS_OK)
          throw std::runtime_error(std::string("mr_ik_solve: ") + mr_last_error());
        c.ok[k] = res.success;
      }
      c.cpu_ns = thread_cpu_ns() - t0;
    } else if (contestant == "kdl") {
      const long long t0 = thread_cpu_ns();
      for (std::size_t k = 0; k < count; ++k) {
        const auto w0 = clock_type::now();
        const int rc = kdl_->CartToJnt(q0_, frames_[first + k], kdl_out_);
        c.us[k] = us_since(w0);
        c.ok[k] = rc >= 0;
        for (std::size_t i = 0; i < n_; ++i) c.theta[k * n_ + i] = kdl_out_(i);
      }
      c.cpu_ns = thread_cpu_ns() - t0;
    } else {
      throw std::invalid_argument("unknown contestant '" + contestant + "'");
    }
    return c;
  }

 private:
  Queries q_;
  std::size_t n_;
  arma::vec lo_, hi_, guess_;
  mr::IkSolver cpp_;
  mr_ik_solver* capi_ = nullptr;
  KDL::Chain chain_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  KDL::JntArray qmin_, qmax_, q0_, kdl_out_;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> kdl_;
  std::vector<KDL::Frame> frames_;
  arma::vec cpp_theta_;
};

// Appends one "time_us success theta..." line per query of the chunk to path ("-": none).
void append_chunk(const std::string& path, const Chunk& c, std::size_t n) {
  if (path == "-") return;
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (!f) throw std::runtime_error("cannot write " + path);
  for (std::size_t k = 0; k < c.us.size(); ++k) {
    std::fprintf(f, "%.3f %d", c.us[k], c.ok[k]);
    for (std::size_t i = 0; i < n; ++i) std::fprintf(f, " %.17g", c.theta[k * n + i]);
    std::fprintf(f, "\n");
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path);
}

std::size_t solved(const Chunk& c) {
  std::size_t s = 0;
  for (int ok : c.ok) s += ok != 0;
  return s;
}

double wall_us(const Chunk& c) {
  double s = 0;
  for (double u : c.us) s += u;
  return s;
}

std::size_t parse_count(const std::string& s) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("'" + s + "' is not a count");
  return std::stoul(s);
}

std::string answer(Bench& bench, const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  if (w.size() == 1 && w[0] == "info") {
#ifdef __VERSION__
    std::string cxx = __VERSION__;
#else
    std::string cxx = "unknown";
#endif
    for (char& ch : cxx)
      if (ch == ' ') ch = '_';
    return "info family=cpp contestants=cpp,capi,kdl clock=CLOCK_THREAD_CPUTIME_ID cxx=" + cxx +
           " queries=" + std::to_string(bench.size()) + " n=" + std::to_string(bench.n());
  }
  if (w.size() == 1 && w[0] == "list") return "contestants cpp capi kdl";
  if (w.size() == 5 && w[0] == "run") {
    try {
      const Chunk c = bench.run(w[1], parse_count(w[2]), parse_count(w[3]));
      append_chunk(w[4], c, bench.n());
      char buf[96];
      std::snprintf(buf, sizeof buf, "ok %lld %.0f %zu", c.cpu_ns, wall_us(c) * 1e3, solved(c));
      return buf;
    } catch (const std::exception& e) {
      return std::string("err ") + e.what();
    }
  }
  return "err unknown command '" + line + "'";
}

int worker(const std::string& path) {
  Bench bench(read(path));
  std::cout << "ready" << std::endl;
  for (std::string line; std::getline(std::cin, line);) {
    if (line == "quit") break;
    std::cout << answer(bench, line) << std::endl;
  }
  return 0;
}

int once(const std::string& path, const std::string& prefix) {
  Bench bench(read(path));
  const std::size_t count = bench.size();
  for (const char* c : kContestants) {
    bench.run(c, 0, count < 50 ? count : 50);  // warm caches and branch predictors
    const Chunk r = bench.run(c, 0, count);
    const std::string file = prefix + "." + c + ".txt";
    std::remove(file.c_str());
    append_chunk(file, r, bench.n());
    std::fprintf(stderr, "%s: %zu/%zu reported solved, mean %.1f us\n", c, solved(r), count,
                 count ? wall_us(r) / count : 0.0);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string usage = "usage: bench_ik --worker QUERIES | bench_ik QUERIES OUT_PREFIX\n";
  if (argc != 3) {
    std::cerr << usage;
    return 2;
  }
  const std::string a = argv[1], b = argv[2];
  try {
    if (a == "--worker") return worker(b);
    if (a.rfind("--", 0) == 0) {
      std::cerr << usage;
      return 2;
    }
    return once(a, b);
  } catch (const std::exception& e) {
    std::cout << "fail " << e.what() << std::endl;  // the driver reads stdout
    std::cerr << "bench_ik: " << e.what() << "\n";
    return 1;
  }
}
