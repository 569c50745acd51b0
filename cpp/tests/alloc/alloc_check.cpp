// Checks that the per-joint loops of FKinSpace, FKinBody, JacobianSpace, JacobianBody,
// JacobianSpaceDot, JacobianBodyDot and of the dynamics (InverseDynamics, MassMatrix,
// ForwardDynamics) allocate nothing: the number of heap allocations of one call must not
// depend on the number of joints, and is at most one (the output); the dynamics derivatives
// allocate their outputs and at most one scratch buffer; mr::Model's methods (the
// derivatives included) allocate nothing once their outputs have their sizes; IKinSpace/IKinBody allocate their output and one workspace per solve,
// whatever the number of joints and of Newton steps, and mr::IkSolver::solve allocates
// nothing, nor do mr::AnalyticIkSolver::solve (into a vector with capacity 8, with and
// without a reference) and mr::IkSolver::solve with analytic_seeds. Counts Armadillo's allocations (posix_memalign, interposed here and
// forwarded to the C library) and global operator new. Built only without sanitizers
// (they interpose the allocator themselves). Exit status 0 = pass.
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <new>
#include <tuple>

#include <vector>

#include "modern_robotics/analytic_ik.hpp"
#include "modern_robotics/dynamics.hpp"
#include "modern_robotics/forward_kinematics.hpp"
#include "modern_robotics/ik_robust.hpp"
#include "modern_robotics/inverse_kinematics.hpp"
#include "modern_robotics/model.hpp"
#include "modern_robotics/velocity_kinematics.hpp"

namespace {
unsigned long g_allocs = 0;
}

extern "C" int posix_memalign(void** memptr, std::size_t alignment, std::size_t size) {
  using fn_t = int (*)(void**, std::size_t, std::size_t);
  static fn_t real = reinterpret_cast<fn_t>(dlsym(RTLD_NEXT, "posix_memalign"));
  ++g_allocs;
  return real(memptr, alignment, size);
}

void* operator new(std::size_t size) {
  ++g_allocs;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

template <typename F>
unsigned long count(F&& f) {
  f();  // warm-up (lazy initialisation inside the libraries)
  const unsigned long before = g_allocs;
  f();
  return g_allocs - before;
}

struct Inputs {
  arma::mat M;
  arma::mat S;
  arma::vec theta;
  std::vector<arma::mat> Mlist, Glist;
  arma::vec g{0, 0, -9.8};
  arma::vec Ftip = arma::vec(6, arma::fill::zeros);
  explicit Inputs(arma::uword n) : M(4, 4, arma::fill::eye), S(6, n), theta(n) {
    arma::mat Mi(4, 4, arma::fill::eye);
    Mi(2, 3) = 0.1;
    arma::vec d{0.02, 0.03, 0.01, 1.5, 1.5, 1.5};
    for (arma::uword j = 0; j <= n; ++j) Mlist.push_back(Mi);
    for (arma::uword j = 0; j < n; ++j) Glist.push_back(arma::diagmat(d));
    for (arma::uword j = 0; j < n; ++j) {
      const double a = 0.1 * static_cast<double>(j + 1);
      S(0, j) = 0.0;
      S(1, j) = std::sin(a);
      S(2, j) = std::cos(a);
      S(3, j) = a;
      S(4, j) = -0.5;
      S(5, j) = 0.25;
      theta[j] = 0.3 - 0.05 * static_cast<double>(j);
    }
  }
};

}  // namespace

int main() {
  const Inputs small(20);  // > 16 entries: the n-vector outputs then live on the heap too
  const Inputs large(40);
  volatile double sink = 0.0;
  struct Case {
    const char* name;
    unsigned long a;
    unsigned long b;
  };
  const Case cases[] = {
      {"FKinSpace", count([&] { sink = sink + mr::FKinSpace(small.M, small.S, small.theta)(0, 3); }),
       count([&] { sink = sink + mr::FKinSpace(large.M, large.S, large.theta)(0, 3); })},
      {"FKinBody", count([&] { sink = sink + mr::FKinBody(small.M, small.S, small.theta)(0, 3); }),
       count([&] { sink = sink + mr::FKinBody(large.M, large.S, large.theta)(0, 3); })},
      {"JacobianSpace", count([&] { sink = sink + mr::JacobianSpace(small.S, small.theta)(0, 0); }),
       count([&] { sink = sink + mr::JacobianSpace(large.S, large.theta)(0, 0); })},
      {"JacobianBody", count([&] { sink = sink + mr::JacobianBody(small.S, small.theta)(0, 0); }),
       count([&] { sink = sink + mr::JacobianBody(large.S, large.theta)(0, 0); })},
      {"InverseDynamics", count([&] { sink = sink + mr::InverseDynamics(small.theta, small.theta, small.theta, small.g, small.Ftip, small.Mlist, small.Glist, small.S)[0]; }),
       count([&] { sink = sink + mr::InverseDynamics(large.theta, large.theta, large.theta, large.g, large.Ftip, large.Mlist, large.Glist, large.S)[0]; })},
      {"MassMatrix", count([&] { sink = sink + mr::MassMatrix(small.theta, small.Mlist, small.Glist, small.S)(0, 0); }),
       count([&] { sink = sink + mr::MassMatrix(large.theta, large.Mlist, large.Glist, large.S)(0, 0); })},
      {"ForwardDynamics", count([&] { sink = sink + mr::ForwardDynamics(small.theta, small.theta, small.theta, small.g, small.Ftip, small.Mlist, small.Glist, small.S)[0]; }),
       count([&] { sink = sink + mr::ForwardDynamics(large.theta, large.theta, large.theta, large.g, large.Ftip, large.Mlist, large.Glist, large.S)[0]; })},
      {"JacobianSpaceDot", count([&] { sink = sink + mr::JacobianSpaceDot(small.S, small.theta, small.theta)(0, 1); }),
       count([&] { sink = sink + mr::JacobianSpaceDot(large.S, large.theta, large.theta)(0, 1); })},
      {"JacobianBodyDot", count([&] { sink = sink + mr::JacobianBodyDot(small.S, small.theta, small.theta)(0, 0); }),
       count([&] { sink = sink + mr::JacobianBodyDot(large.S, large.theta, large.theta)(0, 0); })},
  };
  // The derivatives: their outputs and one scratch buffer per call.
  struct Multi {
    const char* name;
    unsigned long outputs;
    unsigned long a;
    unsigned long b;
  };
  const Multi derivatives[] = {
      {"InverseDynamicsDerivatives", 2,
       count([&] { sink = sink + mr::InverseDynamicsDerivatives(small.theta, small.theta, small.theta, small.g, small.Ftip, small.Mlist, small.Glist, small.S).first(0, 0); }),
       count([&] { sink = sink + mr::InverseDynamicsDerivatives(large.theta, large.theta, large.theta, large.g, large.Ftip, large.Mlist, large.Glist, large.S).first(0, 0); })},
      {"ForwardDynamicsDerivatives", 3,
       count([&] { sink = sink + std::get<2>(mr::ForwardDynamicsDerivatives(small.theta, small.theta, small.theta, small.g, small.Ftip, small.Mlist, small.Glist, small.S))(0, 0); }),
       count([&] { sink = sink + std::get<2>(mr::ForwardDynamicsDerivatives(large.theta, large.theta, large.theta, large.g, large.Ftip, large.Mlist, large.Glist, large.S))(0, 0); })},
      {"EulerStepDerivatives", 2,
       count([&] { sink = sink + mr::EulerStepDerivatives(small.theta, small.theta, small.theta, small.g, small.Ftip, small.Mlist, small.Glist, small.S, 0.01).second(30, 0); }),
       count([&] { sink = sink + mr::EulerStepDerivatives(large.theta, large.theta, large.theta, large.g, large.Ftip, large.Mlist, large.Glist, large.S, 0.01).second(30, 0); })},
  };
  int failures = 0;
  // Every reference-shaped function allocates at most its output (one allocation per call).
  for (const Case& c : cases) {
    if (c.a > 1) {
      std::printf("%-15s allocates %lu times per call (at most 1)  FAIL\n", c.name, c.a);
      ++failures;
    }
  }
  for (const Multi& c : derivatives) {
    const bool ok = c.a == c.b && c.a <= c.outputs + 1;
    std::printf("%-26s allocations: %lu with 20 joints, %lu with 40 joints (at most %lu)  %s\n",
                c.name, c.a, c.b, c.outputs + 1, ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }
  // mr::Model: nothing at all once the outputs have their sizes.
  for (const Inputs* in : {&small, &large}) {
    const mr::Model model(in->M, in->S, in->Mlist, in->Glist);
    arma::mat T, J, Mm, D1, D2, D3, A, B;
    arma::vec tau, dd;
    const unsigned long a = count([&] {
      model.FKinSpace(in->theta, T);
      model.JacobianSpace(in->theta, J);
      model.InverseDynamics(in->theta, in->theta, in->theta, in->g, in->Ftip, tau);
      model.MassMatrix(in->theta, Mm);
      model.ForwardDynamics(in->theta, in->theta, in->theta, in->g, in->Ftip, dd);
      model.InverseDynamicsDerivatives(in->theta, in->theta, in->theta, in->g, in->Ftip, D1, D2);
      model.ForwardDynamicsDerivatives(in->theta, in->theta, in->theta, in->g, in->Ftip, D1, D2, D3);
      model.EulerStepDerivatives(in->theta, in->theta, in->theta, in->g, in->Ftip, 0.01, A, B);
    });
    std::printf("Model (%llu joints) allocations: %lu  %s\n",
                static_cast<unsigned long long>(in->S.n_cols), a, a == 0 ? "ok" : "FAIL");
    failures += a == 0 ? 0 : 1;
  }
  // The reference's Newton-Raphson: the output and one workspace per solve, not one per
  // joint or per step (targets near the guess, so every step is the fast normal-equations
  // step; a rank-deficient step falls back to the SVD pseudo-inverse, which allocates).
  for (const char* name : {"IKinSpace", "IKinBody"}) {
    const bool space = name[4] == 'S';
    auto target = [&](const Inputs& in) {
      const arma::vec q = in.theta + 0.05;
      return space ? mr::FKinSpace(in.M, in.S, q) : mr::FKinBody(in.M, in.S, q);
    };
    const arma::mat Tsmall = target(small), Tlarge = target(large);
    auto ik = [&](const Inputs& in, const arma::mat& T) {
      const auto r = space ? mr::IKinSpace(in.S, in.M, T, in.theta, 1e-12, 1e-12)
                           : mr::IKinBody(in.S, in.M, T, in.theta, 1e-12, 1e-12);
      sink = sink + r.first[0];
    };
    const unsigned long a = count([&] { ik(small, Tsmall); });
    const unsigned long b = count([&] { ik(large, Tlarge); });
    const bool ok = a == b && a <= 2;
    std::printf("%-14s allocations: %lu with 20 joints, %lu with 40 joints (at most 2)  %s\n",
                name, a, b, ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
  }
  // The robust solver: nothing at all per solve (its workspace is the solver's).
  const arma::mat Tfar = [] {
    arma::mat T(4, 4, arma::fill::eye);
    T(0, 3) = 100.0;
    return T;
  }();
  for (const Inputs* in : {&small, &large}) {
    mr::IkOptions o;
    o.max_time_s.reset();
    o.max_iterations = 300;
    arma::vec lo(in->theta.n_elem), hi(in->theta.n_elem);
    lo.fill(-3.0);
    hi.fill(3.0);
    mr::IkSolver solver(mr::IkForm::Space, in->M, in->S, lo, hi, o);
    arma::vec theta(in->theta.n_elem);
    const unsigned long a = count([&] { sink = sink + solver.solve(Tfar, in->theta, theta).iterations; });
    std::printf("IkSolver::solve (%llu joints) allocations: %lu  %s\n",
                static_cast<unsigned long long>(in->S.n_cols), a, a == 0 ? "ok" : "FAIL");
    failures += a == 0 ? 0 : 1;
  }
  {
    // A UR5 (textbook Example 4.5): every analytic solution, and the seeded numerical solver.
    const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
    const arma::mat M{{-1, 0, 0, L1 + L2}, {0, 0, 1, W1 + W2}, {0, 1, 0, H1 - H2}, {0, 0, 0, 1}};
    const arma::mat S = arma::mat{{0, 0, 1, 0, 0, 0},
                                  {0, 1, 0, -H1, 0, 0},
                                  {0, 1, 0, -H1, 0, L1},
                                  {0, 1, 0, -H1, 0, L1 + L2},
                                  {0, 0, -1, -W1, L1 + L2, 0},
                                  {0, 1, 0, H2 - H1, 0, L1 + L2}}
                            .t();
    arma::vec lo(6), hi(6);
    lo.fill(-6.0);
    hi.fill(6.0);
    const arma::vec q{0.3, -0.5, 0.6, 0.1, 0.8, -1.2};
    const arma::mat T = mr::FKinSpace(M, S, q);
    const mr::AnalyticIkSolver analytic(mr::IkForm::Space, M, S, lo, hi);
    std::vector<mr::AnalyticIkSolution> out;
    out.reserve(8);
    mr::AnalyticIkQuery query;
    query.reference = arma::vec(6, arma::fill::zeros);
    const unsigned long a = count([&] { analytic.solve(T, out); });
    const unsigned long b = count([&] { analytic.solve(T, out, query); });
    const bool ok = a == 0 && b == 0 && out.size() == 8;
    std::printf("AnalyticIkSolver::solve allocations: %lu, with a reference %lu  %s\n", a, b,
                ok ? "ok" : "FAIL");
    failures += ok ? 0 : 1;
    mr::IkOptions o;
    o.max_time_s.reset();
    o.max_iterations = 300;
    o.analytic_seeds = true;
    mr::IkSolver seeded(mr::IkForm::Space, M, S, lo, hi, o);
    arma::vec theta(6);
    const arma::vec guess(6, arma::fill::zeros);
    const unsigned long c = count([&] { sink = sink + seeded.solve(T, guess, theta).iterations; });
    std::printf("IkSolver::solve with analytic_seeds allocations: %lu  %s\n", c,
                c == 0 ? "ok" : "FAIL");
    failures += c == 0 ? 0 : 1;
  }
  for (const Case& c : cases) {
    const bool ok = c.a == c.b;
    std::printf("%-14s allocations: %lu with 20 joints, %lu with 40 joints  %s\n", c.name, c.a,
                c.b, ok ? "ok" : "FAIL (allocates per joint)");
    failures += ok ? 0 : 1;
  }
  return failures == 0 ? 0 : 1;
}
