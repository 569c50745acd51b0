// Both backends' robot JSON in one program (built by cmake/mr_backend_checks.cmake as
// mr_robot_json_both): the C++ library (mr::RobotFromURDF, mr::RobotToJSON,
// mr::RobotFromJSON) next to the Rust crate through its C ABI (mr_robot_from_urdf_opts,
// mr_robot_to_json, mr_robot_from_json). For every robot of fixtures/robots/urdf (and some
// with locked side branches): the C++ library's RobotToJSON of the crate's robot (read
// back exactly: the JSON round-trips every double) equals the crate's JSON byte for byte,
// and the crate's to_json of the C++ importer's robot equals the C++ JSON byte for byte (the
// two importers' doubles may differ in the last digits: their arithmetic differs, so that
// is compared to 1e-9); a refusal is the same message in both; and a set of bad documents
// is refused by both with the same message (documents that are not JSON at all: the same
// prefix).
#include <modern_robotics.h>
#include <modern_robotics/robot.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#if MR_BACKEND_RUST
#error "this test links the C++ library and the C ABI side by side"
#endif

namespace {

int checks = 0;
int failures = 0;

void expect(bool ok, const std::string& what) {
  ++checks;
  if (!ok) {
    ++failures;
    std::printf("FAIL: %s\n", what.c_str());
  }
}

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The crate's JSON of a URDF document (with locked joints), or its error message.
std::pair<bool, std::string> rust_json(const std::string& urdf, const char* tip,
                                       const std::map<std::string, double>& lock) {
  mr_urdf_options o;
  mr_urdf_options_default(&o);
  o.tip = tip;
  std::vector<const char*> names;
  std::vector<double> values;
  for (const auto& [k, v] : lock) {
    names.push_back(k.c_str());
    values.push_back(v);
  }
  o.lock_len = names.size();
  o.lock_names = names.data();
  o.lock_values = values.data();
  mr_robot* r = nullptr;
  if (mr_robot_from_urdf_opts(urdf.c_str(), &o, &r) != MR_STATUS_OK) return {false, mr_last_error()};
  std::size_t len = 0;
  mr_robot_to_json(r, nullptr, 0, &len);
  std::string s(len + 1, '\0');
  const mr_status st = mr_robot_to_json(r, &s[0], s.size(), &len);
  mr_robot_free(r);
  if (st != MR_STATUS_OK) return {false, mr_last_error()};
  s.resize(len);
  return {true, s};
}

/// The crate's JSON of the robot it reads from `json` ("" if it refuses it).
std::string rust_rewrite(const std::string& json) {
  mr_robot* r = nullptr;
  if (mr_robot_from_json(json.c_str(), &r) != MR_STATUS_OK) return "";
  std::size_t len = 0;
  mr_robot_to_json(r, nullptr, 0, &len);
  std::string s(len + 1, '\0');
  mr_robot_to_json(r, &s[0], s.size(), &len);
  mr_robot_free(r);
  s.resize(len);
  return s;
}

bool close(const arma::mat& a, const arma::mat& b) {
  if (a.n_rows != b.n_rows || a.n_cols != b.n_cols) return false;
  for (arma::uword k = 0; k < a.n_elem; ++k)
    if (!(a(k) == b(k) || std::fabs(a(k) - b(k)) <= 1e-9 * std::max(1.0, std::fabs(b(k)))))
      return false;
  return true;
}

void expect_same_text(const std::string& label, const std::string& rust, const std::string& cpp) {
  if (rust != cpp) {
    std::size_t k = 0;
    while (k < rust.size() && k < cpp.size() && rust[k] == cpp[k]) ++k;
    const std::size_t from = k > 60 ? k - 60 : 0;
    expect(false, label + ": JSON differs at byte " + std::to_string(k) + ":\n  rust ..." +
                      rust.substr(from, 120) + "\n  cpp  ..." + cpp.substr(from, 120));
  } else {
    expect(true, "");
  }
}

/// The crate's verdict on a JSON document: "" when it reads it, else its message.
std::string rust_reads(const std::string& json) {
  mr_robot* r = nullptr;
  if (mr_robot_from_json(json.c_str(), &r) != MR_STATUS_OK) return mr_last_error();
  mr_robot_free(r);
  return "";
}

std::string cpp_reads(const std::string& json) {
  try {
    (void)mr::RobotFromJSON(json);
    return "";
  } catch (const mr::invalid_value& e) {
    return e.what();
  }
}

void same_json(const std::string& label, const std::string& urdf, const char* tip,
               const std::map<std::string, double>& lock) {
  const auto [ok, rust] = rust_json(urdf, tip, lock);
  std::string cpp;
  bool cpp_ok = true;
  try {
    mr::UrdfOptions o;
    if (tip != nullptr) o.tip = tip;
    o.lock = lock;
    cpp = mr::RobotToJSON(mr::RobotFromURDF(urdf, o));
  } catch (const std::exception& e) {
    cpp_ok = false;
    cpp = e.what();
  }
  expect(ok == cpp_ok, label + ": one backend refuses: rust \"" + rust + "\" cpp \"" + cpp + "\"");
  if (!ok || !cpp_ok) {
    expect(rust == cpp, label + ": messages differ: rust \"" + rust + "\" cpp \"" + cpp + "\"");
    return;
  }
  // The same robot (the crate's doubles), written by both: byte for byte.
  const mr::Robot crate_robot = mr::RobotFromJSON(rust);
  expect_same_text(label + " (the crate's robot)", rust, mr::RobotToJSON(crate_robot));
  // The C++ importer's robot, written by both: byte for byte.
  expect(rust_reads(cpp).empty(), label + ": the crate refuses the C++ JSON");
  expect_same_text(label + " (the C++ importer's robot)", rust_rewrite(cpp), cpp);
  // The two importers agree to rounding.
  const mr::Robot mine = mr::RobotFromJSON(cpp);
  bool agree = close(mine.M, crate_robot.M) && close(mine.Slist, crate_robot.Slist) &&
               close(mine.Blist, crate_robot.Blist) && mine.joints == crate_robot.joints &&
               mine.Mlist.size() == crate_robot.Mlist.size();
  for (std::size_t k = 0; agree && k < mine.Mlist.size(); ++k)
    agree = close(mine.Mlist[k], crate_robot.Mlist[k]);
  for (std::size_t k = 0; agree && k < mine.Glist.size(); ++k)
    agree = close(mine.Glist[k], crate_robot.Glist[k]);
  expect(agree, label + ": the importers disagree beyond 1e-9");
}

}  // namespace

int main() {
  const std::string dir = std::string(MR_SOURCE_DIR) + "/fixtures/robots/urdf/";
  const char* files[] = {"branched.urdf", "cad_inertia.urdf", "continuous.urdf", "fixed_mid.urdf",
                         "massless.urdf", "oblique.urdf",     "one_dof.urdf",    "panda.urdf",
                         "prismatic.urdf", "ur5_robot.urdf",  "xml_features.urdf"};
  for (const char* f : files) same_json(f, read(dir + f), nullptr, {});
  same_json("panda.urdf to the TCP", read(dir + "panda.urdf"), "panda_hand_tcp", {});
  same_json("ur5_robot.urdf to tool0", read(dir + "ur5_robot.urdf"), "tool0", {});
  // The Panda's fingers, and a branch of branched.urdf, locked away from 0.
  same_json("panda.urdf, fingers locked", read(dir + "panda.urdf"), "panda_hand",
            {{"panda_finger_joint1", 0.02}, {"panda_finger_joint2", 0.03}});
  same_json("panda.urdf, a finger locked outside its limits", read(dir + "panda.urdf"),
            "panda_hand", {{"panda_finger_joint1", 1.0}});
  same_json("panda.urdf, an unknown joint locked", read(dir + "panda.urdf"), "panda_hand",
            {{"nope", 0.0}});
  same_json("panda.urdf, a chain joint locked", read(dir + "panda.urdf"), "panda_hand",
            {{"panda_joint1", 0.1}});

  // Documents both must refuse with the same message.
  mr::UrdfOptions o;
  const std::string good = mr::RobotToJSON(mr::RobotFromURDF(read(dir + "oblique.urdf"), o));
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
  };
  const std::vector<std::string> bad = {
      "{}",
      "[]",
      "{\"zzz\": 1, \"aaa\": 2}",
      edit("\"n\": ", "\"n\": 1.5, \"x\": "),
      edit("\"name\": ", "\"extra\": 1, \"name\": "),
      edit("\"n\": ", "\"n\": -"),
      edit("\"n\": ", "\"n\": 9"),
      edit("\"revolute\"", "\"hinge\""),
      edit("\"lower\": [", "\"lower\": [1e9, "),
      edit("\"g\": [", "\"g\": [1, "),
      edit("\"M\": [\n    [", "\"M\": [\n    [2, "),
      edit("\"velocity\": [", "\"velocity\": [-1, "),
      edit("\"effort\": [", "\"effort\": [\"a\", "),
      edit("\"Glist\": [\n    [\n      [", "\"Glist\": [\n    [\n      [-5, "),
      edit("\"Blist\": [\n    [", "\"Blist\": [\n    [0.5, "),
      edit("\"Slist\": [\n    [", "\"Slist\": [\n    [3, "),
      edit("\"tip\": ", "\"tip\": 7, \"q\": "),
      edit("\"name\": \"", "\"name\": \"\xe2\x82"),
  };
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const std::string r = rust_reads(bad[k]), c = cpp_reads(bad[k]);
    expect(!r.empty() && r == c, "bad document " + std::to_string(k) + ": rust \"" + r +
                                     "\" cpp \"" + c + "\"");
  }
  // Not JSON: the parsers' descriptions may differ, the prefix does not.
  for (const char* text : {"", "{", "{\"a\" 1}", "[1, 2", "nul", "{\"a\": 1e999}",
                           "{\"a\": \"\\ud800\"}", "{\"a\": \"\\udc00\"}", "{\"a\": 01}",
                           "{\"a\": 1,}", "{\"a\": \"\t\"}"}) {
    const std::string r = rust_reads(text), c = cpp_reads(text);
    expect(r.rfind("RobotFromJSON: not JSON: ", 0) == 0 && c.rfind("RobotFromJSON: not JSON: ", 0) == 0,
           std::string("not JSON \"") + text + "\": rust \"" + r + "\" cpp \"" + c + "\"");
  }
  std::printf("mr_robot_json_both: %d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
