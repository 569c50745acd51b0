// mr::Robot, the robot JSON, locked side branches and mr::IkSolver's value semantics,
// through the public API only: compiled into mr_cpp_tests (the C++ library) and into
// mr_cpp_layer_tests (the same API over the Rust crate's C ABI), so every expectation below
// holds on both backends, messages included.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>

#include "modern_robotics/modern_robotics.hpp"

namespace {

std::string fixture(const std::string& name) {
  std::ifstream f(std::string(MR_SOURCE_DIR) + "/fixtures/robots/urdf/" + name, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// One revolute joint about z with a side branch "js" (revolute about x, limits [-1, 1]) and
// a fixed side link "cam" hanging from the arm.
const char* const kBranch = R"(<robot name="branch">
  <link name="base"/>
  <link name="arm"><inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="side"><inertial><origin xyz="0 0.5 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="cam"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="5" velocity="1"/></joint>
  <joint name="js" type="revolute"><parent link="arm"/><child link="side"/><origin xyz="0 0 1"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
  <joint name="jc" type="fixed"><parent link="arm"/><child link="cam"/></joint>
  <link name="tip"/>
  <joint name="jt" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="1 0 0"/></joint>
</robot>)";

mr::Robot branch(std::map<std::string, double> lock = {}) {
  mr::UrdfOptions o;
  o.tip = "tip";
  o.lock = std::move(lock);
  return mr::RobotFromURDF(kBranch, o);
}

}  // namespace

TEST_CASE("both backends: IkSolver and Model are copyable, nothrow-movable values, Robot copyable",
          "[urdf][ik][both]") {
  STATIC_REQUIRE(std::is_copy_constructible_v<mr::IkSolver>);
  STATIC_REQUIRE(std::is_copy_assignable_v<mr::IkSolver>);
  STATIC_REQUIRE(std::is_nothrow_move_constructible_v<mr::IkSolver>);
  STATIC_REQUIRE(std::is_nothrow_move_assignable_v<mr::IkSolver>);
  STATIC_REQUIRE(std::is_copy_constructible_v<mr::Robot>);
  STATIC_REQUIRE(std::is_move_constructible_v<mr::Robot>);
  STATIC_REQUIRE(std::is_nothrow_move_constructible_v<mr::Model>);
  STATIC_REQUIRE(std::is_copy_constructible_v<mr::Model>);
}

TEST_CASE("both backends: a copied IkSolver answers exactly as the original, independently",
          "[ik][both]") {
  const mr::Robot r = mr::RobotFromURDF(fixture("ur5_robot.urdf"), "", "tool0");
  mr::IkOptions o;
  o.max_time_s = std::nullopt;
  o.max_iterations = 2000;
  mr::IkSolver a(mr::IkForm::Space, r.M, r.Slist, r.lower, r.upper, o);
  const arma::vec q{0.3, -0.8, 1.1, -0.4, 0.6, 0.2};
  const arma::mat T = mr::FKinSpace(r.M, r.Slist, q);
  const arma::vec guess(r.dof(), arma::fill::zeros);
  mr::IkSolver b = a;
  const auto [ta, ra] = a.solve(T, guess);
  const auto [tb, rb] = b.solve(T, guess);
  REQUIRE(ra.success);
  CHECK(rb.success);
  CHECK(ra.iterations == rb.iterations);
  CHECK(ra.restarts == rb.restarts);
  CHECK(arma::approx_equal(ta, tb, "absdiff", 0.0));
  // Copy-assignment over a solver of another chain, and a move.
  mr::IkSolver c(mr::IkForm::Space, arma::eye(4, 4), arma::mat(6, 0), arma::vec(), arma::vec(), o);
  CHECK(c.dof() == 0);
  c = a;
  CHECK(c.dof() == 6);
  mr::IkSolver d = std::move(c);
  const auto [td, rd] = d.solve(T, guess);
  CHECK(rd.iterations == ra.iterations);
  CHECK(arma::approx_equal(td, ta, "absdiff", 0.0));
  c = d;  // a moved-from solver may be assigned to
  CHECK(c.solve(T, guess).second.iterations == ra.iterations);
  // theta of another size is replaced; of the right size it is written in place.
  arma::vec theta(2);
  CHECK(a.solve(T, guess, theta).success);
  CHECK(theta.n_elem == 6);
}

TEST_CASE("both backends: the IkSolver options are checked the same way, with one message",
          "[ik][both]") {
  const mr::Robot r = mr::RobotFromURDF(fixture("ur5_robot.urdf"), "", "tool0");
  auto make = [&](mr::IkOptions o) {
    return message_of([&] { mr::IkSolver s(mr::IkForm::Space, r.M, r.Slist, r.lower, r.upper, o); });
  };
  mr::IkOptions o;
  o.max_time_s = 0.0;
  CHECK(make(o) ==
        "IkSolver: max_time_s = 0 must be a number of seconds in (0, 86400] (use std::nullopt "
        "for no limit)");
  o.max_time_s = 86400.5;
  CHECK(make(o) ==
        "IkSolver: max_time_s = 86400.5 must be a number of seconds in (0, 86400] (use "
        "std::nullopt for no limit)");
  o.max_time_s = -1.0;
  CHECK_THROWS_AS(mr::IkSolver(mr::IkForm::Space, r.M, r.Slist, r.lower, r.upper, o),
                  mr::invalid_value);
  o.max_time_s = 86400.0;  // one day is the longest budget
  CHECK(make(o) == "(no exception)");
  o.max_time_s = 1e-300;  // below 1 ns: a (tiny) budget, never an error
  CHECK(make(o) == "(no exception)");
  o.max_time_s = std::nullopt;
  CHECK(make(o) == "IkSolver: neither a time budget nor an iteration cap: the search would not end");
  o.max_iterations = 0;
  CHECK(make(o) == "IkSolver: max_iterations = 0 (leave it empty for no cap)");
  o.max_iterations = 10;
  CHECK(make(o) == "(no exception)");
  mr::IkOptions t;
  t.tolerance.components = -1;
  CHECK(make(t) == "IkSolver: tolerance = -1 must be a positive finite number");
  t.tolerance.kind = mr::IkTolerance::Kind::Norms;
  t.tolerance.eomg = 0;
  CHECK(make(t) == "IkSolver: eomg = 0, ev = 1e-05 must be positive finite numbers");
  // Shapes first, then the domains, in the C++ library's order.
  arma::vec lower = r.lower;
  lower(1) = arma::datum::nan;
  CHECK(message_of([&] { mr::IkSolver s(mr::IkForm::Space, r.M, r.Slist, lower, r.upper, t); }) ==
        "IkSolver: joint 1: a limit is NaN");
  CHECK(message_of([&] {
          mr::IkSolver s(mr::IkForm::Body, r.M, r.Blist.rows(0, 4), r.lower, r.upper);
        }) == "IkSolver: Blist has 5 rows but must have 6 (one screw axis per column), it is 5x6");
  CHECK(message_of([&] {
          mr::IkSolver s(mr::IkForm::Space, r.M, r.Slist, r.lower.head(5), r.upper);
        }) == "IkSolver: lower has 5 entries but Slist has 6 columns");
  arma::mat M = r.M;
  M(0, 1) = arma::datum::inf;
  CHECK(message_of([&] { mr::IkSolver s(mr::IkForm::Space, M, r.Slist, r.lower, r.upper); }) ==
        "IkSolver: M[4] = inf is not finite");
  mr::IkSolver s(mr::IkForm::Space, r.M, r.Slist, r.lower, r.upper);
  arma::mat T = r.M;
  T(0, 0) = 2;
  CHECK(message_of([&] { s.solve(T, arma::vec(6, arma::fill::zeros)); })
            .rfind("IkSolver::solve: T is not a rigid transform (|RtR - I| = ", 0) == 0);
  CHECK(message_of([&] { s.solve(arma::eye(3, 3), arma::vec(6, arma::fill::zeros)); }) ==
        "IkSolver::solve: T is 3x3 but must be 4x4");
  arma::vec theta{7.0};
  CHECK_THROWS_AS(s.solve(T, arma::vec(6, arma::fill::zeros), theta), mr::invalid_value);
  CHECK(theta.n_elem == 1);  // nothing written on an error
  CHECK(theta(0) == 7.0);
}

TEST_CASE("both backends: locked side branches move their inertia, and are checked",
          "[urdf][both]") {
  const mr::Robot zero = branch();
  const mr::Robot same = branch({{"js", 0.0}, {"jc", 0.0}});
  CHECK(arma::approx_equal(zero.Glist[0], same.Glist[0], "absdiff", 0.0));
  // Locked at ±1 rad about x, the side link's centre of mass (0, 0.5, 0) in its frame goes
  // to (0, 0.5 cos 1, ±0.5 sin 1) from the joint at z = 1; with the arm's unit mass at the
  // origin, the body's centre of mass (2/3 of the side link's) is (0, cos(1)/3, (2 ± sin 1)/3)
  // instead of (0, 1/3, 2/3).
  const mr::Robot bent = branch({{"js", 1.0}});
  const mr::Robot down = branch({{"js", -1.0}});
  CHECK(arma::approx_equal(bent.Slist, zero.Slist, "absdiff", 0.0));
  CHECK(zero.Mlist[0](1, 3) == Approx(1.0 / 3.0));
  CHECK(zero.Mlist[0](2, 3) == Approx(2.0 / 3.0));
  CHECK(bent.Mlist[0](1, 3) == Approx(std::cos(1.0) / 3.0));
  CHECK(bent.Mlist[0](2, 3) == Approx((2.0 + std::sin(1.0)) / 3.0));
  CHECK(down.Mlist[0](1, 3) == Approx(std::cos(1.0) / 3.0));
  CHECK(down.Mlist[0](2, 3) == Approx((2.0 - std::sin(1.0)) / 3.0));
  CHECK(message_of([] { branch({{"nope", 0.0}}); }) ==
        "RobotFromURDF: locked joint \"nope\" not found");
  CHECK(message_of([] { branch({{"j1", 0.1}}); }) ==
        "RobotFromURDF: <joint name=\"j1\"> (line 6): joint \"j1\" is on the chain and cannot "
        "be locked");
  CHECK(message_of([] { branch({{"js", 1e160}}); }) ==
        "RobotFromURDF: <joint name=\"js\"> (line 7): the locked value 1e+160 is outside its "
        "limits [-1, 1]");
  CHECK(message_of([] { branch({{"js", std::numeric_limits<double>::infinity()}}); }) ==
        "RobotFromURDF: <joint name=\"js\"> (line 7): the locked value inf is not finite");
  CHECK(message_of([] { branch({{"jc", 0.5}}); }) ==
        "RobotFromURDF: <joint name=\"jc\"> (line 8): only revolute, continuous and prismatic "
        "joints can be locked at a value other than 0");
  CHECK_THROWS_AS(branch({{"nope", 0.0}}), mr::invalid_value);
}

TEST_CASE("both backends: RobotToJSON reads back, RobotFromJSON checks rule 9", "[urdf][both]") {
  const std::pair<const char*, const char*> files[] = {{"panda.urdf", "panda_hand_tcp"},
                                                       {"ur5_robot.urdf", "tool0"},
                                                       {"prismatic.urdf", ""},
                                                       {"continuous.urdf", ""}};
  for (const auto& [f, tip] : files) {
    const mr::Robot r = mr::RobotFromURDF(fixture(f), "", tip);
    const std::string json = mr::RobotToJSON(r);
    const mr::Robot back = mr::RobotFromJSON(json);
    CHECK(mr::RobotToJSON(back) == json);
    CHECK(back.joints == r.joints);
    CHECK(arma::approx_equal(back.Blist, r.Blist, "absdiff", 0.0));
    CHECK(arma::approx_equal(back.lower, r.lower, "absdiff", 0.0));
    CHECK(arma::approx_equal(back.effort, r.effort, "absdiff", 0.0));
  }
  const mr::Robot r = branch();
  const std::string json = mr::RobotToJSON(r);
  CHECK(json.rfind("{\n  \"name\": \"branch\",\n  \"base\": \"base\",\n  \"tip\": \"tip\",\n"
                   "  \"n\": 1,\n  \"joints\": [\"j1\"],\n  \"types\": [\"revolute\"],\n"
                   "  \"M\": [\n    [1.0, 0.0, 0.0, 1.0],\n",
                   0) == 0);
  CHECK(json.find("\"g\": [0.0, 0.0, -9.81]\n}\n") != std::string::npos);
  CHECK(message_of([] { mr::RobotFromJSON("{\"n\": 1}"); }) == "RobotFromJSON: key \"name\" missing");
  CHECK(message_of([] { mr::RobotFromJSON("[]"); }) ==
        "RobotFromJSON: the document is not a JSON object");
  CHECK(message_of([] { mr::RobotFromJSON("{"); }).rfind("RobotFromJSON: not JSON: ", 0) == 0);
  CHECK_THROWS_AS(mr::RobotFromJSON("{"), mr::invalid_value);
  CHECK(message_of([] { mr::RobotFromJSON("{\"name\": \"\xff\"}"); }) ==
        "RobotFromJSON: json is not valid UTF-8");
  CHECK(message_of([] { mr::RobotFromJSON(std::string("{\0}", 3)); }) ==
        "RobotFromJSON: not JSON: a NUL character in the text");
  // Writing checks shapes, then the numbers JSON cannot hold, then rule 9.
  mr::Robot bad = r;
  bad.Mlist.pop_back();
  CHECK_THROWS_AS(mr::RobotToJSON(bad), mr::dimension_mismatch);
  CHECK(message_of([&] { mr::RobotToJSON(bad); }) ==
        "RobotToJSON: Mlist has 1 frames but must have 2");
  bad = r;
  bad.lower(0) = arma::datum::inf;
  CHECK(message_of([&] { mr::RobotToJSON(bad); }) ==
        "RobotToJSON: lower[0] is neither finite nor -inf (no limit)");
  bad = r;
  bad.joints[0] = "j\xc3";
  CHECK(message_of([&] { mr::RobotToJSON(bad); }) == "RobotToJSON: joints[0] is not valid UTF-8");
  bad = r;
  bad.M(0, 0) = 2;
  CHECK(message_of([&] { mr::RobotToJSON(bad); })
            .rfind("RobotFromJSON: \"M\" is not a rigid transform (‖RᵀR − I‖ = 3, det R = 2, ", 0) == 0);
}
