// The interleaved benchmark's worker protocol, C++ side (our C++ library's harness and the
// Pinocchio harness run it with --worker). bench/driver.py starts the worker pinned to one
// CPU and speaks lines on stdin/stdout, the same protocol as the Rust worker
// (bench/rust/src/worker.rs) and the Python worker (bench/python/worker.py):
//
//   (worker)  ready                       after its checks passed (the caller prints
//                                         "fail <why>" and exits 1 instead when they did not)
//   list   -> rows ROW:CONTESTANT ...     a row is <Robot>/<Function>
//   info   -> info key=value ...
//   time ROW CONTESTANT K -> ok NS CYCLES INSTRUCTIONS
//                                         K calls on the next states in turn; thread CPU time
//                                         per call in ns; user-space cycles and instructions
//                                         per call from perf_event_open, "null" where the
//                                         machine exposes no hardware counters
//   quit                                  (or end of input)
//
// Anything else gets "err <why>".
#pragma once

#include <linux/perf_event.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace mrbench {

/// The calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID) in ns.
inline std::uint64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<std::uint64_t>(ts.tv_nsec);
}

/// One timed thing: its row, its column name, and a block runner making k calls.
struct Contestant {
  std::string row;   ///< <Robot>/<Function>, e.g. "UR5/FKinSpace"
  std::string name;  ///< the column, e.g. "cpp", "cpp_model", "pinocchio"
  std::function<void(std::uint64_t)> run;
};

/// A contestant whose block calls f(state) on the states 0..count-1 in turn, keeping its
/// place between blocks. The loop is inside the lambda, so f is inlined into it: the only
/// indirect call is one per block.
template <class F>
Contestant looped(std::string row, std::string name, std::size_t count, F f) {
  return Contestant{std::move(row), std::move(name), [f, count, i = std::size_t{0}](std::uint64_t k) mutable {
                      for (std::uint64_t j = 0; j < k; ++j) {
                        f(i);
                        if (++i == count) i = 0;
                      }
                    }};
}

/// The user-space cycle and instruction counters of the calling thread, when the machine
/// exposes them (a VM often does not: then `why_not` says why).
class Counters {
 public:
  Counters() {
    fd_[0] = open(PERF_COUNT_HW_CPU_CYCLES);
    fd_[1] = fd_[0] >= 0 ? open(PERF_COUNT_HW_INSTRUCTIONS) : -1;
    if (fd_[0] < 0 || fd_[1] < 0) {
      for (int& fd : fd_) {
        if (fd >= 0) close(fd);
        fd = -1;
      }
    }
  }
  ~Counters() {
    for (int fd : fd_)
      if (fd >= 0) close(fd);
  }
  Counters(const Counters&) = delete;
  Counters& operator=(const Counters&) = delete;

  bool available() const { return fd_[0] >= 0; }
  const std::string& why_not() const { return why_; }
  /// (cycles, instructions) so far; zeros when not counted.
  std::pair<std::uint64_t, std::uint64_t> read() const {
    return {read_one(fd_[0]), read_one(fd_[1])};
  }

 private:
  int open(std::uint64_t config) {
    perf_event_attr attr;
    std::memset(&attr, 0, sizeof attr);
    attr.type = PERF_TYPE_HARDWARE;
    attr.size = sizeof attr;
    attr.config = config;
    attr.exclude_kernel = 1;  // user space only: allowed unprivileged at perf_event_paranoid <= 2
    attr.exclude_hv = 1;
    const long fd = syscall(SYS_perf_event_open, &attr, 0, -1, -1, PERF_FLAG_FD_CLOEXEC);
    if (fd < 0 && why_.empty()) why_ = std::string("perf_event_open: ") + std::strerror(errno);
    return static_cast<int>(fd);
  }
  static std::uint64_t read_one(int fd) {
    std::uint64_t v = 0;
    if (fd < 0 || ::read(fd, &v, sizeof v) != static_cast<ssize_t>(sizeof v)) return 0;
    return v;
  }
  int fd_[2] = {-1, -1};
  std::string why_;
};

inline std::string per_call(bool have, std::uint64_t delta, std::uint64_t k) {
  if (!have) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(delta) / static_cast<double>(k));
  return buf;
}

/// Serves the protocol on stdin/stdout until "quit" or end of input. `info` is the
/// worker's self-description (space-separated key=value).
inline void serve(std::vector<Contestant>& contestants, const std::string& info) {
  Counters counters;
  std::string counters_info = "counters=perf_event_open";
  if (!counters.available()) {
    std::string why = counters.why_not();
    for (char& ch : why)
      if (ch == ' ') ch = '_';
    counters_info = "counters=none counters_why=" + why;
  }
  std::cout << "ready" << std::endl;
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string cmd;
    in >> cmd;
    std::ostringstream reply;
    if (cmd == "quit") {
      break;
    } else if (cmd == "list") {
      reply << "rows";
      for (const Contestant& c : contestants) reply << ' ' << c.row << ':' << c.name;
    } else if (cmd == "info") {
      reply << "info " << info << ' ' << counters_info;
    } else if (cmd == "time") {
      std::string row, name;
      long long k = 0;
      in >> row >> name >> k;
      Contestant* found = nullptr;
      for (Contestant& c : contestants)
        if (c.row == row && c.name == name) found = &c;
      if (!found) {
        reply << "err no contestant " << name << " on row " << row;
      } else if (k <= 0) {
        reply << "err bad call count";
      } else {
        const auto kk = static_cast<std::uint64_t>(k);
        const auto c0 = counters.read();
        const std::uint64_t t0 = thread_cpu_ns();
        found->run(kk);
        const std::uint64_t t1 = thread_cpu_ns();
        const auto c1 = counters.read();
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(t1 - t0) / static_cast<double>(kk));
        reply << "ok " << buf << ' ' << per_call(counters.available(), c1.first - c0.first, kk) << ' '
              << per_call(counters.available(), c1.second - c0.second, kk);
      }
    } else {
      reply << "err unknown command: " << line;
    }
    std::cout << reply.str() << std::endl;
  }
}

}  // namespace mrbench
