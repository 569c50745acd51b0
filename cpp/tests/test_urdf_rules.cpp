// mr::RobotFromURDF against the rules of docs/SPEC.md §8 for hostile and real-world input:
// the inertia option and where inertias are weighed (rule 5), finite robots (rule 5), the
// file limits (rule 11), one XML grammar (rule 8), linear load time (rule 11) and long
// values in messages (rule 8). The messages are the Rust importer's, word for word.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "modern_robotics/modern_robotics.hpp"

namespace {

const std::string kRulesDir = std::string(MR_SOURCE_DIR) + "/fixtures/robots/urdf/";

/// The message of the mr::invalid_value that RobotFromURDF(arg, options) throws ("" and a
/// failed check if it throws nothing or something else).
std::string error_of(const std::string& arg,
                     const mr::UrdfOptions& options = {"", "", mr::InertiaCheck::strict}) {
  try {
    (void)mr::RobotFromURDF(arg, options);
  } catch (const mr::invalid_value& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL("not mr::invalid_value: " << e.what());
  }
  FAIL("no exception");
  return "";
}

std::string inertial(const std::string& mass, const std::string& ixx, const std::string& iyy,
                     const std::string& izz) {
  return "<inertial><mass value=\"" + mass + "\"/><inertia ixx=\"" + ixx +
         "\" ixy=\"0\" ixz=\"0\" iyy=\"" + iyy + "\" iyz=\"0\" izz=\"" + izz +
         "\"/></inertial>";
}

const std::string kGood = inertial("1", "0.01", "0.01", "0.01");
// TIAGo's base_antenna_left_link: principal moments −3.53e-8, 3.50e-8, 9.09e-8.
const std::string kAntenna = inertial("0.001", "-3.53e-8", "3.50e-8", "9.09e-8");
std::string repeat_string(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

const std::string kLimit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";

/// base → (fixed) antenna, base → (revolute j) arm → (fixed) tool, with the given
/// inertials; the tip is "tool".
std::string antenna_robot(const std::string& antenna, const std::string& arm,
                          const std::string& tool) {
  return "<robot name=\"t\">\n"
         "  <link name=\"base\"/>\n"
         "  <link name=\"antenna\">" + antenna + "</link>\n"
         "  <link name=\"arm\">" + arm + "</link>\n"
         "  <link name=\"tool\">" + tool + "</link>\n"
         "  <joint name=\"antenna_joint\" type=\"fixed\"><parent link=\"base\"/>"
         "<child link=\"antenna\"/></joint>\n"
         "  <joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
         "<axis xyz=\"0 0 1\"/>" + kLimit + "</joint>\n"
         "  <joint name=\"tool_joint\" type=\"fixed\"><parent link=\"arm\"/>"
         "<child link=\"tool\"/></joint>\n"
         "</robot>\n";
}

const mr::UrdfOptions kStrict{"", "tool", mr::InertiaCheck::strict};
const mr::UrdfOptions kAsIs{"", "tool", mr::InertiaCheck::as_is};

}  // namespace

TEST_CASE("RobotFromURDF weighs inertias only on links that carry dynamics", "[urdf]") {
  // Before the first joint: never weighed, under either policy and the old overload.
  const std::string text = antenna_robot(kAntenna, kGood, "");
  CHECK(mr::RobotFromURDF(text, "", "tool").dof() == 1);
  CHECK(mr::RobotFromURDF(text, kStrict).dof() == 1);
  CHECK(mr::RobotFromURDF(text, kAsIs).dof() == 1);
  // A negative mass there is not weighed either.
  CHECK(mr::RobotFromURDF(antenna_robot(inertial("-1", "1", "1", "1"), kGood, ""), kStrict)
            .dof() == 1);
  // Not below the base at all (base "arm": the antenna is above it).
  CHECK(mr::RobotFromURDF(antenna_robot(kAntenna, kGood, kGood),
                          mr::UrdfOptions{"base", "tool", mr::InertiaCheck::strict})
            .dof() == 1);
  // The syntax is checked on every link.
  CHECK_THAT(error_of(antenna_robot(inertial("1", "nan", "1", "1"), kGood, ""), kStrict),
             Catch::Contains("<inertia> (line 3): attribute ixx=\"nan\" is not a finite number"));
  CHECK_THAT(error_of(antenna_robot("<inertial/>", kGood, ""), kAsIs),
             Catch::Contains("<link name=\"antenna\"> (line 3): <inertial> has no <mass>"));
}

TEST_CASE("RobotFromURDF: the inertia option strict / as_is on a chain body", "[urdf]") {
  for (const bool on_tool : {false, true}) {
    CAPTURE(on_tool);
    const std::string text =
        on_tool ? antenna_robot(kGood, kGood, kAntenna) : antenna_robot(kGood, kAntenna, "");
    const std::string link =
        on_tool ? "<link name=\"tool\"> (line 5)" : "<link name=\"arm\"> (line 4)";
    CHECK(error_of(text, kStrict) ==
          "RobotFromURDF: " + link +
              ": inertia is not positive semi-definite (principal moments -3.53e-8, 3.5e-8, "
              "9.09e-8)");
      const mr::Robot r = mr::RobotFromURDF(text, kAsIs);
    REQUIRE(r.dof() == 1);
    if (on_tool) {  // lumped with the arm's 1 kg, diag(0.01, 0.01, 0.01), at one point
      CHECK(r.Glist.at(0)(3, 3) == Approx(1.001));
      CHECK(r.Glist.at(0)(0, 0) == Approx(0.01 - 3.53e-8).epsilon(1e-12));
    } else {  // as written
      CHECK(r.Glist.at(0)(3, 3) == 0.001);
      CHECK(r.Glist.at(0)(0, 0) == -3.53e-8);
      CHECK(r.Glist.at(0)(1, 1) == 3.50e-8);
      CHECK(r.Glist.at(0)(2, 2) == 9.09e-8);
    }
  }
  // Scale-safe: an inertia near the largest double is judged (and kept) as it is.
  const std::string big = inertial("1", "1.7e308", "1.7e308", "1.7e308");
  const mr::Robot heavy = mr::RobotFromURDF(antenna_robot(kGood, big, ""), kStrict);
  CHECK(heavy.Glist.at(0)(0, 0) == 1.7e308);
  CHECK(heavy.Glist.at(0)(2, 2) == 1.7e308);
  CHECK(error_of(antenna_robot(kGood, inertial("1", "1.7e308", "1.7e308", "-1.7e308"), ""),
                 kStrict) ==
        "RobotFromURDF: <link name=\"arm\"> (line 4): inertia is not positive semi-definite "
        "(principal moments -1.7e308, 1.7e308, 1.7e308)");
  // The triangle inequality is strict-only too.
  const std::string tri = antenna_robot(kGood, inertial("1", "1", "1", "3"), "");
  CHECK_THAT(error_of(tri, kStrict),
             Catch::Contains("<link name=\"arm\"> (line 4): inertia breaks the triangle inequality"));
  CHECK(mr::RobotFromURDF(tri, kAsIs).dof() == 1);
  // A negative mass on a body is an error under both.
  for (const mr::UrdfOptions& o : {kStrict, kAsIs}) {
    CHECK(error_of(antenna_robot(kGood, kGood, inertial("-1", "1", "1", "1")), o) ==
          "RobotFromURDF: <link name=\"tool\"> (line 5): negative mass -1");
  }
  // The old overload is strict.
  CHECK_THROWS_WITH(mr::RobotFromURDF(antenna_robot(kGood, kAntenna, ""), "", "tool"),
                    Catch::Contains("not positive semi-definite"));
}

TEST_CASE("RobotFromURDF refuses a robot that is not finite", "[urdf]") {
  const std::string msg =
      "RobotFromURDF: the robot is not finite (an origin, a mass or an inertia too large to "
      "represent)";
  const std::string far = "<origin xyz=\"0 0 1.7e308\"/>";
  const std::string origins =
      "<robot name=\"t\"><link name=\"a\"/><link name=\"b\">" + kGood + "</link><link name=\"c\">" +
      kGood + "</link>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>" + far +
      kLimit + "</joint><joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/>"
      "<child link=\"c\"/>" + far + kLimit + "</joint></robot>";
  CHECK(error_of(origins) == msg);
  const std::string huge = inertial("1.7e308", "1", "1", "1");
  CHECK(error_of(antenna_robot(kGood, huge, huge), kStrict) == msg);
  CHECK(error_of(antenna_robot(kGood, huge, huge), kAsIs) == msg);
  // One of each is finite.
  CHECK(mr::RobotFromURDF(antenna_robot(kGood, huge, kGood), kStrict).dof() == 1);
}

namespace {

/// A fresh directory under the system's temporary directory, removed with its files at
/// the end of the scope.
struct TempDir {
  std::string path;
  std::vector<std::string> files;
  TempDir() {
    char tmpl[] = "/tmp/mr-urdf-test.XXXXXX";
    const char* p = mkdtemp(tmpl);
    REQUIRE(p != nullptr);
    path = p;
  }
  std::string file(const std::string& name) {
    files.push_back(path + "/" + name);
    return files.back();
  }
  ~TempDir() {
    for (const std::string& f : files) std::remove(f.c_str());
    rmdir(path.c_str());
  }
};

}  // namespace

TEST_CASE("RobotFromURDF reads regular files of at most 64 MiB, and never blocks", "[urdf]") {
  CHECK(error_of("/tmp") == "RobotFromURDF: /tmp is not a regular file");
  CHECK(error_of("/dev/zero") == "RobotFromURDF: /dev/zero is not a regular file");
  TempDir dir;
  const std::string fifo = dir.file("pipe.urdf");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const auto start = std::chrono::steady_clock::now();
  CHECK(error_of(fifo) == "RobotFromURDF: " + fifo + " is not a regular file");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));
  // A symbolic link is followed.
  const std::string link_to_dir = dir.file("dir.urdf");
  REQUIRE(symlink("/tmp", link_to_dir.c_str()) == 0);
  CHECK(error_of(link_to_dir) == "RobotFromURDF: " + link_to_dir + " is not a regular file");
  const std::string link_to_file = dir.file("one_dof.urdf");
  REQUIRE(symlink((kRulesDir + "one_dof.urdf").c_str(), link_to_file.c_str()) == 0);
  CHECK(mr::RobotFromURDF(link_to_file).dof() == 1);
  // Sparse files: 8 GiB, one byte over the limit, and exactly the limit (read: all NULs).
  const auto sparse = [&](const std::string& name, long long size) {
    const std::string p = dir.file(name);
    const int fd = open(p.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0600);
    REQUIRE(fd >= 0);
    REQUIRE(ftruncate(fd, static_cast<off_t>(size)) == 0);
    close(fd);
    return p;
  };
  const std::string big = sparse("big.urdf", 8LL << 30);
  CHECK(error_of(big) == "RobotFromURDF: " + big +
                             " is 8589934592 bytes, more than the limit of 67108864 (64 MiB)");
  const std::string over = sparse("over.urdf", 67108865);
  CHECK(error_of(over) == "RobotFromURDF: " + over +
                              " is 67108865 bytes, more than the limit of 67108864 (64 MiB)");
  const std::string at = sparse("at.urdf", 67108864);
  CHECK_THAT(error_of(at), Catch::StartsWith("RobotFromURDF: not XML (line 1): "));
  // A file is UTF-8 text, checked before it is parsed (Rust's description of the error).
  const auto write = [&](const std::string& name, const std::string& bytes) {
    const std::string p = dir.file(name);
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  };
  const std::string latin = write("latin.urdf", "<robot name=\"\xC3(\"/>");
  CHECK(error_of(latin) == "RobotFromURDF: " + latin +
                               " is not UTF-8 text (invalid utf-8 sequence of 1 bytes from "
                               "index 13)");
  const std::string cut3 = write("cut3.urdf", "<robot name=\"\xE2\x82(\"/>");
  CHECK(error_of(cut3) == "RobotFromURDF: " + cut3 +
                              " is not UTF-8 text (invalid utf-8 sequence of 2 bytes from "
                              "index 13)");
  const std::string end = write("end.urdf", "<robot name=\"\xF0\x9F\x98");
  CHECK(error_of(end) == "RobotFromURDF: " + end +
                             " is not UTF-8 text (incomplete utf-8 byte sequence from index 13)");
  const std::string sur = write("surrogate.urdf", "<robot name=\"\xED\xA0\x80\"/>");
  CHECK(error_of(sur) == "RobotFromURDF: " + sur +
                             " is not UTF-8 text (invalid utf-8 sequence of 1 bytes from "
                               "index 13)");
  // A path with a NUL byte in it (Rust's words).
  CHECK(error_of(std::string("one_dof") + '\0' + ".urdf") ==
        "RobotFromURDF: file name contained an unexpected NUL byte");
  // A file that does not exist: the operating system's error, as the Rust importer says it.
  const std::string missing = dir.path + "/no_such.urdf";
  CHECK(error_of(missing) ==
        "RobotFromURDF: cannot read " + missing + ": No such file or directory (os error 2)");
}

namespace {

/// A valid two-link robot whose <robot> start tag and body can be spliced into.
std::string small_robot(const std::string& robot_attrs, const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\"" + robot_attrs + ">\n" + body +
         "<link name=\"a\"/>\n<link name=\"b\">" + kGood +
         "</link>\n<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
         "<child link=\"b\"/>" + kLimit + "</joint>\n</robot>\n";
}

}  // namespace

TEST_CASE("RobotFromURDF accepts exactly the well-formed XML of XML 1.0 + Namespaces",
          "[urdf]") {
  const std::string ok = small_robot("", "");
  REQUIRE(mr::RobotFromURDF(ok).dof() == 1);
  struct Bad {
    const char* what;
    std::string text;
    int line;
  };
  const std::string nul(1, '\0');
  const std::vector<Bad> bad = {
      {"unknown entity", small_robot("", "<link name=\"&x;\"/>\n"), 3},
      {"raw < in an attribute", small_robot(" extra=\"a<b\"", ""), 2},
      {"raw & in an attribute", small_robot(" extra=\"a&b\"", ""), 2},
      {"two roots", ok + "<robot name=\"s\"/>\n", 7},
      {"NUL inside", small_robot(" extra=\"a" + nul + "b\"", ""), 2},
      {"text after a NUL", ok + nul + "junk", 7},
      // A NUL before the first '<' does not hide it: the string is a document, not a path.
      {"NUL first", nul + ok, 1},
      {"U+FFFE", small_robot(" extra=\"\xEF\xBF\xBE\"", ""), 2},
      {"&#1;", small_robot(" extra=\"&#1;\"", ""), 2},
      {"control character U+0001", small_robot(" extra=\"\x01\"", ""), 2},
      {"lone continuation byte", small_robot(" extra=\"\x80\"", ""), 2},
      {"truncated 2-byte sequence", small_robot(" extra=\"\xC3\"", ""), 2},
      {"overlong C0 80", small_robot(" extra=\"\xC0\x80\"", ""), 2},
      {"surrogate ED A0 80", small_robot(" extra=\"\xED\xA0\x80\"", ""), 2},
      {"<!doctype robot>", "<!doctype robot>\n" + ok, 1},
      {"DOCTYPE", "<?xml version=\"1.0\"?>\n<!DOCTYPE robot>\n<robot name=\"r\"/>\n", 2},
      {"DOCTYPE inside an element", small_robot("", "<!DOCTYPE robot>\n"), 3},
      {"undeclared prefix", small_robot("", "<g:link name=\"x\"/>\n"), 3},
      {"undeclared attribute prefix", small_robot("", "<link g:name=\"x\"/>\n"), 3},
      {"]]> in text", small_robot("", "]]>\n"), 3},
      {"-- in a comment", small_robot("", "<!-- a -- b -->\n"), 3},
      {"duplicate attribute", small_robot(" name=\"s\"", ""), 2},
      {"mismatched tag", small_robot("", "<link name=\"x\"></joint>\n"), 3},
      {"XML declaration not first", "\n" + ok, 2},
  };
  for (const Bad& b : bad) {
    CAPTURE(b.what);
    const std::string msg = error_of(b.text);
    CHECK_THAT(msg, Catch::StartsWith("RobotFromURDF: not XML (line " + std::to_string(b.line) +
                                      "): "));
    CHECK(msg.find('\n') == std::string::npos);
  }
  CHECK(error_of("<!DOCTYPE robot>\n<robot name=\"r\"/>") ==
        "RobotFromURDF: not XML (line 1): a document type declaration (DTD) is not allowed");
  CHECK(error_of(small_robot("", "<link name=\"&x;\"/>\n")) ==
        "RobotFromURDF: not XML (line 3): undefined entity");
  // The billion laughs never expand (refused at the DTD).
  CHECK_THAT(error_of(kRulesDir + "malformed/entity_expansion.urdf"),
             Catch::Equals("RobotFromURDF: not XML (line 2): a document type declaration (DTD) "
                           "is not allowed"));
  // Accepted: processing instructions anywhere, comments, CDATA, character references,
  // elements in a namespace (not URDF elements: ignored).
  const mr::Robot want = mr::RobotFromURDF(ok);
  const std::vector<std::string> good = {
      small_robot("", "<?pi <x> ?>\n"),
      "<?xml version=\"1.0\"?>\n<!-- c -->\n<?pi one?>\n<robot name=\"r\"><?pi two?>" +
          ok.substr(ok.find("<link")) + "<?pi three?>\n<!-- d -->\n",
      small_robot("", "<!-- <link name=\"x\"/> -->\n<x><![CDATA[<link name=\"y\"/> & ]]></x>\n"),
      small_robot(" xmlns:g=\"urn:x\"", "<g:link name=\"a\"/>\n<g:joint name=\"j\"/>\n"),
      small_robot("", "<link xmlns=\"urn:x\" name=\"a\"/>\n<q:robot xmlns:q=\"urn:q\"/>\n"),
      small_robot("", "<x xmlns:g=\"urn:x\"><g:link name=\"a\"/></x>\n"),
      small_robot(" xmlns=\"\"", ""),
      small_robot(" extra=\"&lt;&amp;&#x41;&#66;&#x1F600;\"", ""),
      "\xEF\xBB\xBF" + ok,  // a UTF-8 byte order mark
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>" + ok.substr(ok.find('\n')),
  };
  for (const std::string& g : good) {
    CAPTURE(g);
    const mr::Robot r = mr::RobotFromURDF(g);
    CHECK(r.name == "r");
    CHECK(r.joints == want.joints);
    CHECK(arma::abs(r.Glist.at(0) - want.Glist.at(0)).max() == 0);
  }
  // A namespaced element is not the root <robot>; it is named with its prefix, or for a
  // default namespace with the URI.
  CHECK(error_of("<r:robot xmlns:r=\"urn:r\"><link name=\"a\"/></r:robot>") ==
        "RobotFromURDF: the document's root element is <r:robot> (line 1), not <robot>");
  CHECK(error_of("<robot xmlns=\"urn:r\" name=\"x\"><link name=\"a\"/></robot>") ==
        "RobotFromURDF: the document's root element is <{urn:r}robot name=\"x\"> (line 1), "
        "not <robot>");
  CHECK(error_of(small_robot(" xmlns:g=\"urn:x\"",
                             "<joint name=\"k\" type=\"fixed\"><parent link=\"b\"/><child "
                             "link=\"a\"/><g:origin/><origin/><origin/></joint>\n")) ==
        "RobotFromURDF: <joint name=\"k\"> (line 3): more than one <origin> (<origin> (line 3))");
  // A namespaced <link> is no link: the joint names an unknown one.
  CHECK_THAT(error_of(small_robot(" xmlns:g=\"urn:x\"", "<g:link name=\"c\"/>\n<joint name=\"k\" "
                                  "type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint>\n")),
             Catch::Contains("unknown link \"c\" in <child>"));
}

TEST_CASE("RobotFromURDF: the attribute values are XML's (normalised), numbers padded only "
          "with XML white space", "[urdf]") {
  const std::string base = small_robot("", "");
  const auto mass = [&](const std::string& v) {
    std::string t = base;
    const std::size_t at = t.find("<mass value=\"1\"/>");
    REQUIRE(at != std::string::npos);
    return t.replace(at, 17, "<mass value=\"" + v + "\"/>");
  };
  for (const char* v : {" 2", "2\t", "\n2\r\n", "&#9;2&#10;", "&#13;2 ", "2.", "+2", "2e0",
                        "2.e0", "+.2e1", "20000e-4"}) {
    CAPTURE(v);
    CHECK(mr::RobotFromURDF(mass(v)).Glist.at(0)(3, 3) == 2);
  }
  // Below the smallest subnormal is 0 (as Rust reads it); beyond the largest double is not
  // a finite number.
  CHECK(mr::RobotFromURDF(mass("1e-400")).Glist.at(0)(3, 3) == 0);
  CHECK(mr::RobotFromURDF(mass("5e-324")).Glist.at(0)(3, 3) == 5e-324);
  for (const char* v : {"\xC2\xA0" "2", "2\xC2\xA0", "\xE2\x80\x87" "2", "2\xE2\x80\x87",
                        "0x2", "inf", "nan", "2 2", "", "two", "1e400", "-infinity", "+-2",
                        ".", "2e", "0x1p3", "nan(1)", "1,5"}) {
    CAPTURE(v);
    CHECK(error_of(mass(v)) == "RobotFromURDF: <mass> (line 4): attribute value=\"" +
                                   std::string(v) + "\" is not a finite number");
  }
  // A literal tab or line break in a value is a space (attribute-value normalisation).
  const auto named = [&](const std::string& name) {
    std::string t = base;
    return t.replace(t.find("name=\"r\""), 8, "name=\"" + name + "\"");
  };
  const mr::Robot r = mr::RobotFromURDF(named("a\tb\r\nc"));
  CHECK(r.name == "a b c");
  const mr::Robot r2 = mr::RobotFromURDF(named("a&#9;b"));
  CHECK(r2.name == "a\tb");
  CHECK(error_of(mass("1\n2")) ==
        "RobotFromURDF: <mass> (line 4): attribute value=\"1 2\" is not a finite number");
  std::string xyz = base;
  xyz.replace(xyz.find("<child link=\"b\"/>"), 17,
              "<child link=\"b\"/><origin xyz=\"1\t2\n3\" rpy=\"0&#9;0&#10;0\"/>");
  CHECK(arma::abs(mr::RobotFromURDF(xyz).M.col(3) - arma::vec{1, 2, 3, 1}).max() == 0);
  // An encoding declaration other than UTF-8: the bytes are read as UTF-8 all the same.
  const std::string latin = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>" +
                            base.substr(base.find('\n'));
  CHECK(mr::RobotFromURDF(latin).dof() == 1);
}

namespace {

/// A serial chain of n revolute joints l0 → l1 → … → ln, 0.1 m apart, each link 1 kg.
std::string serial_chain(std::size_t n) {
  std::string s = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  s.reserve(350 * n);
  for (std::size_t i = 1; i <= n; ++i)
    s += "<link name=\"l" + std::to_string(i) + "\">" + kGood + "</link>\n";
  for (std::size_t i = 1; i <= n; ++i)
    s += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" +
         std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
         "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/>" + kLimit + "</joint>\n";
  return s + "</robot>\n";
}

}  // namespace

TEST_CASE("RobotFromURDF loads a 40 000-joint chain (linear in the document)", "[urdf]") {
  const std::size_t n = 40000;
  const mr::Robot r = mr::RobotFromURDF(serial_chain(n));
  REQUIRE(r.dof() == n);
  CHECK(r.joints.front() == "j1");
  CHECK(r.joints.back() == "j40000");
  CHECK(r.tip == "l40000");
  CHECK(r.M(2, 3) == Approx(0.1 * n));
  CHECK(r.Mlist.size() == n + 1);
  CHECK(r.Glist.at(n - 1)(3, 3) == 1);
  // The cycle check visits each link once: a cycle through all 40 000 links below l0 (l1's
  // parent is l40000) is found, and named as before.
  std::string cycle = serial_chain(n);
  const std::string from = "<parent link=\"l0\"/><child link=\"l1\"/>";
  cycle.replace(cycle.find(from), from.size(), "<parent link=\"l40000\"/><child link=\"l1\"/>");
  // The walk up from l1 (the first link on the cycle) meets l1 again after 40 000 links.
  CHECK(error_of(cycle) == "RobotFromURDF: the joints form a cycle through link \"l1\" "
                           "(<link name=\"l1\"> (line 3))");
}

TEST_CASE("RobotFromURDF names the link of a cycle the Rust importer names", "[urdf]") {
  // The first walk up (links in document order) that meets a link twice names that link.
  CHECK(error_of(kRulesDir + "malformed/cycle.urdf") ==
        "RobotFromURDF: the joints form a cycle through link \"b\" (<link name=\"b\"> (line 4))");
  // t0 and t1 hang below the cycle c1 → c2 → c3 → c4 → c1; the walk up from t1 enters it
  // at c1 and meets c1 again.
  std::string text = "<robot name=\"x\">\n";
  for (const char* l : {"a", "t1", "t0", "c1", "c2", "c3", "c4"})
    text += "<link name=\"" + std::string(l) + "\"/>\n";
  const char* pairs[][2] = {{"c1", "t1"}, {"t1", "t0"}, {"c1", "c2"},
                            {"c2", "c3"}, {"c3", "c4"}, {"c4", "c1"}};
  int k = 0;
  for (const auto& p : pairs)
    text += "<joint name=\"k" + std::to_string(k++) + "\" type=\"fixed\"><parent link=\"" +
            p[0] + "\"/><child link=\"" + p[1] + "\"/></joint>\n";
  text += "</robot>\n";
  CHECK(error_of(text) ==
        "RobotFromURDF: the joints form a cycle through link \"c1\" (<link name=\"c1\"> (line 5))");
}

TEST_CASE("RobotFromURDF quotes a long value of the document as its first 64 characters",
          "[urdf]") {
  const std::string ok = small_robot("", "");
  const auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = ok;
    const std::size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  // A 50 MB value: a one-line message of a few hundred bytes.
  {
    const std::string huge(50u << 20, 'n');
    const std::string want = "\"" + huge.substr(0, 64) + "...\"";
    for (const std::string& doc :
         {edit("<child link=\"b\"/>", "<child link=\"" + huge + "\"/>"),
          edit("<link name=\"a\"/>", "<link name=\"" + huge + "\"/><link name=\"" + huge + "\"/>"),
          small_robot("", "<gazebo " + huge + "=\"1\" " + huge + "=\"2\"/>\n")}) {
      const std::string msg = error_of(doc);
      // (Checked without printing the message: a failure would print 50 MB.)
      CHECK(msg.size() < 400);
      CHECK(msg.find('\n') == std::string::npos);
      CHECK((msg.find("not XML") != std::string::npos || msg.find(want) != std::string::npos));
    }
  }
  const std::string longer(1u << 20, 'n');
  const std::string cut = longer.substr(0, 64) + "...";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {edit("upper=\"1\"", "upper=\"" + longer + "\""),
       "<limit> (line 5): attribute upper=\"" + cut + "\" is not a finite number"},
      {edit("type=\"revolute\"", "type=\"" + longer + "\""),
       "<joint name=\"j\"> (line 5): unknown joint type \"" + cut + "\""},
      {"<" + longer + "/>", "the document's root element is <" + cut + "> (line 1), not <robot>"},
      {edit("<link name=\"a\"/>", "<link name=\"" + longer + "\"/><link name=\"" + longer + "\"/>"),
       "<link name=\"" + cut + "\"> (line 3): a second link named \"" + cut + "\""},
      {edit("<child link=\"b\"/>", "<origin xyz=\"1 2 " + longer + "\"/><child link=\"b\"/>"),
       "<origin> (line 5): attribute xyz=\"1 2 " + longer.substr(0, 60) + "...\": \"" + cut +
           "\" is not a finite number"},
      {"<robot name=\"r\">\n" + repeat_string("<x>", 63) + "<" + longer + ">",
       "<" + cut + "> (line 2): the elements nest 65 deep, more than the limit of 64"},
  };
  for (const auto& c : cases) {
    const std::string msg = error_of(c.first);
    CHECK(msg == "RobotFromURDF: " + c.second);
  }
  // The caller's names too.
  CHECK(error_of(ok, mr::UrdfOptions{longer, "", mr::InertiaCheck::strict}) ==
        "RobotFromURDF: base link \"" + cut + "\" not found");
  // 64 characters are quoted whole; characters, not bytes: a 2-byte é is never cut.
  const std::string m64(64, 'm');
  CHECK(error_of(edit("<child link=\"b\"/>", "<child link=\"" + m64 + "\"/>")) ==
        "RobotFromURDF: <child> (line 5): unknown link \"" + m64 +
            "\" in <child> of <joint name=\"j\"> (line 5)");
  std::string e70, e64;
  for (int k = 0; k < 70; ++k) e70 += "\xC3\xA9";
  for (int k = 0; k < 64; ++k) e64 += "\xC3\xA9";
  CHECK(error_of(edit("<child link=\"b\"/>", "<child link=\"" + e70 + "\"/>")) ==
        "RobotFromURDF: <child> (line 5): unknown link \"" + e64 +
            "...\" in <child> of <joint name=\"j\"> (line 5)");
}

TEST_CASE("RobotFromURDF names the first eight of many leaves and counts the rest", "[urdf]") {
  std::string doc = "<robot name=\"r\"><link name=\"base\"/>";
  for (int i = 0; i < 20; ++i) {
    const std::string l = "l" + std::to_string(i);
    doc += "<link name=\"" + l + "\"/><joint name=\"j" + std::to_string(i) +
           "\" type=\"fixed\"><parent link=\"base\"/><child link=\"" + l + "\"/></joint>";
  }
  doc += "</robot>";
  const std::string e = error_of(doc);
  const std::string tail =
      "has 20 leaves (\"l0\", \"l1\", \"l2\", \"l3\", \"l4\", \"l5\", \"l6\", \"l7\" and 12 more): "
      "give the tip link";
  REQUIRE(e.size() >= tail.size());
  CHECK(e.substr(e.size() - tail.size()) == tail);
}

TEST_CASE("RobotFromURDF: the XML declaration as expat reads it, as the Rust importer",
          "[urdf]") {
  const std::string body =
      "\n<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"fixed\">"
      "<parent link=\"a\"/><child link=\"b\"/></joint></robot>";
  for (const char* ok : {"<?xml version=\"1.0\"?>", "<?xml version='1.0' encoding='UTF-8'?>",
                         "<?xml version=\"1.0\" encoding=\"utf-8\" standalone=\"yes\" ?>",
                         "<?xml version = \"1.0\" standalone='no'?>", "<?xml version=\"2.0\"?>"}) {
    INFO(ok);
    CHECK_NOTHROW(mr::RobotFromURDF(ok + body));
  }
  for (const char* bad :
       {"<?xml version=\",.0\"?>", "<?xml version=\"1:0\"?>", "<?xml?>", "<?xml encoding=\"UTF-8\"?>",
        "<?xml version=\"1.0\" standalone=\"maybe\"?>",
        "<?xml version=\"1.0\" standalone=\"yes\" encoding=\"UTF-8\"?>",
        "<?xml version=\"1.0\" encoding=\"-x\"?>", "<?xml version=\"1.0\"encoding=\"UTF-8\"?>",
        "<?xml version=\"1.0\" foo=\"x\"?>", "<?xml version=\"1.0'?>"}) {
    INFO(bad);
    CHECK(error_of(bad + body) ==
          "RobotFromURDF: not XML (line 1): XML declaration not well-formed");
  }
}
