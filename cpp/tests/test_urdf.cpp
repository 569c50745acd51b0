// mr::RobotFromURDF (tinyxml2): every malformed file of fixtures/robots/urdf/malformed/ is
// rejected with mr::invalid_value naming what is wrong, in a one-line message; a small
// robot matches values computed by hand; text and path inputs agree. The Pinocchio
// comparisons are the cpp column of fixtures/urdf/ (conformance/cpp/urdf.cpp).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"

namespace {

const std::string kDir = std::string(MR_SOURCE_DIR) + "/fixtures/robots/urdf/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Malformed {
  const char* stem;
  const char* base;
  const char* tip;
  const char* want;  // part of the message (the same words as the Rust importer's)
};

const Malformed kMalformed[] = {
    {"base_not_found", "pedestal", "", "base link \"pedestal\" not found"},
    {"cycle", "", "", "cycle through link"},
    {"duplicate_joint", "", "", "<joint name=\"j\"> (line 7): a second joint named \"j\""},
    {"duplicate_link", "", "", "<link name=\"b\"> (line 5): a second link named \"b\""},
    {"empty", "", "", "not XML"},
    {"entity_expansion", "", "", "not XML"},
    {"floating_on_path", "", "", "<joint name=\"j\"> (line 5): a floating joint"},
    {"inertia_indefinite_products", "", "", "<link name=\"b\"> (line 4): inertia is not positive semi-definite"},
    {"inertia_missing_entry", "", "", "<inertia> (line 4): attribute izz missing"},
    {"inertia_not_psd", "", "", "<link name=\"b\"> (line 4): inertia is not positive semi-definite"},
    {"inertia_triangle", "", "", "triangle inequality"},
    {"inertial_without_mass", "", "", "<inertial> has no <mass>"},
    {"infinite_inertia", "", "", "ixx=\"inf\" is not a finite number"},
    {"infinite_upper", "", "", "upper=\"inf\" is not a finite number"},
    {"joint_without_child", "", "", "<joint name=\"j\"> (line 5): no <child>"},
    {"limit_without_effort", "", "", "<limit> has no effort"},
    {"limit_without_velocity", "", "", "<limit> has no velocity"},
    {"link_without_name", "", "", "<link> (line 4): attribute name missing"},
    {"lower_above_upper", "", "", "lower=1e+300 is above upper=-1e+300"},
    {"mimic_on_path", "", "", "<joint name=\"j2\"> (line 7): a mimic joint"},
    {"nan_mass", "", "", "value=\"nan\" is not a finite number"},
    {"nan_rpy", "", "", "rpy=\"0 NaN 0\": \"NaN\" is not a finite number"},
    {"negative_mass", "", "", "<link name=\"b\"> (line 4): negative mass -1"},
    {"negative_velocity", "", "", "velocity=-2 is negative"},
    {"no_links", "", "", "no <link>"},
    {"no_robot_root", "", "", "<model name=\"bad\"> (line 2), not <robot>"},
    {"non_number_xyz", "", "", "\"zero\" is not a finite number"},
    {"not_xml", "", "", "not XML"},
    {"planar_on_path", "", "", "a planar joint on the chain"},
    {"prismatic_without_limit", "", "", "a prismatic joint needs <limit>"},
    {"revolute_without_limit", "", "", "a revolute joint needs <limit>"},
    {"several_leaves", "", "", "2 leaves (\"b\", \"c\"): give the tip link"},
    {"several_roots", "", "", "roots \"a\", \"c\""},
    {"tip_is_base", "", "", "is the base link"},
    {"tip_not_below_base", "b", "c", "tip link \"c\" is not below base link \"b\""},
    {"tip_not_found", "", "hand", "tip link \"hand\" not found"},
    {"truncated", "", "", "not XML"},
    {"two_parents", "", "", "link \"c\" has two parents: joints \"j2\" and \"j3\""},
    {"unknown_child", "", "", "unknown link \"nowhere\" in <child>"},
    {"unknown_joint_type", "", "", "unknown joint type \"hinge\""},
    {"unknown_parent", "", "", "unknown link \"nowhere\" in <parent>"},
    {"xyz_two_numbers", "", "", "must hold 3 numbers (has 2)"},
    {"zero_axis", "", "", "the joint axis is zero"},
};

}  // namespace

TEST_CASE("RobotFromURDF rejects every malformed file naming what is wrong", "[urdf]") {
  int count = 0;
  for (const Malformed& m : kMalformed) {
    ++count;
    const std::string path = kDir + "malformed/" + m.stem + ".urdf";
    const std::string text = slurp(path);
    std::vector<std::string> args = {path};
    if (text.find('<') != std::string::npos) args.push_back(text);  // else it reads as a path
    for (const std::string& arg : args) {
      INFO(m.stem);
      try {
        (void)mr::RobotFromURDF(arg, m.base, m.tip);
        FAIL("no exception");
      } catch (const mr::invalid_value& e) {
        const std::string msg = e.what();
        CHECK(msg.rfind("RobotFromURDF: ", 0) == 0);
        CHECK(msg.find('\n') == std::string::npos);
        CHECK_THAT(msg, Catch::Contains(m.want));
      }
    }
  }
  CHECK(count >= 30);
  CHECK_THROWS_AS(mr::RobotFromURDF(kDir + "no_such.urdf"), mr::invalid_value);
}

TEST_CASE("RobotFromURDF on a one-joint robot gives the values computed by hand", "[urdf]") {
  // pivot: origin (0, 0, 1) with yaw 0.3, axis x; the rod's centre of mass at (0, 0, -0.4),
  // inertia diag(0.064, 0.064, 0.001) rolled by 0.1, 1.2 kg; the tip 0.8 below the joint.
  const mr::Robot r = mr::RobotFromURDF(kDir + "one_dof.urdf");
  const mr::Robot t = mr::RobotFromURDF(slurp(kDir + "one_dof.urdf"));
  REQUIRE(r.dof() == 1);
  CHECK(r.name == "one_dof");
  CHECK(r.base == "base");
  CHECK(r.tip == "bob");
  CHECK(r.joints == std::vector<std::string>{"pivot"});
  CHECK(r.types == std::vector<mr::JointType>{mr::JointType::Revolute});
  const double c = std::cos(0.3), s = std::sin(0.3), cr = std::cos(0.1), sr = std::sin(0.1);
  const arma::vec S = {c, s, 0, -s, c, 0};
  CHECK(arma::abs(r.Slist.col(0) - S).max() < 1e-15);
  arma::mat M = {{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0.2}, {0, 0, 0, 1}};
  CHECK(arma::abs(r.M - M).max() < 1e-15);
  M(2, 3) = 0.6;
  CHECK(arma::abs(r.Mlist.at(0) - M).max() < 1e-15);
  const arma::mat tipframe = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, -0.4}, {0, 0, 0, 1}};
  CHECK(arma::abs(r.Mlist.at(1) - tipframe).max() < 1e-15);
  arma::mat G(6, 6, arma::fill::zeros);
  G(0, 0) = 0.064;
  G(1, 1) = 0.064 * cr * cr + 0.001 * sr * sr;
  G(1, 2) = G(2, 1) = (0.064 - 0.001) * cr * sr;
  G(2, 2) = 0.064 * sr * sr + 0.001 * cr * cr;
  G(3, 3) = G(4, 4) = G(5, 5) = 1.2;
  CHECK(arma::abs(r.Glist.at(0) - G).max() < 1e-15);
  CHECK(r.lower(0) == -2.5);
  CHECK(r.upper(0) == 2.8);
  CHECK(r.velocity(0) == 5);
  CHECK(r.effort(0) == 20);
  CHECK(arma::abs(r.g - arma::vec{0, 0, -9.81}).max() == 0);
  CHECK(arma::abs(t.Glist.at(0) - r.Glist.at(0)).max() == 0);
  // Blist = Ad(M^-1) Slist (Eq. 4.16), and the Model agrees with the free function.
  CHECK(arma::abs(r.Blist - mr::Adjoint(mr::TransInv(r.M)) * r.Slist).max() < 1e-15);
  mr::Model model = r.model();
  arma::mat T;
  model.FKinSpace(arma::vec{0.7}, T);
  CHECK(arma::abs(T - mr::FKinSpace(r.M, r.Slist, arma::vec{0.7})).max() < 1e-14);
}

TEST_CASE("RobotFromURDF: continuous joints are unbounded, with default and explicit links",
          "[urdf]") {
  const mr::Robot r = mr::RobotFromURDF(kDir + "continuous.urdf");
  REQUIRE(r.dof() == 4);
  CHECK(r.types.at(0) == mr::JointType::Continuous);
  CHECK(std::isinf(r.lower(0)));
  CHECK(r.lower(0) < 0);
  CHECK(std::isinf(r.upper(0)));
  CHECK(std::isinf(r.velocity(0)));
  CHECK(r.velocity(3) == 6);
  CHECK(r.effort(3) == 5);
  CHECK_THROWS_WITH(mr::RobotFromURDF(kDir + "branched.urdf"),
                    Catch::Contains("give the tip link"));
  const mr::Robot arm = mr::RobotFromURDF(kDir + "branched.urdf", "torso", "right_tcp");
  CHECK(arm.joints == std::vector<std::string>{"right_shoulder", "right_elbow", "right_wrist"});
  const mr::Robot panda = mr::RobotFromURDF(kDir + "panda.urdf", "", "panda_hand_tcp");
  CHECK(panda.dof() == 7);
  CHECK(panda.base == "panda_link0");
}

namespace {

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// one_dof.urdf with <x> nested inside <robot> so that the deepest element is at `depth`
/// (<robot> is depth 1).
std::string nested(std::size_t depth) {
  return replace(slurp(kDir + "one_dof.urdf"), "</robot>",
                 repeat("<x>", depth - 1) + repeat("</x>", depth - 1) + "</robot>");
}

}  // namespace

TEST_CASE("RobotFromURDF: the element nesting limit is 64, as in the Rust importer", "[urdf]") {
  const mr::Robot want = mr::RobotFromURDF(kDir + "one_dof.urdf");
  const mr::Robot r = mr::RobotFromURDF(nested(64));
  CHECK(arma::abs(r.Slist - want.Slist).max() == 0);
  CHECK(arma::abs(r.Glist.at(0) - want.Glist.at(0)).max() == 0);
  // Siblings, empty elements, and markup in comments, CDATA, processing instructions and
  // quoted attribute values are not levels.
  const std::string noise = repeat("<e/><e></e>", 1000) + "<!-- " + repeat("<x>", 1000) +
                            " --><y a=\"x>\" b='/>'><![CDATA[" + repeat("<x>", 1000) +
                            "]]></y>";
  // (A processing instruction after the XML declaration; test_urdf_rules.cpp has them
  // inside elements too.)
  CHECK(mr::RobotFromURDF(replace(replace(nested(63), "</robot>", noise + "</robot>"),
                                  "?>", "?><?pi <x> ?>"))
            .dof() == 1);
  const std::string msg =
      "RobotFromURDF: <x> (line 25): the elements nest 65 deep, more than the limit of 64";
  for (std::size_t depth : {65, 5000, 30000}) {
    CAPTURE(depth);
    CHECK_THROWS_AS(mr::RobotFromURDF(nested(depth)), mr::invalid_value);
    CHECK_THROWS_WITH(mr::RobotFromURDF(nested(depth)), msg);
  }
  // A "/>" inside a quoted attribute value does not make the element empty.
  CHECK_THROWS_WITH(
      mr::RobotFromURDF(replace(nested(64), "<x></x>", "<x><x a=\"/>\" b='/>'></x></x>")), msg);
  CHECK_THROWS_WITH(mr::RobotFromURDF("<robot name=\"r\"><link name=\"a\"/>" +
                                      repeat("<x>", 30000) + repeat("</x>", 30000) + "</robot>"),
                    Catch::Contains("(line 1)") && Catch::Contains("limit of 64"));
  CHECK_THROWS_WITH(
      mr::RobotFromURDF("<robot name=\"r\">\n" + repeat("<x>", 63) + "\n<deep attr=\"v\">\n"),
      Catch::Contains("<deep> (line 3): the elements nest 65 deep"));
}

TEST_CASE("RobotFromURDF normalises the joint axis scale-safely, as the Rust importer",
          "[urdf]") {
  const std::string base = slurp(kDir + "one_dof.urdf");
  const mr::Robot want = mr::RobotFromURDF(base);
  const auto with_axis = [&](const std::string& xyz) {
    return mr::RobotFromURDF(
        replace(base, "<axis xyz=\"1 0 0\"/>", "<axis xyz=\"" + xyz + "\"/>"));
  };
  for (const char* xyz :
       {"1e200 0 0", "1e-200 0 0", "5e-324 0 0", "1.7976931348623157e308 0 0"}) {
    CAPTURE(xyz);
    const mr::Robot r = with_axis(xyz);
    CHECK(arma::abs(r.Slist - want.Slist).max() == 0);
    CHECK(arma::abs(r.Blist - want.Blist).max() == 0);
  }
  const arma::mat ref34 = with_axis("3 4 0").Slist;
  for (const char* xyz : {"3e300 4e300 0", "3e-320 4e-320 0"}) {
    CAPTURE(xyz);
    CHECK(arma::abs(with_axis(xyz).Slist - ref34).max() < 1e-15);
  }
  for (const char* xyz : {"0 0 0", "-0 0 -0"}) {
    CAPTURE(xyz);
    CHECK_THROWS_AS(with_axis(xyz), mr::invalid_value);
    CHECK_THROWS_WITH(with_axis(xyz), Catch::Contains("the joint axis is zero"));
  }
}
