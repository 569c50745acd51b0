// The C++ side of make bench-aik: the native C++ mr::AnalyticIkSolver (contestant "cpp_aik",
// Armadillo), every IK solution of a 6R arm, one thread.
//
// Built as a downstream user builds: against the installed C++ library (pkg-config
// modern_robotics_cpp, its static library), mk/ik.mk's bench-aik build rule.
//
//   bench_aik --worker QUERIES     bench/ik/driver.py's protocol:
//        info                            -> info key=value ...
//        list                            -> contestants cpp_aik
//        run CONTESTANT FIRST COUNT OUT  -> ok CPU_NS WALL_NS SOLUTIONS
//        quit
//
// The clock (CLOCK_THREAD_CPUTIME_ID; steady_clock for the wall time) runs around the loop
// of solve(T, out) calls alone, each pose with its own output vector (reserved for 8, so the
// solve allocates nothing); then one "time_us count θ(1) … θ(count)" line per pose is
// appended to OUT ("-": discarded), time_us the chunk's mean.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../../ik/cpp/queries.hpp"
#include "modern_robotics/analytic_ik.hpp"

namespace {

using mrbench_ik::Queries;

struct Bench {
  explicit Bench(const std::string& path)
      : q(mrbench_ik::read(path)),
        solver(mr::IkForm::Space, q.M, q.Slist, arma::vec(q.lower), arma::vec(q.upper)),
        outs(q.targets.size()) {
    for (auto& o : outs) o.reserve(8);
  }

  std::string run(const std::string& contestant, std::size_t first, std::size_t count,
                  const std::string& out) {
    if (contestant != "cpp_aik") return "err unknown contestant '" + contestant + "'";
    if (first > q.targets.size() || count > q.targets.size() - first)
      return "err poses outside the " + std::to_string(q.targets.size()) + " poses";
    const auto w0 = std::chrono::steady_clock::now();
    const long long c0 = mrbench_ik::thread_cpu_ns();
    for (std::size_t k = first; k < first + count; ++k) solver.solve(q.targets[k], outs[k]);
    const long long c1 = mrbench_ik::thread_cpu_ns();
    const auto wall = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - w0)
                          .count();
    std::size_t total = 0;
    std::FILE* f = out == "-" ? nullptr : std::fopen(out.c_str(), "a");
    if (out != "-" && !f) return "err cannot append to " + out;
    for (std::size_t k = first; k < first + count; ++k) {
      total += outs[k].size();
      if (!f) continue;
      std::fprintf(f, "%.4f %zu", static_cast<double>(wall) / 1e3 / static_cast<double>(count),
                   outs[k].size());
      for (const auto& s : outs[k])
        for (std::size_t i = 0; i < q.n; ++i) std::fprintf(f, " %.17g", s.theta[i]);
      std::fputc('\n', f);
    }
    if (f) std::fclose(f);
    return "ok " + std::to_string(c1 - c0) + " " + std::to_string(wall) + " " +
           std::to_string(total);
  }

  Queries q;
  mr::AnalyticIkSolver solver;
  std::vector<std::vector<mr::AnalyticIkSolution>> outs;
};

std::string answer(Bench& b, const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  if (w.size() == 1 && w[0] == "info")
    return std::string("info family=cpp contestants=cpp_aik clock=CLOCK_THREAD_CPUTIME_ID "
                       "aik_family=") +
           mr::IkFamilyName(b.solver.family()) + " armadillo=" + std::to_string(ARMA_VERSION_MAJOR) + "." +
           std::to_string(ARMA_VERSION_MINOR) + "." + std::to_string(ARMA_VERSION_PATCH) +
           " queries=" + std::to_string(b.q.targets.size());
  if (w.size() == 1 && w[0] == "list") return "contestants cpp_aik";
  if (w.size() == 5 && w[0] == "run") {
    try {
      return b.run(w[1], std::stoul(w[2]), std::stoul(w[3]), w[4]);
    } catch (const std::exception& e) {
      return std::string("err ") + e.what();
    }
  }
  return "err unknown command '" + line + "'";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 || std::string(argv[1]) != "--worker") {
    std::cerr << "usage: bench_aik --worker QUERIES\n";
    return 2;
  }
  try {
    Bench bench(argv[2]);
    std::cout << "ready" << std::endl;
    for (std::string line; std::getline(std::cin, line);) {
      if (line == "quit") break;
      std::cout << answer(bench, line) << std::endl;
    }
  } catch (const std::exception& e) {
    std::cout << "fail " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
