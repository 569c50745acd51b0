// Tests of the header-only C++ layer over the C ABI (modern_robotics::rust): the same
// mr:: calls as against the C++ library, docstring values of the reference
// (modern_robotics 1.1.1), and the exception mapping (status -> mr:: exception type).
#include <modern_robotics/modern_robotics.hpp>

#include <cmath>
#include <limits>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#if !MR_BACKEND_RUST
#error "this test must be compiled against the Rust backend's headers"
#endif

namespace {

int failures = 0;
int checks = 0;

void fail(int line, const std::string& what) {
  std::fprintf(stderr, "test_cpp_layer.cpp:%d: FAIL: %s\n", line, what.c_str());
  ++failures;
}

#define CHECK(cond)                   \
  do {                                \
    ++checks;                         \
    if (!(cond)) fail(__LINE__, #cond); \
  } while (0)

#define CHECK_NEAR(a, b, tol) CHECK(arma::approx_equal((a), (b), "absdiff", (tol)))

// The call must throw exactly E (and the message must contain `needle`).
#define CHECK_THROWS(E, call, needle)                                                  \
  do {                                                                                 \
    ++checks;                                                                          \
    try {                                                                              \
      (void)(call);                                                                    \
      fail(__LINE__, #call " did not throw");                                          \
    } catch (const E& e) {                                                             \
      if (std::string(e.what()).find(needle) == std::string::npos)                    \
        fail(__LINE__, std::string("message \"") + e.what() + "\" lacks \"" + needle + "\""); \
    } catch (const std::exception& e) {                                                \
      fail(__LINE__, std::string(#call " threw the wrong type: ") + e.what());         \
    }                                                                                  \
  } while (0)

struct Robot {
  std::vector<arma::mat> Mlist, Glist;
  arma::mat Slist;
};

Robot robot3() {
  Robot r;
  r.Mlist = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0.089159}, {0, 0, 0, 1}},
             {{0, 0, 1, 0.28}, {0, 1, 0, 0.13585}, {-1, 0, 0, 0}, {0, 0, 0, 1}},
             {{1, 0, 0, 0}, {0, 1, 0, -0.1197}, {0, 0, 1, 0.395}, {0, 0, 0, 1}},
             {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0.14225}, {0, 0, 0, 1}}};
  r.Glist = {arma::diagmat(arma::vec{0.010267, 0.010267, 0.00666, 3.7, 3.7, 3.7}),
             arma::diagmat(arma::vec{0.22689, 0.22689, 0.0151074, 8.393, 8.393, 8.393}),
             arma::diagmat(arma::vec{0.0494433, 0.0494433, 0.004095, 2.275, 2.275, 2.275})};
  r.Slist = arma::mat{{1, 0, 1, 0, 1, 0}, {0, 1, 0, -0.089, 0, 0}, {0, 1, 0, -0.089, 0, 0.425}}.t();
  return r;
}

void rigid_body() {
  CHECK(mr::NearZero(-1e-7));
  CHECK(!mr::NearZero(1e-6));
  CHECK_NEAR(mr::Normalize(arma::vec{1, 2, 3}), (arma::vec{0.26726124, 0.53452248, 0.80178373}), 1e-8);
  const arma::mat R = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}};
  CHECK_NEAR(mr::RotInv(R), R.t(), 0.0);
  const arma::mat so3 = {{0, -3, 2}, {3, 0, -1}, {-2, 1, 0}};
  CHECK_NEAR(mr::VecToso3(arma::vec{1, 2, 3}), so3, 0.0);
  CHECK_NEAR(mr::so3ToVec(so3), (arma::vec{1, 2, 3}), 0.0);
  const auto aa = mr::AxisAng3(arma::vec{1, 2, 3});
  CHECK(std::fabs(aa.second - 3.7416573867739413) < 1e-12);
  CHECK_NEAR(mr::MatrixExp3(so3),
             (arma::mat{{-0.69492056, 0.71352099, 0.08929286},
                        {-0.19200697, -0.30378504, 0.93319235},
                        {0.69297817, 0.6313497, 0.34810748}}),
             1e-8);
  const double a = 1.20919958;
  CHECK_NEAR(mr::MatrixLog3(R), (arma::mat{{0, -a, a}, {a, 0, -a}, {-a, a, 0}}), 1e-8);
  const arma::mat T = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 3}, {0, 0, 0, 1}};
  CHECK_NEAR(mr::RpToTrans(arma::mat{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, arma::vec{0, 0, 3}), T, 0.0);
  const auto rp = mr::TransToRp(T);
  CHECK_NEAR(rp.second, (arma::vec{0, 0, 3}), 0.0);
  CHECK_NEAR(mr::TransInv(T), (arma::mat{{1, 0, 0, 0}, {0, 0, 1, -3}, {0, -1, 0, 0}, {0, 0, 0, 1}}), 1e-12);
  const arma::vec V = {1, 2, 3, 4, 5, 6};
  CHECK_NEAR(mr::se3ToVec(mr::VecTose3(V)), V, 0.0);
  CHECK_NEAR(mr::Adjoint(T).col(0), (arma::vec{1, 0, 0, 0, 3, 0}), 1e-12);
  CHECK_NEAR(mr::ScrewToAxis(arma::vec{3, 0, 0}, arma::vec{0, 0, 1}, 2), (arma::vec{0, 0, 1, 0, -3, 2}), 1e-12);
  CHECK(std::fabs(mr::AxisAng6(arma::vec{1, 0, 0, 1, 2, 3}).second - 1.0) < 1e-12);
  const arma::mat lg = {{0, 0, 0, 0}, {0, 0, -1.57079633, 2.35619449}, {0, 1.57079633, 0, 2.35619449}, {0, 0, 0, 0}};
  CHECK_NEAR(mr::MatrixLog6(T), lg, 1e-8);
  CHECK_NEAR(mr::MatrixExp6(lg), T, 1e-7);
  const arma::mat m3 = {{0.675, 0.150, 0.720}, {0.370, 0.771, -0.511}, {-0.630, 0.619, 0.472}};
  CHECK_NEAR(mr::ProjectToSO3(m3).row(0), (arma::rowvec{0.67901136, 0.14894516, 0.71885945}), 1e-8);
  arma::mat m4(4, 4, arma::fill::eye);
  m4(0, 3) = 1.2;
  CHECK_NEAR(mr::ProjectToSE3(m4), m4, 1e-12);
  CHECK(std::fabs(mr::DistanceToSO3(arma::mat{{1, 0, 0}, {0, 0.1, -0.95}, {0, 1, 0.1}}) - 0.08835) < 1e-5);
  CHECK(std::fabs(mr::DistanceToSE3(m4)) < 1e-12);
  CHECK(mr::TestIfSO3(arma::mat(3, 3, arma::fill::eye)));
  CHECK(!mr::TestIfSE3(arma::mat(4, 4, arma::fill::zeros)));
  CHECK_NEAR(mr::ad(V).row(3), (arma::rowvec{0, -6, 5, 0, -3, 2}), 0.0);
  // Fixed shapes are checked by the layer.
  CHECK_THROWS(mr::dimension_mismatch, mr::RotInv(arma::mat(2, 2, arma::fill::eye)), "RotInv: R is 2x2");
  CHECK_THROWS(mr::dimension_mismatch, mr::VecTose3(arma::vec{1, 2, 3}), "VecTose3: V has 3 entries");
  CHECK_THROWS(std::invalid_argument, mr::TransInv(arma::mat(3, 3)), "TransInv");
}

void kinematics() {
  const arma::mat M = {{-1, 0, 0, 0}, {0, 1, 0, 6}, {0, 0, -1, 2}, {0, 0, 0, 1}};
  const arma::mat Slist = arma::mat{{0, 0, 1, 4, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, -1, -6, 0, -0.1}}.t();
  const arma::mat Blist = arma::mat{{0, 0, -1, 2, 0, 0}, {0, 0, 0, 0, 1, 0}, {0, 0, 1, 0, 0, 0.1}}.t();
  const arma::vec th = {M_PI / 2.0, 3, M_PI};
  const arma::mat T = {{0, 1, 0, -5}, {1, 0, 0, 4}, {0, 0, -1, 1.68584073}, {0, 0, 0, 1}};
  CHECK_NEAR(mr::FKinSpace(M, Slist, th), T, 1e-8);
  CHECK_NEAR(mr::FKinBody(M, Blist, th), T, 1e-8);
  const arma::mat J = arma::mat{{0, 0, 1, 0, 0.2, 0.2}, {1, 0, 0, 2, 0, 3}, {0, 1, 0, 0, 2, 1}, {1, 0, 0, 0.2, 0.3, 0.4}}.t();
  const arma::vec jth = {0.2, 1.1, 0.1, 1.2};
  CHECK_NEAR(mr::JacobianSpace(J, jth).col(1), (arma::vec{0.98006658, 0.19866933, 0, 1.95218638, 0.43654132, 2.96026613}), 1e-8);
  CHECK_NEAR(mr::JacobianBody(J, jth).col(3), (arma::vec{1, 0, 0, 0.2, 0.3, 0.4}), 1e-8);
  arma::mat Td = T;
  Td(2, 3) = 1.6858;
  const arma::vec th0 = {1.5, 2.5, 3};
  const auto ikb = mr::IKinBody(Blist, M, Td, th0, 0.01, 0.001);
  CHECK(ikb.second);
  CHECK_NEAR(ikb.first, (arma::vec{1.57073819, 2.999667, 3.14153913}), 1e-6);
  const auto iks = mr::IKinSpace(Slist, M, Td, th0, 0.01, 0.001);
  CHECK(iks.second);
  CHECK_NEAR(iks.first, (arma::vec{1.57073783, 2.99966384, 3.1415342}), 1e-6);
  CHECK_THROWS(mr::dimension_mismatch, mr::FKinSpace(M, Slist, arma::vec{1, 2}),
               "FKinSpace: thetalist has 2 entries but Slist has 3 columns");
  CHECK_THROWS(mr::invalid_value, mr::IKinSpace(Slist, M, Td, th0, -1.0, 0.001), "IKinSpace");
  CHECK_THROWS(mr::dimension_mismatch, mr::IKinBody(Blist, M, arma::mat(3, 3), th0, 0.01, 0.001), "IKinBody: T");
}

void dynamics() {
  const Robot r = robot3();
  const arma::vec th = {0.1, 0.1, 0.1}, dth = {0.1, 0.2, 0.3}, ddth = {2, 1.5, 1};
  const arma::vec g = {0, 0, -9.8}, Ftip = {1, 1, 1, 1, 1, 1};
  CHECK_NEAR(mr::InverseDynamics(th, dth, ddth, g, Ftip, r.Mlist, r.Glist, r.Slist),
             (arma::vec{74.69616155, -33.06766016, -3.23057314}), 1e-6);
  CHECK(std::fabs(mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist)(1, 2) - 4.32157368e-01) < 1e-6);
  CHECK_NEAR(mr::VelQuadraticForces(th, dth, r.Mlist, r.Glist, r.Slist),
             (arma::vec{0.26453118, -0.05505157, -0.00689132}), 1e-6);
  CHECK_NEAR(mr::GravityForces(th, g, r.Mlist, r.Glist, r.Slist),
             (arma::vec{28.40331262, -37.64094817, -5.4415892}), 1e-6);
  CHECK_NEAR(mr::EndEffectorForces(th, Ftip, r.Mlist, r.Glist, r.Slist),
             (arma::vec{1.40954608, 1.85771497, 1.392409}), 1e-6);
  CHECK_NEAR(mr::ForwardDynamics(th, dth, arma::vec{0.5, 0.6, 0.7}, g, Ftip, r.Mlist, r.Glist, r.Slist),
             (arma::vec{-0.97392907, 25.58466784, -32.91499212}), 1e-6);
  const auto es = mr::EulerStep(th, dth, ddth, 0.1);
  CHECK_NEAR(es.first, (arma::vec{0.11, 0.12, 0.13}), 1e-12);
  CHECK_NEAR(es.second, (arma::vec{0.3, 0.35, 0.4}), 1e-12);
  // Trajectories: row 0 of InverseDynamicsTrajectory is InverseDynamics of row 0.
  const arma::mat thm = arma::repmat(th.t(), 3, 1), dthm = arma::repmat(dth.t(), 3, 1),
                  ddthm = arma::repmat(ddth.t(), 3, 1), ftm = arma::repmat(Ftip.t(), 3, 1);
  const arma::mat tau = mr::InverseDynamicsTrajectory(thm, dthm, ddthm, g, ftm, r.Mlist, r.Glist, r.Slist);
  CHECK(tau.n_rows == 3 && tau.n_cols == 3);
  CHECK_NEAR(tau.row(2), (arma::rowvec{74.69616155, -33.06766016, -3.23057314}), 1e-6);
  const auto fdt = mr::ForwardDynamicsTrajectory(th, dth, tau, g, ftm, r.Mlist, r.Glist, r.Slist, 0.1, 8);
  CHECK(fdt.first.n_rows == 3 && fdt.second.n_cols == 3);
  CHECK_NEAR(fdt.first.row(0), th.t(), 0.0);
  // Exception mapping.
  std::vector<arma::mat> zeroG(3, arma::mat(6, 6, arma::fill::zeros));
  CHECK_THROWS(mr::singular_error, mr::ForwardDynamics(th, dth, th, g, Ftip, r.Mlist, zeroG, r.Slist), "ForwardDynamics");
  CHECK_THROWS(std::runtime_error, mr::ForwardDynamicsTrajectory(th, dth, tau, g, ftm, r.Mlist, zeroG, r.Slist, 0.1, 8), "ForwardDynamicsTrajectory");
  std::vector<arma::mat> badM = r.Mlist;
  badM[2] = arma::mat(3, 3, arma::fill::eye);
  CHECK_THROWS(mr::dimension_mismatch, mr::MassMatrix(th, badM, r.Glist, r.Slist), "MassMatrix: Mlist[2] is 3x3");
  CHECK_THROWS(mr::dimension_mismatch, mr::GravityForces(th, arma::vec{0, -9.8}, r.Mlist, r.Glist, r.Slist), "GravityForces: g");
  CHECK_THROWS(mr::invalid_value, mr::EulerStep(th, dth, ddth, 0.0), "EulerStep");
  CHECK_THROWS(mr::invalid_value, mr::ForwardDynamicsTrajectory(th, dth, tau, g, ftm, r.Mlist, r.Glist, r.Slist, 0.1, -2), "intRes");
}

void trajectory_control() {
  CHECK(std::fabs(mr::CubicTimeScaling(2, 0.6) - 0.216) < 1e-12);
  CHECK(std::fabs(mr::QuinticTimeScaling(2, 0.6) - 0.16308) < 1e-12);
  const arma::mat jt = mr::JointTrajectory(arma::vec{1, 0, 0, 1, 1, 0.2, 0, 1}, arma::vec{1.2, 0.5, 0.6, 1.1, 2, 2, 0.9, 1}, 4, 6, 3);
  CHECK(jt.n_rows == 6 && jt.n_cols == 8);
  CHECK_NEAR(jt.row(1), (arma::rowvec{1.0208, 0.052, 0.0624, 1.0104, 1.104, 0.3872, 0.0936, 1}), 1e-10);
  const arma::mat Xs = {{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 1}, {0, 0, 0, 1}};
  const arma::mat Xe = {{0, 0, 1, 0.1}, {1, 0, 0, 0}, {0, 1, 0, 4.1}, {0, 0, 0, 1}};
  const auto st = mr::ScrewTrajectory(Xs, Xe, 5, 4, 3);
  CHECK(st.size() == 4);
  CHECK_NEAR(st[1], (arma::mat{{0.904, -0.25, 0.346, 0.441}, {0.346, 0.904, -0.25, 0.529}, {-0.25, 0.346, 0.904, 1.601}, {0, 0, 0, 1}}), 1e-3);
  const auto ct = mr::CartesianTrajectory(Xs, Xe, 5, 4, 5);
  CHECK(ct.size() == 4);
  CHECK_NEAR(ct[2], (arma::mat{{0.277, -0.214, 0.937, 0.289}, {0.937, 0.277, -0.214, 0}, {-0.214, 0.937, 0.277, 3.449}, {0, 0, 0, 1}}), 1e-3);
  CHECK_THROWS(mr::invalid_value, mr::JointTrajectory(arma::vec{1}, arma::vec{2}, 4, 1, 3), "JointTrajectory");
  CHECK_THROWS(mr::invalid_value, mr::ScrewTrajectory(Xs, Xe, 5, -3, 3), "ScrewTrajectory");
  CHECK_THROWS(mr::invalid_value, mr::CartesianTrajectory(Xs, Xe, 5, 4, -5), "method");
  CHECK_THROWS(mr::dimension_mismatch, mr::JointTrajectory(arma::vec{1}, arma::vec{2, 3}, 4, 1, 3), "thetaend");
  CHECK_THROWS(mr::invalid_value, mr::CubicTimeScaling(-1, 0.5), "Tf");

  const Robot r = robot3();
  const arma::vec th = {0.1, 0.1, 0.1}, dth = {0.1, 0.2, 0.3}, g = {0, 0, -9.8};
  CHECK_NEAR(mr::ComputedTorque(th, dth, arma::vec{0.2, 0.2, 0.2}, g, r.Mlist, r.Glist, r.Slist,
                                arma::vec{1, 1, 1}, arma::vec{2, 1.2, 2}, arma::vec{0.1, 0.1, 0.1}, 1.3, 1.2, 1.1),
             (arma::vec{133.00525246, -29.94223324, -3.03276856}), 1e-6);
  const arma::mat thd = mr::JointTrajectory(th, arma::vec{M_PI / 2, M_PI, 1.5 * M_PI}, 1, 5, 5);
  const arma::mat zeros(5, 3, arma::fill::zeros), ftm(5, 6, arma::fill::ones);
  const auto sc = mr::SimulateControl(th, dth, g, ftm, r.Mlist, r.Glist, r.Slist, thd, zeros, zeros, g,
                                      r.Mlist, r.Glist, 20, 10, 18, 0.01, 8);
  CHECK(sc.first.n_rows == 5 && sc.first.n_cols == 3 && sc.second.n_rows == 5);
  CHECK(sc.second.is_finite());
  CHECK_THROWS(mr::dimension_mismatch, mr::SimulateControl(th, dth, g, ftm, r.Mlist, r.Glist, r.Slist, thd, zeros, zeros,
                                                           arma::vec{1.0}, r.Mlist, r.Glist, 20, 10, 18, 0.01, 8), "gtilde");
}

// mr::Model over the mr_model handle: each method equals the free function it replaces;
// copies and moves keep working handles; bad shapes and a singular robot throw.
void model() {
  const Robot r = robot3();
  const arma::mat M = {{-1, 0, 0, 0}, {0, 1, 0, 6}, {0, 0, -1, 2}, {0, 0, 0, 1}};
  const arma::vec th = {0.1, 0.1, 0.1}, dth = {0.1, 0.2, 0.3}, ddth = {2, 1.5, 1};
  const arma::vec tau = {0.5, 0.6, 0.7}, g = {0, 0, -9.8}, Ftip = {1, 1, 1, 1, 1, 1};
  mr::Model model(M, r.Slist, r.Mlist, r.Glist);
  CHECK(model.dof() == 3);
  arma::mat T, Js, Mm;
  arma::vec out;
  model.FKinSpace(th, T);
  CHECK_NEAR(T, mr::FKinSpace(M, r.Slist, th), 1e-12);
  model.JacobianSpace(th, Js);
  CHECK_NEAR(Js, mr::JacobianSpace(r.Slist, th), 1e-12);
  model.InverseDynamics(th, dth, ddth, g, Ftip, out);
  CHECK_NEAR(out, mr::InverseDynamics(th, dth, ddth, g, Ftip, r.Mlist, r.Glist, r.Slist), 1e-10);
  model.MassMatrix(th, Mm);
  CHECK_NEAR(Mm, mr::MassMatrix(th, r.Mlist, r.Glist, r.Slist), 1e-12);
  model.ForwardDynamics(th, dth, tau, g, Ftip, out);
  CHECK_NEAR(out, mr::ForwardDynamics(th, dth, tau, g, Ftip, r.Mlist, r.Glist, r.Slist), 1e-10);

  mr::Model copy(model);
  mr::Model moved(std::move(copy));
  arma::mat T2;
  moved.FKinSpace(th, T2);
  CHECK_NEAR(T2, T, 0.0);
  mr::Model assigned(M, r.Slist, r.Mlist, r.Glist);
  assigned = moved;
  assigned.FKinSpace(th, T2);
  CHECK_NEAR(T2, T, 0.0);

  CHECK_THROWS(mr::dimension_mismatch, model.FKinSpace(arma::vec{0.1, 0.2}, T), "thetalist");
  CHECK_THROWS(mr::dimension_mismatch, model.InverseDynamics(th, dth, ddth, arma::vec{0, 0}, Ftip, out), "g");
  CHECK_THROWS(mr::dimension_mismatch, mr::Model(M, r.Slist, std::vector<arma::mat>(r.Mlist.begin(), r.Mlist.end() - 1), r.Glist), "Mlist");
  CHECK_THROWS(mr::dimension_mismatch, mr::Model(arma::mat(3, 3, arma::fill::eye), r.Slist, r.Mlist, r.Glist), "M");
  const std::vector<arma::mat> zero_g(3, arma::mat(6, 6, arma::fill::zeros));
  mr::Model massless(M, r.Slist, r.Mlist, zero_g);
  CHECK_THROWS(mr::singular_error, massless.ForwardDynamics(th, dth, tau, g, Ftip, out), "");
}

// mr::IkSolver over the mr_ik_solver handle: a copy clones the handle (an independent
// solver answering as the original), self-assignment and assignment to a moved-from solver
// keep working handles, a moved-from solver refuses to solve.
void ik_solver() {
  const Robot r = robot3();
  const arma::mat M = {{-1, 0, 0, 0}, {0, 1, 0, 6}, {0, 0, -1, 2}, {0, 0, 0, 1}};
  const arma::vec lo(3, arma::fill::value(-3.0)), hi(3, arma::fill::value(3.0));
  mr::IkOptions o;
  o.max_time_s = std::nullopt;
  o.max_iterations = 3000;
  mr::IkSolver a(mr::IkForm::Space, M, r.Slist, lo, hi, o);
  const arma::mat T = mr::FKinSpace(M, r.Slist, arma::vec{0.3, 0.2, -0.4});
  const arma::vec guess(3, arma::fill::zeros);
  const auto ra = a.solve(T, guess);
  mr::IkSolver b(a);
  const auto rb = b.solve(T, guess);
  CHECK(ra.second.iterations == rb.second.iterations);
  CHECK_NEAR(ra.first, rb.first, 0.0);
  mr::IkSolver& self = b;
  b = self;
  CHECK(b.solve(T, guess).second.iterations == ra.second.iterations);
  mr::IkSolver c(std::move(b));
  CHECK(c.solve(T, guess).second.iterations == ra.second.iterations);
  CHECK_THROWS(std::logic_error, b.solve(T, guess), "moved from");
  b = c;
  CHECK(b.solve(T, guess).second.iterations == ra.second.iterations);
  CHECK(b.options().max_iterations == 3000u && b.dof() == 3);
}


// The UR5 of Modern Robotics Example 4.5: M and Slist.
void ur5(arma::mat& M, arma::mat& S) {
  const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
  M = {{-1, 0, 0, L1 + L2}, {0, 0, 1, W1 + W2}, {0, 1, 0, H1 - H2}, {0, 0, 0, 1}};
  S = arma::mat{{0, 0, 1, 0, 0, 0},
                {0, 1, 0, -H1, 0, 0},
                {0, 1, 0, -H1, 0, L1},
                {0, 1, 0, -H1, 0, L1 + L2},
                {0, 0, -1, -W1, L1 + L2, 0},
                {0, 1, 0, H2 - H1, 0, L1 + L2}}
          .t();
}

// The analytic IK over the C ABI: the subproblems, mr::AnalyticIkSolver (a copy clones the
// handle, a move transfers it), mr::IKinAnalytic, the layer's shape checks (the C++
// library's messages) and the crate's domain errors as the C++ library's exception types.
void analytic_ik() {
  // Subproblems.
  const auto s1 = mr::Subproblem1({0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  CHECK(s1.count == 1 && s1.exact && !s1.continuum && std::abs(s1.theta[0] - M_PI / 2) < 1e-12);
  const auto s2 = mr::Subproblem2({0, 0, 1}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {1, 0, 0});
  CHECK(s2.count >= 1 && s2.exact);
  bool found = false;
  for (std::size_t k = 0; k < s2.count; ++k)
    found = found || (std::abs(s2.theta[k][1] - M_PI / 2) < 1e-9 && std::abs(s2.theta[k][0]) < 1e-9);
  CHECK(found);
  const auto s3 = mr::Subproblem3({0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, 0.0);
  CHECK(s3.count == 1 && s3.exact && std::abs(std::abs(s3.theta[0]) - M_PI) < 1e-9);
  const auto s4 = mr::Subproblem4({0, 0, 1}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, 0.5);
  CHECK(s4.count == 2 && s4.exact);
  CHECK_THROWS(mr::dimension_mismatch, mr::Subproblem1({0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
               "Subproblem1: omega has 2 entries but must have 3");
  CHECK_THROWS(mr::dimension_mismatch,
               mr::Subproblem4({0, 0, 1}, {0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0}, 0.5),
               "Subproblem4: h has 4 entries but must have 3");
  CHECK_THROWS(mr::invalid_value, mr::Subproblem1({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}),
               "Subproblem1: omega");
  CHECK_THROWS(mr::invalid_value,
               mr::Subproblem2({0, 0, 1}, {0, 0, 2}, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}),
               "Subproblem2: omega1 and omega2 are parallel");
  CHECK_THROWS(mr::invalid_value,
               mr::Subproblem3({0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, -1.0),
               "Subproblem3: delta");
  CHECK(std::string(mr::IkFamilyName(mr::IkFamily::ThreeParallelTwoIntersecting)) ==
        "three_parallel_two_intersecting");
  CHECK(std::string(mr::IkFamilyName(mr::IkFamily::SphericalWristTwoParallel)) ==
        "spherical_wrist_two_parallel");

  // The solver.
  arma::mat M, S;
  ur5(M, S);
  const arma::vec q0{0.4, -1.1, 1.3, -0.9, 1.2, 0.3};
  const arma::mat T = mr::FKinSpace(M, S, q0);
  const double inf = std::numeric_limits<double>::infinity();
  arma::vec lo(6), hi(6);
  lo.fill(-inf);
  hi.fill(inf);
  mr::AnalyticIkSolver a(mr::IkForm::Space, M, S, lo, hi);
  CHECK(a.family() == mr::IkFamily::ThreeParallelTwoIntersecting && a.dof() == 6);
  CHECK(a.options().detection_tolerance == 1e-6);
  std::vector<mr::AnalyticIkSolution> out;
  out.reserve(8);
  mr::AnalyticIkQuery query;
  query.reference = q0;
  a.solve(T, out, query);
  CHECK(out.size() == 8);
  for (const auto& s : out) {
    CHECK(s.exact && !s.continuum && s.within_limits);
    CHECK_NEAR(mr::FKinSpace(M, S, arma::vec(s.theta.data(), 6)), T, 1e-9);
  }
  CHECK_NEAR(arma::vec(out[0].theta.data(), 6), q0, 1e-9);
  // Copy, self-assignment, move; a moved-from solver refuses to solve.
  mr::AnalyticIkSolver b(a);
  const auto ob = b.solve(T, query);
  CHECK(ob.size() == out.size());
  for (std::size_t k = 0; k < ob.size(); ++k) CHECK(ob[k].theta == out[k].theta);
  mr::AnalyticIkSolver& self = b;
  b = self;
  CHECK(b.solve(T).size() == 8);
  mr::AnalyticIkSolver c(std::move(b));
  CHECK(c.solve(T).size() == 8 && c.family() == a.family());
  CHECK_THROWS(std::logic_error, b.solve(T), "moved from");
  b = c;
  CHECK(b.solve(T).size() == 8);
  // Errors: out untouched.
  const std::vector<mr::AnalyticIkSolution> before = out;
  CHECK_THROWS(mr::dimension_mismatch, a.solve(arma::eye(3, 3), out),
               "AnalyticIkSolver::solve: T is 3x3 but must be 4x4");
  mr::AnalyticIkQuery bad;
  bad.reference = arma::vec{0, 0, 0};
  CHECK_THROWS(mr::dimension_mismatch, a.solve(T, out, bad),
               "AnalyticIkSolver::solve: reference has 3 entries but the chain has 6 joints");
  arma::mat Tbad = T;
  Tbad(0, 0) = NAN;
  CHECK_THROWS(mr::invalid_value, a.solve(Tbad, out), "not finite");
  Tbad = T;
  Tbad(0, 0) *= 1.01;
  CHECK_THROWS(mr::invalid_value, a.solve(Tbad, out), "rigid");
  CHECK(out.size() == before.size() && out[0].theta == before[0].theta);
  CHECK_THROWS(mr::dimension_mismatch, mr::AnalyticIkSolver(mr::IkForm::Space, M, S.rows(0, 4), lo, hi),
               "AnalyticIkSolver: Slist has 5 rows but must have 6");
  CHECK_THROWS(mr::dimension_mismatch,
               mr::AnalyticIkSolver(mr::IkForm::Space, M, S, lo.head(5), hi),
               "AnalyticIkSolver: lower has 5 entries but Slist has 6 columns");
  mr::AnalyticIkOptions zero;
  zero.detection_tolerance = 0.0;
  CHECK_THROWS(mr::invalid_value, mr::AnalyticIkSolver(mr::IkForm::Space, M, S, lo, hi, zero),
               "detection_tolerance = 0 must be in");
  mr::AnalyticIkOptions big;
  big.detection_tolerance = 0.5;
  CHECK_THROWS(mr::invalid_value, mr::AnalyticIkSolver(mr::IkForm::Space, M, S, lo, hi, big),
               "detection_tolerance = 0.5");
  CHECK_THROWS(mr::invalid_value,
               mr::AnalyticIkSolver(mr::IkForm::Space, M, S.cols(0, 4), lo.head(5), hi.head(5)),
               "joints");
  // The one-shot form: its messages under its own name.
  const auto all = mr::IKinAnalytic(S, M, T);
  CHECK(all.size() == 8);
  CHECK_THROWS(mr::dimension_mismatch, mr::IKinAnalytic(S, M, arma::eye(3, 3)),
               "IKinAnalytic: T is 3x3");
  CHECK_THROWS(mr::invalid_value, mr::IKinAnalytic(S.cols(0, 4), M, T), "IKinAnalytic: ");
}

// IkOptions::analytic_seeds through the C ABI: the seeds make a covered arm's solve need no
// random restart.
void ik_analytic_seeds() {
  arma::mat M, S;
  ur5(M, S);
  arma::vec lo(6), hi(6);
  lo.fill(-M_PI);
  hi.fill(M_PI);
  const arma::mat T = mr::FKinSpace(M, S, arma::vec{0.4, -1.1, 1.3, -0.9, 1.2, 0.3});
  mr::IkOptions o;
  o.max_time_s = std::nullopt;
  o.max_iterations = 20000;
  o.analytic_seeds = true;
  mr::IkSolver s(mr::IkForm::Space, M, S, lo, hi, o);
  const auto r = s.solve(T, arma::vec{-2.5, 2.0, -2.0, 2.5, -2.0, 2.0});
  CHECK(r.second.success && r.second.restarts == 0);
  CHECK(s.options().analytic_seeds);
  CHECK_THROWS(mr::invalid_value, mr::IkSolver(mr::IkForm::Space, M, S.cols(0, 4), lo.head(5), hi.head(5), o),
               "analytic_seeds");
}

}  // namespace

int main() {
  rigid_body();
  kinematics();
  dynamics();
  trajectory_control();
  model();
  ik_solver();
  analytic_ik();
  ik_analytic_seeds();
  if (failures) {
    std::fprintf(stderr, "test_cpp_layer: %d of %d checks FAILED\n", failures, checks);
    return 1;
  }
  std::printf("test_cpp_layer: all %d checks passed\n", checks);
  return 0;
}
