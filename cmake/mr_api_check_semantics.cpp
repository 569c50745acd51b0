// The semantic half of the API check (cmake/mr_backend_checks.cmake): compiled, with the
// generated address-taking translation unit, into mr_api_check_cpp and mr_api_check_rust,
// so one program runs against both backends. It fails to compile when a backend's
// Model, Robot, IkSolver or AnalyticIkSolver differs in copy or move semantics from the documented value
// types, and fails at run time when a backend constructs, copies, moves or refuses
// differently: every expected value and message below is written out once, here.
#include <modern_robotics/modern_robotics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

// Value types on both backends (docs/SPEC.md §1 "One API, two backends").
template <class T>
constexpr bool kValueType = std::is_copy_constructible_v<T> && std::is_copy_assignable_v<T> &&
                            std::is_nothrow_move_constructible_v<T> &&
                            std::is_nothrow_move_assignable_v<T> && std::is_destructible_v<T>;
static_assert(kValueType<mr::Model>, "mr::Model must be copyable and nothrow-movable");
static_assert(kValueType<mr::IkSolver>, "mr::IkSolver must be copyable and nothrow-movable");
static_assert(kValueType<mr::AnalyticIkSolver>,
              "mr::AnalyticIkSolver must be copyable and nothrow-movable");
static_assert(kValueType<mr::AnalyticIkSolution> && kValueType<mr::AnalyticIkOptions> &&
                  kValueType<mr::SubproblemSolutions> && kValueType<mr::Subproblem2Solutions>,
              "the analytic IK's option and result types must be value types");
// mr::Robot holds Armadillo matrices, whose moves are not noexcept (Armadillo 11): copyable
// and movable, the same on both backends.
static_assert(std::is_copy_constructible_v<mr::Robot> && std::is_copy_assignable_v<mr::Robot> &&
                  std::is_move_constructible_v<mr::Robot> && std::is_move_assignable_v<mr::Robot>,
              "mr::Robot must be copyable and movable");
static_assert(std::is_nothrow_move_constructible_v<mr::Robot> ==
                  std::is_nothrow_move_constructible_v<arma::mat>,
              "mr::Robot moves as its matrices do");
static_assert(kValueType<mr::UrdfOptions>, "mr::UrdfOptions must be a value type");
static_assert(kValueType<mr::IkOptions>, "mr::IkOptions must be a value type");
static_assert(kValueType<mr::IkReport>, "mr::IkReport must be a value type");
static_assert(!std::is_default_constructible_v<mr::IkSolver>,
              "mr::IkSolver has no empty state to construct");
static_assert(!std::is_default_constructible_v<mr::AnalyticIkSolver>,
              "mr::AnalyticIkSolver has no empty state to construct");
static_assert(std::is_base_of_v<std::invalid_argument, mr::dimension_mismatch> &&
                  std::is_base_of_v<std::invalid_argument, mr::invalid_value> &&
                  std::is_base_of_v<std::runtime_error, mr::singular_error>,
              "the exception hierarchy of errors.hpp");

int checks = 0;
int failures = 0;

void expect(bool ok, int line, const std::string& what) {
  ++checks;
  if (!ok) {
    ++failures;
    std::printf("mr_api_check_semantics.cpp:%d: FAIL: %s\n", line, what.c_str());
  }
}
#define EXPECT(cond) expect((cond), __LINE__, #cond)

// The call throws E with exactly `message` ("": any message, where the backends' own
// parsers or numerics word it).
template <class E, class F>
void expect_throw(int line, F&& f, const std::string& message) {
  ++checks;
  try {
    f();
  } catch (const E& e) {
    if (!message.empty() && e.what() != message) {
      ++failures;
      std::printf("mr_api_check_semantics.cpp:%d: FAIL: message \"%s\", expected \"%s\"\n",
                  line, e.what(), message.c_str());
    }
    return;
  } catch (const std::exception& e) {
    ++failures;
    std::printf("mr_api_check_semantics.cpp:%d: FAIL: wrong exception type: %s\n", line,
                e.what());
    return;
  }
  ++failures;
  std::printf("mr_api_check_semantics.cpp:%d: FAIL: no exception\n", line);
}
#define EXPECT_THROW(E, call, msg) expect_throw<E>(__LINE__, [&] { (void)(call); }, msg)

// The UR5 of Modern Robotics Example 4.5.
void ur5(arma::mat& M, arma::mat& S) {
  const double W1 = 0.109, W2 = 0.082, L1 = 0.425, L2 = 0.392, H1 = 0.089, H2 = 0.095;
  M = {{-1, 0, 0, L1 + L2}, {0, 0, 1, W1 + W2}, {0, 1, 0, H1 - H2}, {0, 0, 0, 1}};
  S = arma::mat{{0, 0, 1, 0, 0, 0},        {0, 1, 0, -H1, 0, 0},
                {0, 1, 0, -H1, 0, L1},     {0, 1, 0, -H1, 0, L1 + L2},
                {0, 0, -1, -W1, L1 + L2, 0}, {0, 1, 0, H2 - H1, 0, L1 + L2}}
          .t();
}

// The analytic IK (docs/SPEC.md §11): construct, copy, move, solve, and each documented
// exception. Shape errors are checked by the layer with the C++ library's messages, so
// they are compared exactly; domain errors are each implementation's own (the Rust
// crate's through the C ABI), so only their type is.
void analytic_ik() {
  const auto s1 = mr::Subproblem1(arma::vec{0, 0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                                  arma::vec{0, 1, 0});
  EXPECT(s1.count == 1 && s1.exact && !s1.continuum &&
         std::abs(s1.theta[0] - 1.5707963267948966) < 1e-12);
  const auto s2 = mr::Subproblem2(arma::vec{0, 0, 1}, arma::vec{0, 1, 0}, arma::vec{0, 0, 0},
                                  arma::vec{0, 0, 1}, arma::vec{1, 0, 0});
  EXPECT(s2.count >= 1 && s2.exact);
  bool pair = false;  // (θ₁, θ₂) = (0, π/2): Rot_z(0) Rot_y(π/2) (0, 0, 1) = (1, 0, 0)
  for (std::size_t k = 0; k < s2.count; ++k)
    pair = pair || (std::abs(s2.theta[k][0]) < 1e-9 &&
                    std::abs(s2.theta[k][1] - 1.5707963267948966) < 1e-9);
  EXPECT(pair);
  const auto s3 = mr::Subproblem3(arma::vec{0, 0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                                  arma::vec{0, 1, 0}, std::sqrt(2.0));
  EXPECT(s3.count == 2 && s3.exact);
  const auto s4 = mr::Subproblem4(arma::vec{0, 0, 1}, arma::vec{0, 0, 0}, arma::vec{0, 1, 0},
                                  arma::vec{1, 0, 0}, 0.5);
  EXPECT(s4.count == 2 && s4.exact && !s4.continuum);
  EXPECT(std::string(mr::IkFamilyName(mr::IkFamily::SphericalWristTwoIntersecting)) ==
         "spherical_wrist_two_intersecting");

  arma::mat M, S;
  ur5(M, S);
  const arma::vec q0{0.4, -1.1, 1.3, -0.9, 1.2, 0.3};
  const arma::mat T = mr::FKinSpace(M, S, q0);
  arma::vec lo(6), hi(6);
  lo.fill(-4.0);
  hi.fill(4.0);
  const mr::AnalyticIkSolver solver(mr::IkForm::Space, M, S, lo, hi);
  EXPECT(solver.family() == mr::IkFamily::ThreeParallelTwoIntersecting && solver.dof() == 6);
  mr::AnalyticIkQuery query;
  query.reference = q0;
  const std::vector<mr::AnalyticIkSolution> sols = solver.solve(T, query);
  EXPECT(sols.size() == 8);
  bool fk_ok = true;
  for (const auto& s : sols)
    fk_ok = fk_ok && s.exact && arma::approx_equal(mr::FKinSpace(M, S, arma::vec(s.theta.data(), 6)),
                                                   T, "absdiff", 1e-9);
  EXPECT(fk_ok);
  EXPECT(!sols.empty() && arma::approx_equal(arma::vec(sols[0].theta.data(), 6), q0, "absdiff", 1e-9));
  mr::AnalyticIkSolver copy = solver;
  mr::AnalyticIkSolver moved = std::move(copy);
  copy = moved;  // assigning to a moved-from solver makes it usable again
  const auto again = copy.solve(T, query);
  EXPECT(again.size() == sols.size() && again[0].theta == sols[0].theta);
  EXPECT(mr::IKinAnalytic(S, M, T).size() == 8);

  EXPECT_THROW(mr::dimension_mismatch,
               mr::Subproblem1(arma::vec{0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                               arma::vec{0, 1, 0}),
               "Subproblem1: omega has 2 entries but must have 3");
  EXPECT_THROW(mr::invalid_value,
               mr::Subproblem1(arma::vec{0, 0, 0}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                               arma::vec{0, 1, 0}),
               "");
  EXPECT_THROW(mr::invalid_value,
               mr::Subproblem3(arma::vec{0, 0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                               arma::vec{0, 1, 0}, -1.0),
               "");
  EXPECT_THROW(mr::dimension_mismatch, mr::AnalyticIkSolver(mr::IkForm::Space, arma::eye(3, 3), S, lo, hi),
               "AnalyticIkSolver: M is 3x3 but must be 4x4");
  EXPECT_THROW(mr::dimension_mismatch,
               mr::AnalyticIkSolver(mr::IkForm::Body, M, S, lo.head(5), hi),
               "AnalyticIkSolver: lower has 5 entries but Blist has 6 columns");
  EXPECT_THROW(mr::invalid_value,
               mr::AnalyticIkSolver(mr::IkForm::Space, M, S.cols(0, 4), lo.head(5), hi.head(5)),
               "");
  mr::AnalyticIkOptions zero;
  zero.detection_tolerance = 0.0;
  EXPECT_THROW(mr::invalid_value, mr::AnalyticIkSolver(mr::IkForm::Space, M, S, lo, hi, zero), "");
  EXPECT_THROW(mr::dimension_mismatch, solver.solve(arma::eye(3, 3)),
               "AnalyticIkSolver::solve: T is 3x3 but must be 4x4");
  mr::AnalyticIkQuery short_ref;
  short_ref.reference = arma::vec{0.0, 0.0};
  EXPECT_THROW(mr::dimension_mismatch, solver.solve(T, short_ref),
               "AnalyticIkSolver::solve: reference has 2 entries but the chain has 6 joints");
  arma::mat not_rigid = T;
  not_rigid(0, 0) *= 1.01;
  EXPECT_THROW(mr::invalid_value, solver.solve(not_rigid), "");
  EXPECT_THROW(mr::dimension_mismatch, mr::IKinAnalytic(S, M, arma::eye(3, 3)),
               "IKinAnalytic: T is 3x3 but must be 4x4");

  // IkOptions::analytic_seeds: a covered arm needs no random restart; a copy answers as
  // the original; an uncovered chain is refused.
  mr::IkOptions seeded;
  seeded.max_time_s = std::nullopt;
  seeded.max_iterations = 20000;
  seeded.analytic_seeds = true;
  arma::vec plo(6), phi(6);
  plo.fill(-3.14159);
  phi.fill(3.14159);
  mr::IkSolver ik(mr::IkForm::Space, M, S, plo, phi, seeded);
  mr::IkSolver ik2 = ik;
  const arma::vec far_guess{-2.5, 2.0, -2.0, 2.5, -2.0, 2.0};
  const auto [th1, r1] = ik.solve(T, far_guess);
  const auto [th2, r2] = ik2.solve(T, far_guess);
  EXPECT(r1.success && r1.restarts == 0 && r2.success && r2.iterations == r1.iterations);
  EXPECT(arma::approx_equal(mr::FKinSpace(M, S, th1), T, "absdiff", 1e-9));
  EXPECT(ik2.options().analytic_seeds);
  EXPECT_THROW(mr::invalid_value,
               mr::IkSolver(mr::IkForm::Space, M, S.cols(0, 4), plo.head(5), phi.head(5), seeded),
               "");
}

// Two revolute joints about z, a side branch ("js", revolute, limits [-1, 1]) on link a.
const char* const kUrdf = R"(<robot name="two">
  <link name="base"/>
  <link name="a"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.5 0 0"/><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.2"/></inertial></link>
  <link name="side"><inertial><origin xyz="0 0.3 0"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="5" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="5" velocity="1"/></joint>
  <joint name="js" type="revolute"><parent link="a"/><child link="side"/><origin xyz="0 0 0.2"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
</robot>)";

}  // namespace

int mr_api_semantics() {
  // Robot: construct, copy, move, JSON round trip, locking.
  mr::UrdfOptions opts;
  opts.tip = "b";
  mr::Robot robot = mr::RobotFromURDF(kUrdf, opts);
  EXPECT(robot.dof() == 2);
  EXPECT(mr::RobotFromURDF(kUrdf, "", "b").joints == robot.joints);
  mr::Robot copy = robot;
  EXPECT(copy.joints == robot.joints && arma::approx_equal(copy.Slist, robot.Slist, "absdiff", 0.0));
  mr::Robot moved = std::move(copy);
  EXPECT(moved.name == "two");
  const std::string json = mr::RobotToJSON(moved);
  const mr::Robot back = mr::RobotFromJSON(json);
  EXPECT(mr::RobotToJSON(back) == json);
  EXPECT(json.rfind("{\n  \"name\": \"two\",\n  \"base\": \"base\",\n  \"tip\": \"b\",\n  \"n\": 2,", 0) == 0);
  mr::UrdfOptions locked = opts;
  locked.lock["js"] = 0.5;
  const mr::Robot bent = mr::RobotFromURDF(kUrdf, locked);
  EXPECT(!arma::approx_equal(bent.Glist[0], robot.Glist[0], "absdiff", 1e-12));
  EXPECT(arma::approx_equal(bent.Slist, robot.Slist, "absdiff", 0.0));

  // Model from the robot: copy and move.
  mr::Model model = robot.model();
  mr::Model model2 = model;
  mr::Model model3 = std::move(model2);
  arma::mat T;
  model3.FKinSpace(arma::vec{0.0, 0.0}, T);
  EXPECT(arma::approx_equal(T, robot.M, "absdiff", 1e-12));

  // IkSolver: construct, copy, move; a copy answers exactly as the original.
  mr::IkOptions ik;
  ik.max_time_s = std::nullopt;
  ik.max_iterations = 500;
  mr::IkSolver solver(mr::IkForm::Space, robot.M, robot.Slist, robot.lower, robot.upper, ik);
  mr::IkSolver solver2 = solver;
  arma::mat target;
  model3.FKinSpace(arma::vec{0.3, -0.4}, target);
  const auto [theta1, rep1] = solver.solve(target, arma::vec{0.0, 0.0});
  const auto [theta2, rep2] = solver2.solve(target, arma::vec{0.0, 0.0});
  EXPECT(rep1.success && rep2.success && rep1.iterations == rep2.iterations);
  EXPECT(arma::approx_equal(theta1, theta2, "absdiff", 0.0));
  mr::IkSolver solver3 = std::move(solver2);
  solver2 = solver3;  // assigning to a moved-from solver makes it usable again
  EXPECT(solver2.dof() == 2 && solver3.options().max_iterations == 500u);
  EXPECT(solver2.solve(target, arma::vec{0.0, 0.0}).second.iterations == rep1.iterations);

  // Every documented exception type, and one message, for a bad input.
  const arma::vec lo = robot.lower, hi = robot.upper;
  EXPECT_THROW(mr::dimension_mismatch,
               mr::IkSolver(mr::IkForm::Space, arma::eye(3, 3), robot.Slist, lo, hi),
               "IkSolver: M is 3x3 but must be 4x4");
  mr::IkOptions zero;
  zero.max_time_s = 0.0;
  EXPECT_THROW(mr::invalid_value,
               mr::IkSolver(mr::IkForm::Space, robot.M, robot.Slist, lo, hi, zero),
               "IkSolver: max_time_s = 0 must be a number of seconds in (0, 86400] (use "
               "std::nullopt for no limit)");
  mr::IkOptions none;
  none.max_time_s = std::nullopt;
  EXPECT_THROW(mr::invalid_value,
               mr::IkSolver(mr::IkForm::Space, robot.M, robot.Slist, lo, hi, none),
               "IkSolver: neither a time budget nor an iteration cap: the search would not end");
  EXPECT_THROW(mr::dimension_mismatch, solver.solve(target, arma::vec{0.0}),
               "IkSolver::solve: guess has 1 entries but the chain has 2 joints");
  EXPECT_THROW(mr::invalid_value, solver.solve(target, arma::vec{3.0, 0.0}),
               "IkSolver::solve: guess[0] = 3 is outside the limits [-2, 2]");
  mr::UrdfOptions bad_lock = opts;
  bad_lock.lock["js"] = 2.0;
  EXPECT_THROW(mr::invalid_value, mr::RobotFromURDF(kUrdf, bad_lock),
               "RobotFromURDF: <joint name=\"js\"> (line 8): the locked value 2 is outside its "
               "limits [-1, 1]");
  EXPECT_THROW(mr::invalid_value, mr::RobotFromJSON("{\"name\": 1, \"x\": 2}"),
               "RobotFromJSON: unknown key \"x\"");
  EXPECT_THROW(mr::invalid_value, mr::RobotFromJSON("{\"name\": 1}"),
               "RobotFromJSON: key \"base\" missing");
  EXPECT_THROW(std::invalid_argument, mr::RobotFromJSON("[1, 2"), "");
  std::vector<arma::mat> no_mass(2, arma::zeros(6, 6));
  const mr::Model massless(robot.M, robot.Slist, robot.Mlist, no_mass);
  arma::vec dd;
  EXPECT_THROW(mr::singular_error,
               massless.ForwardDynamics(arma::vec{0, 0}, arma::vec{0, 0}, arma::vec{0, 0},
                                        arma::vec{0, 0, -9.81}, arma::zeros(6), dd),
               "");
  analytic_ik();
  // A chain of two joints is no covered 6R arm (from a Robot, as from its matrices).
  EXPECT_THROW(mr::invalid_value, mr::AnalyticIkSolver(robot), "");
  // AnalyticIkSolver: a UR5 (textbook Example 4.5), copied and moved; every solution of a
  // generic pose is exact and the θ it came from is among them.
  {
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
    const mr::AnalyticIkSolver a(mr::IkForm::Space, M, S, lo, hi);
    mr::AnalyticIkSolver b = a;
    const mr::AnalyticIkSolver c = std::move(b);
    EXPECT(c.family() == mr::IkFamily::ThreeParallelTwoIntersecting && c.dof() == 6);
    const arma::vec q{0.3, -0.5, 0.6, 0.1, 0.8, -1.2};
    const arma::mat T = mr::FKinSpace(M, S, q);
    mr::AnalyticIkQuery query;
    query.reference = q;
    const std::vector<mr::AnalyticIkSolution> sols = c.solve(T, query);
    EXPECT(sols.size() == 8);
    bool all_exact = true;
    for (const auto& x : sols) all_exact = all_exact && x.exact && x.within_limits;
    EXPECT(all_exact);
    double d = 0.0;
    for (int i = 0; i < 6; ++i) d = std::max(d, std::abs(sols[0].theta[i] - q(i)));
    EXPECT(d < 1e-9);
    EXPECT(mr::IKinAnalytic(S, M, T).size() == 8);
    EXPECT(mr::Subproblem1(arma::vec{0, 0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                           arma::vec{0, 1, 0})
               .count == 1);
    EXPECT_THROW(mr::dimension_mismatch,
                 mr::Subproblem1(arma::vec{0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                                 arma::vec{0, 1, 0}),
                 "");
    EXPECT_THROW(mr::invalid_value,
                 mr::Subproblem3(arma::vec{0, 0, 1}, arma::vec{0, 0, 0}, arma::vec{1, 0, 0},
                                 arma::vec{0, 1, 0}, -1.0),
                 "");
    EXPECT_THROW(mr::invalid_value, mr::AnalyticIkSolver(mr::IkForm::Space, M, S.cols(0, 4),
                                                         lo.head(5), hi.head(5)),
                 "");
  }
  std::printf("%s backend: %d semantic checks, %d failed\n", MR_BACKEND_RUST ? "rust" : "cpp",
              checks, failures);
  return failures == 0 ? 0 : 1;
}
