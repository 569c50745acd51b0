// What the C++ workers of make bench-ik (bench_ik.cpp) and make bench-aik
// (bench/aik/cpp/bench_aik.cpp) share: the query file of bench/ik/make_targets.py (and
// bench/aik/make_poses.py, the same format) and the thread CPU clock.
#ifndef MR_BENCH_IK_QUERIES_HPP
#define MR_BENCH_IK_QUERIES_HPP

#include <time.h>

#include <armadillo>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrbench_ik {

struct Queries {
  std::size_t n = 0;
  std::vector<double> lower, upper, guess;
  arma::mat M, Slist;
  std::vector<arma::mat> targets;
  std::vector<double> thetas;  // θ* of every query, n each
};

inline std::vector<double> line_numbers(std::istream& in) {
  std::string line;
  std::getline(in, line);
  std::istringstream s(line);
  std::vector<double> v;
  double x;
  while (s >> x) v.push_back(x);
  return v;
}

inline Queries read(const std::string& path) {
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
    if (v.size() != q.n + 16) throw std::runtime_error(path + ": a short query line");
    q.thetas.insert(q.thetas.end(), v.begin(), v.begin() + static_cast<long>(q.n));
    arma::mat t(4, 4);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) t(i, j) = v.at(q.n + 4 * i + j);
    q.targets.push_back(t);
  }
  return q;
}

// The calling thread's CPU time in ns.
inline long long thread_cpu_ns() {
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
    throw std::runtime_error("clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace mrbench_ik

#endif  // MR_BENCH_IK_QUERIES_HPP
