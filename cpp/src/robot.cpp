// Robots from URDF (docs/SPEC.md §8): the depth check, expat's check (urdf_xml.cpp),
// tinyxml2 → link tree → the chain from base to tip in Modern Robotics form. Three passes,
// and nothing is returned until all succeed: read every
// <link> and <joint> of <robot> checking each attribute; build the tree (one parent per
// link, no cycle), pick base and tip, find the path; place every link below the base at
// the home configuration, assign each link to the chain body it moves with, and sum the
// inertias of each body about its centre of mass.
#include "modern_robotics/robot.hpp"
#include "modern_robotics/rigid_body.hpp"
#include "modern_robotics/detail/robot_json_check.hpp"
#include "detail/format.hpp"
#include "detail/spatial.hpp"
#include "urdf_xml.hpp"

#include <fcntl.h>
#include <locale.h>
#include <sys/stat.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>
#include <map>
#include <cerrno>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace mr {
namespace {

using detail::utf8_error;

using detail::fmt_e;
using detail::fmt_g;

using tinyxml2::XMLElement;

[[noreturn]] void fail(const std::string& what) {
  throw invalid_value("RobotFromURDF: " + what);
}

/// The "C" locale, for reading and printing numbers whatever the program's locale is.
locale_t c_locale() {
  static const locale_t c = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  return c;
}

/// The longest value of the document a message quotes whole (docs/SPEC.md §8 rule 8).
constexpr std::size_t kQuoteMaxChars = 64;

/// A value of the document (a name, an attribute value, an element name) as a message
/// quotes it: whole up to kQuoteMaxChars characters, else its first 64 characters
/// followed by `...`, so that a 50 MB attribute still gives a one-line message.
/// Characters are UTF-8 ones: a multibyte character is never cut. Every message that
/// quotes the document goes through here; it reads at most the first 65 characters.
std::string quote(const char* s, std::size_t size) {
  std::size_t chars = 0;
  for (std::size_t k = 0; k < size; ++k) {
    // A character starts at every byte that is not a continuation byte (10xxxxxx).
    if ((static_cast<unsigned char>(s[k]) & 0xC0) != 0x80 && chars++ == kQuoteMaxChars)
      return std::string(s, k) + "...";
  }
  return std::string(s, size);
}

std::string quote(const std::string& s) { return quote(s.data(), s.size()); }
std::string quote(const char* s) { return quote(s, std::strlen(s)); }

/// Marks an element with a namespace prefix (tinyxml2's user data): not a URDF element.
/// An element in a default namespace points at its namespace's URI instead.
char kInNamespace = 0;

/// `<tag name="…"> (line L)`, the way every message names an element. An element in a
/// namespace is named with its prefix (`<g:link>`), or for a default namespace with the
/// URI (`<{urn:x}robot>`), as the Rust importer names it: it is not the URDF element of
/// that name.
std::string describe(const XMLElement* e) {
  const void* ns = e->GetUserData();
  std::string tag = e->Name();
  if (ns != nullptr && ns != &kInNamespace)
    tag = "{" + *static_cast<const std::string*>(ns) + "}" + tag;
  const char* name = e->Attribute("name");
  std::string s = "<" + quote(tag);
  if (name != nullptr) s += " name=\"" + quote(name) + "\"";
  return s + "> (line " + std::to_string(e->GetLineNum()) + ")";
}


/// XML's white space (space, tab, CR, LF): the only padding a number may have.
bool xml_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/// A finite number in Rust's `f64` syntax (an optional sign, digits with an optional
/// point and exponent; no hex, no NaN, no infinity; a value below the smallest subnormal
/// is ±0, as Rust reads it): the whole word must parse, in every locale.
bool parse_number(const std::string& word, double& out) {
  if (word.empty() || word.find_first_of("xXpP") != std::string::npos ||
      !(std::isdigit(static_cast<unsigned char>(word[0])) != 0 || word[0] == '+' ||
        word[0] == '-' || word[0] == '.'))
    return false;
  const locale_t c = c_locale();
  if (c == static_cast<locale_t>(nullptr)) throw std::bad_alloc();
  char* end = nullptr;
  const double v = strtod_l(word.c_str(), &end, c);
  if (end != word.c_str() + word.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && xml_space(s[b])) ++b;
  while (e > b && xml_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

double number_attr(const XMLElement* e, const char* attr, const char* text) {
  double v = 0;
  if (!parse_number(trim(text), v))
    fail(describe(e) + ": attribute " + attr + "=\"" + quote(text) + "\" is not a finite number");
  return v;
}

double req_number(const XMLElement* e, const char* attr) {
  const char* t = e->Attribute(attr);
  if (t == nullptr) fail(describe(e) + ": attribute " + attr + " missing");
  return number_attr(e, attr, t);
}

bool opt_number(const XMLElement* e, const char* attr, double& out) {
  const char* t = e->Attribute(attr);
  if (t == nullptr) return false;
  out = number_attr(e, attr, t);
  return true;
}

/// A URDF element (in no namespace) called `tag`.
bool is_urdf(const XMLElement* e, const char* tag) {
  return e->GetUserData() == nullptr && std::strcmp(e->Name(), tag) == 0;
}

/// The next URDF element `tag` from `e` on (itself included), or null.
const XMLElement* urdf_from(const XMLElement* e, const char* tag) {
  while (e != nullptr && !is_urdf(e, tag)) e = e->NextSiblingElement();
  return e;
}

/// The first URDF child `tag` of `e`, or null.
const XMLElement* first_child(const XMLElement* e, const char* tag) {
  return urdf_from(e->FirstChildElement(), tag);
}

/// The next URDF sibling `tag` of `e`, or null.
const XMLElement* next_sibling(const XMLElement* e, const char* tag) {
  return urdf_from(e->NextSiblingElement(), tag);
}

/// The one child `tag` of `e` (an error if there are several), or null.
const XMLElement* child(const XMLElement* e, const char* tag) {
  const XMLElement* first = first_child(e, tag);
  if (first != nullptr) {
    const XMLElement* second = next_sibling(first, tag);
    if (second != nullptr)
      fail(describe(e) + ": more than one <" + tag + "> (" + describe(second) + ")");
  }
  return first;
}

/// Three numbers separated by white space (`xyz`, `rpy`); `def` when absent.
arma::vec3 triple(const XMLElement* e, const char* attr, const arma::vec3& def) {
  const char* t = e->Attribute(attr);
  if (t == nullptr) return def;
  const std::string text = t;
  std::string word;
  arma::vec3 v(arma::fill::zeros);
  int count = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (xml_space(text[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !xml_space(text[j])) ++j;
    word.assign(text, i, j - i);
    i = j;
    double x = 0;
    if (count < 3) {
      if (!parse_number(word, x))
        fail(describe(e) + ": attribute " + attr + "=\"" + quote(t) + "\": \"" + quote(word) +
             "\" is not a finite number");
      v(count) = x;
    }
    ++count;
  }
  if (count != 3)
    fail(describe(e) + ": attribute " + attr + "=\"" + quote(t) + "\" must hold 3 numbers (has " +
         std::to_string(count) + ")");
  return v;
}

/// URDF's fixed-axis roll–pitch–yaw: R = Rz(yaw)·Ry(pitch)·Rx(roll).
arma::mat33 rpy_matrix(const arma::vec3& rpy) {
  const double sr = std::sin(rpy(0)), cr = std::cos(rpy(0));
  const double sp = std::sin(rpy(1)), cp = std::cos(rpy(1));
  const double sy = std::sin(rpy(2)), cy = std::cos(rpy(2));
  arma::mat33 r;
  r(0, 0) = cy * cp;
  r(0, 1) = cy * sp * sr - sy * cr;
  r(0, 2) = cy * sp * cr + sy * sr;
  r(1, 0) = sy * cp;
  r(1, 1) = sy * sp * sr + cy * cr;
  r(1, 2) = sy * sp * cr - cy * sr;
  r(2, 0) = -sp;
  r(2, 1) = cp * sr;
  r(2, 2) = cp * cr;
  return r;
}

arma::mat44 transform(const arma::mat33& r, const arma::vec3& p) {
  arma::mat44 t(arma::fill::eye);
  t.submat(0, 0, 2, 2) = r;
  t.submat(0, 3, 2, 3) = p;
  return t;
}

arma::mat44 inverse(const arma::mat44& t) {
  const arma::mat33 rt = t.submat(0, 0, 2, 2).t();
  const arma::vec3 p = t.submat(0, 3, 2, 3);
  return transform(rt, -rt * p);
}

/// `<origin xyz rpy>` of `e` as a transform (identity when absent).
arma::mat44 origin(const XMLElement* e) {
  const XMLElement* o = child(e, "origin");
  if (o == nullptr) return arma::mat44(arma::fill::eye);
  const arma::vec3 zero(arma::fill::zeros);
  const arma::vec3 xyz = triple(o, "xyz", zero);
  const arma::vec3 rpy = triple(o, "rpy", zero);
  return transform(rpy_matrix(rpy), xyz);
}

enum class Kind { Revolute, Continuous, Prismatic, Fixed, Floating, Planar };

bool movable(Kind k) { return k == Kind::Revolute || k == Kind::Continuous || k == Kind::Prismatic; }

struct Inertial {
  arma::mat44 origin;
  double mass = 0;
  arma::mat33 inertia;
};

struct Link {
  std::string name;
  const XMLElement* node = nullptr;  // described only when a message needs it
  bool has_inertial = false;
  Inertial inertial;
  int parent = -1;  // the joint whose child this link is
  std::vector<int> children;
};

struct Limit {
  double lower = 0, upper = 0;
  bool has_effort = false, has_velocity = false;
  double effort = 0, velocity = 0;
};

struct Joint {
  std::string name;
  const XMLElement* node = nullptr;
  Kind kind = Kind::Fixed;
  int parent = -1, child = -1;
  arma::mat44 origin;
  arma::vec3 axis;
  bool mimic = false;
  bool has_limit = false;
  Limit limit;
};

/// Principal moments ≥ 0 and λ₁ + λ₂ ≥ λ₃, up to 1e-9 of the largest entry.
void check_inertia(const std::string& what, const arma::mat33& i) {
  const double scale = arma::abs(i).max();
  if (scale == 0) return;
  // The test runs on the inertia divided by its largest entry (scale-safe, docs/SPEC.md §6
  // rule 3: entries near the largest double neither overflow nor give NaN); the moments
  // are reported at their own scale. The same steps as the Rust importer.
  arma::vec unit;
  if (!arma::eig_sym(unit, arma::mat(i / scale)))
    fail(what + ": inertia has no eigen-decomposition");
  unit = arma::sort(unit);
  const double tol = 1e-9;
  const arma::vec ev = unit * scale;
  if (unit(0) < -tol)
    fail(what + ": inertia is not positive semi-definite (principal moments " + fmt_e(ev(0)) +
         ", " + fmt_e(ev(1)) + ", " + fmt_e(ev(2)) + ")");
  if (unit(0) + unit(1) < unit(2) - tol)
    fail(what + ": inertia breaks the triangle inequality (principal moments " +
         fmt_e(ev(0)) + " + " + fmt_e(ev(1)) + " < " + fmt_e(ev(2)) + ")");
}

bool read_inertial(const XMLElement* link, Inertial& out) {
  const XMLElement* node = child(link, "inertial");
  if (node == nullptr) return false;
  out.origin = origin(node);
  const XMLElement* m = child(node, "mass");
  if (m == nullptr) fail(describe(link) + ": <inertial> has no <mass>");
  out.mass = req_number(m, "value");
  const XMLElement* in = child(node, "inertia");
  if (in == nullptr) fail(describe(link) + ": <inertial> has no <inertia>");
  const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
  double v[6];
  for (int k = 0; k < 6; ++k) v[k] = req_number(in, names[k]);
  out.inertia = {{v[0], v[1], v[2]}, {v[1], v[3], v[4]}, {v[2], v[4], v[5]}};
  return true;
}

/// The physics of a link that carries dynamics (docs/SPEC.md §8 rule 5): a mass ≥ 0 under
/// every policy, a physical inertia under `strict`.
void check_physics(const std::string& at, const Inertial& in, InertiaCheck policy) {
  if (in.mass < 0) fail(at + ": negative mass " + fmt_g(in.mass));
  if (policy == InertiaCheck::strict) check_inertia(at, in.inertia);
}

/// How many link names a message lists (a document of 10 000 roots is named by its first
/// few, and counted), as the Rust importer.
constexpr std::size_t kListedNames = 8;

/// "a", "b", "c": the first kListedNames names of `list`, then "and k more".
std::string quoted_list(const std::vector<Link>& links, const std::vector<int>& list) {
  std::string s;
  for (std::size_t k = 0; k < list.size() && k < kListedNames; ++k) {
    if (k > 0) s += ", ";
    s += "\"" + quote(links[list[k]].name) + "\"";
  }
  if (list.size() > kListedNames) s += " and " + std::to_string(list.size() - kListedNames) + " more";
  return s;
}

/// The motion of a joint at value q in its joint frame: e^{[S]q} of the joint's screw
/// (S = (a, 0) for a revolute joint about the unit axis a, (0, a) for a prismatic one), by the
/// library's one screw exponential (Eq. 3.88, detail/spatial.hpp).
arma::mat44 motion(Kind kind, const arma::vec3& axis, double q) {
  if (q == 0.0 || !movable(kind)) return arma::mat44(arma::fill::eye);
  const detail::V3 a{axis(0), axis(1), axis(2)}, zero{0.0, 0.0, 0.0};
  const detail::V6 s = kind == Kind::Prismatic ? detail::V6{zero, a} : detail::V6{a, zero};
  arma::mat44 t;
  detail::store44(detail::screw_exp(detail::screw_of(s), q), t.memptr());
  return t;
}

/// The deepest element nesting a URDF document may have (`<robot>` is depth 1), the Rust
/// importer's `URDF_MAX_DEPTH` (docs/SPEC.md §8 rule 8); below tinyxml2's own limit
/// (TINYXML2_MAX_ELEMENT_DEPTH, 100 in tinyxml2 9), so both importers accept and reject
/// the same documents with the same message.
constexpr std::size_t kMaxDepth = 64;

/// Rejects a document nested deeper than kMaxDepth in one pass over the bytes, before
/// expat or tinyxml2 (which recurses once per level) reads it: start tags (`<a …>` +1,
/// `<a …/>` 0, quoted attribute values skipped), end tags (−1); comments, CDATA sections
/// and processing instructions hold no elements. It also refuses a document type
/// declaration (`<!` anywhere else, in any spelling). Anything else a malformed document
/// holds is left to expat. The same scan as the Rust importer's check_depth.
void check_depth(const std::string& text) {
  const std::size_t n = text.size();
  const auto starts = [&](std::size_t at, const char* pat) {
    return text.compare(at, std::char_traits<char>::length(pat), pat) == 0;
  };
  // The index just past `pat` searched from `from`, or npos.
  const auto past = [&](std::size_t from, const char* pat) {
    const std::size_t e = from <= n ? text.find(pat, from) : std::string::npos;
    return e == std::string::npos ? e : e + std::char_traits<char>::length(pat);
  };
  // The line of the byte at `at`, counted only when a message needs it.
  const auto line_at = [&](std::size_t at) {
    return 1 + static_cast<std::size_t>(std::count(
                   text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  };
  std::size_t i = 0, depth = 0;
  for (;;) {
    const std::size_t start = text.find('<', i);
    if (start == std::string::npos) return;
    std::size_t end;
    if (starts(start, "<!--")) {
      end = past(start + 4, "-->");
    } else if (starts(start, "<![CDATA[")) {
      end = past(start + 9, "]]>");
    } else if (starts(start, "<?")) {
      end = past(start + 2, "?>");
    } else if (starts(start, "<!")) {
      // Outside comments, CDATA, processing instructions and attribute values (all skipped
      // whole), `<!` opens a document type declaration (or a declaration only a DTD may
      // hold): refused, never expanded, as the Rust importer refuses it here.
      fail("not XML (line " + std::to_string(line_at(start)) +
           "): a document type declaration (DTD) is not allowed");
    } else if (starts(start, "</")) {
      if (depth > 0) --depth;
      end = past(start + 2, ">");
    } else {
      // A start tag: up to the first '>' outside a quoted attribute value.
      char open_quote = 0;
      end = std::string::npos;
      for (std::size_t j = start + 1; j < n; ++j) {
        const char c = text[j];
        if (open_quote != 0) {
          if (c == open_quote) open_quote = 0;
        } else if (c == '"' || c == '\'') {
          open_quote = c;
        } else if (c == '>') {
          end = j + 1;
          break;
        }
      }
      const bool empty = end != std::string::npos && end >= 2 && text[end - 2] == '/';
      if (!empty && ++depth > kMaxDepth) {
        std::size_t k = start + 1;
        while (k < n && !xml_space(text[k]) && text[k] != '/' && text[k] != '>') ++k;
        fail("<" + quote(text.data() + start + 1, k - start - 1) + "> (line " +
             std::to_string(line_at(start)) +
             "): the elements nest " + std::to_string(depth) + " deep, more than the limit of " +
             std::to_string(kMaxDepth));
      }
    }
    if (end == std::string::npos) return;
    i = end;
  }
}

/// The tree of a document expat has checked (urdf_xml::check), built by tinyxml2 from the
/// same text: processing instructions blanked (tinyxml2 refuses them after the prolog;
/// every line break kept, so the line numbers stay), elements in a namespace marked, and
/// the attribute values XML normalises (a literal tab or line break is a space) set as
/// expat read them.
void read_tree(const std::string& text, tinyxml2::XMLDocument& doc, urdf_xml::Facts& facts) {
  facts = urdf_xml::check(text);
  tinyxml2::XMLError status;
  if (facts.instructions.empty()) {
    status = doc.Parse(text.data(), text.size());
  } else {
    std::string blanked = text;
    for (const auto& pi : facts.instructions)
      for (std::size_t k = pi.first; k < pi.first + pi.second; ++k)
        if (blanked[k] != '\n') blanked[k] = ' ';
    status = doc.Parse(blanked.data(), blanked.size());
  }
  if (status != tinyxml2::XML_SUCCESS) {
    const char* err = doc.ErrorStr();
    fail("not XML (line " + std::to_string(doc.ErrorLineNum()) +
         "): tinyxml2 cannot read what expat accepts: " + (err != nullptr ? err : "parse error"));
  }
  // Every element in document order (pre-order), numbered as expat numbered them.
  std::size_t element = 0, normalised = 0, uri = 0;
  for (XMLElement* e = doc.RootElement(); e != nullptr;) {
    if (element < facts.in_namespace.size() && facts.in_namespace[element] != 0)
      e->SetUserData(&kInNamespace);
    if (uri < facts.default_namespace.size() && facts.default_namespace[uri].first == element)
      e->SetUserData(&facts.default_namespace[uri++].second);
    if (normalised < facts.normalised.size() && facts.normalised[normalised].element == element) {
      for (const auto& a : facts.normalised[normalised].values)
        e->SetAttribute(a.first.c_str(), a.second.c_str());
      ++normalised;
    }
    ++element;
    if (XMLElement* c = e->FirstChildElement()) {
      e = c;
      continue;
    }
    while (e != nullptr && e->NextSiblingElement() == nullptr) {
      tinyxml2::XMLNode* up = e->Parent();
      e = up != nullptr ? up->ToElement() : nullptr;
    }
    if (e != nullptr) e = e->NextSiblingElement();
  }
  if (element != facts.in_namespace.size())
    fail("not XML (line 1): tinyxml2 reads " + std::to_string(element) + " elements, expat " +
         std::to_string(facts.in_namespace.size()));
}

Robot import(const std::string& text, const UrdfOptions& options) {
  const std::string& base_name = options.base;
  const std::string& tip_name = options.tip;
  check_depth(text);
  tinyxml2::XMLDocument doc;
  urdf_xml::Facts facts;  // holds what the tree's user data points at
  read_tree(text, doc, facts);
  const XMLElement* root = doc.RootElement();
  if (!is_urdf(root, "robot"))
    fail("the document's root element is " + describe(root) + ", not <robot>");
  Robot robot;
  robot.name = root->Attribute("name") != nullptr ? root->Attribute("name") : "";

  // Sized once (a count of the <link> and <joint> children): no rehash, no regrowth.
  std::size_t n_links = 0, n_joints = 0;
  for (const XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    n_links += is_urdf(e, "link") ? 1 : 0;
    n_joints += is_urdf(e, "joint") ? 1 : 0;
  }
  std::vector<Link> links;
  links.reserve(n_links);
  std::unordered_map<std::string, int> index;
  index.reserve(n_links);
  for (const XMLElement* e = first_child(root, "link"); e != nullptr;
       e = next_sibling(e, "link")) {
    Link l;
    l.node = e;
    const char* name = e->Attribute("name");
    if (name == nullptr) fail(describe(l.node) + ": attribute name missing");
    l.name = name;
    if (!index.emplace(l.name, static_cast<int>(links.size())).second)
      fail(describe(l.node) + ": a second link named \"" + quote(l.name) + "\"");
    l.has_inertial = read_inertial(e, l.inertial);
    links.push_back(std::move(l));
  }
  if (links.empty()) fail(describe(root) + ": no <link>");

  std::vector<Joint> joints;
  joints.reserve(n_joints);
  std::unordered_set<std::string> joint_names;
  joint_names.reserve(n_joints);
  for (const XMLElement* e = first_child(root, "joint"); e != nullptr;
       e = next_sibling(e, "joint")) {
    Joint j;
    j.node = e;
    const char* name = e->Attribute("name");
    if (name == nullptr) fail(describe(j.node) + ": attribute name missing");
    j.name = name;
    if (!joint_names.insert(j.name).second)
      fail(describe(j.node) + ": a second joint named \"" + quote(j.name) + "\"");
    const char* type = e->Attribute("type");
    if (type == nullptr) fail(describe(j.node) + ": attribute type missing");
    const std::string t = type;
    if (t == "revolute") j.kind = Kind::Revolute;
    else if (t == "continuous") j.kind = Kind::Continuous;
    else if (t == "prismatic") j.kind = Kind::Prismatic;
    else if (t == "fixed") j.kind = Kind::Fixed;
    else if (t == "floating") j.kind = Kind::Floating;
    else if (t == "planar") j.kind = Kind::Planar;
    else fail(describe(j.node) + ": unknown joint type \"" + quote(t) + "\"");
    auto end = [&](const char* tag) {
      const XMLElement* n = child(e, tag);
      if (n == nullptr) fail(describe(j.node) + ": no <" + tag + ">");
      const char* l = n->Attribute("link");
      if (l == nullptr) fail(describe(n) + ": attribute link missing");
      auto it = index.find(l);
      if (it == index.end())
        fail(describe(n) + ": unknown link \"" + quote(l) + "\" in <" + tag + "> of " +
             describe(j.node));
      return it->second;
    };
    j.parent = end("parent");
    j.child = end("child");
    j.origin = origin(e);
    j.axis = {1, 0, 0};
    if (movable(j.kind) || j.kind == Kind::Planar) {
      const XMLElement* a = child(e, "axis");
      if (a != nullptr) j.axis = triple(a, "xyz", j.axis);
      // Scale-safe (SPEC §6 rule 3, mr::Normalize): `1e200 0 0` and `5e-324 0 0` are
      // `1 0 0`; only an axis whose every component is exactly 0 has no direction (each
      // number is checked finite).
      if (!arma::any(j.axis != 0.0)) fail(describe(j.node) + ": the joint axis is zero");
      j.axis = Normalize(arma::vec(j.axis));
    }
    const XMLElement* l = child(e, "limit");
    const bool needs = j.kind == Kind::Revolute || j.kind == Kind::Prismatic;
    if (l != nullptr) {
      j.has_limit = true;
      opt_number(l, "lower", j.limit.lower);
      opt_number(l, "upper", j.limit.upper);
      j.limit.has_effort = opt_number(l, "effort", j.limit.effort);
      j.limit.has_velocity = opt_number(l, "velocity", j.limit.velocity);
      if (j.limit.has_effort && j.limit.effort < 0)
        fail(describe(j.node) + ": <limit> effort=" + fmt_g(j.limit.effort) + " is negative");
      if (j.limit.has_velocity && j.limit.velocity < 0)
        fail(describe(j.node) + ": <limit> velocity=" + fmt_g(j.limit.velocity) + " is negative");
      if (needs) {
        if (!j.limit.has_effort) fail(describe(j.node) + ": <limit> has no effort");
        if (!j.limit.has_velocity) fail(describe(j.node) + ": <limit> has no velocity");
        if (j.limit.lower > j.limit.upper)
          fail(describe(j.node) + ": <limit> lower=" + fmt_g(j.limit.lower) + " is above upper=" +
               fmt_g(j.limit.upper));
      }
    } else if (needs) {
      fail(describe(j.node) + ": a " + t + " joint needs <limit>");
    }
    j.mimic = child(e, "mimic") != nullptr;
    joints.push_back(std::move(j));
  }

  for (std::size_t k = 0; k < joints.size(); ++k) {
    Link& c = links[joints[k].child];
    if (c.parent >= 0)
      fail("link \"" + quote(c.name) + "\" has two parents: joints \"" +
           quote(joints[c.parent].name) + "\" and \"" + quote(joints[k].name) + "\" (" +
           describe(joints[k].node) + ")");
    c.parent = static_cast<int>(k);
    links[joints[k].parent].children.push_back(static_cast<int>(k));
  }
  // Every link has at most one parent, so the walk up from a link either ends at a root or
  // runs into a cycle. Each walk stops at the first link already settled, marking the
  // links it passes with its own number: meeting that number again is a cycle, named by
  // the link met twice (as the Rust importer names it). Every link is passed once over
  // all walks (linear in the document).
  {
    constexpr std::size_t kUnseen = static_cast<std::size_t>(-1);
    std::vector<std::size_t> walk_of(links.size(), kUnseen);
    for (std::size_t start = 0; start < links.size(); ++start) {
      std::size_t l = start;
      while (walk_of[l] == kUnseen) {
        walk_of[l] = start;
        if (links[l].parent < 0) break;
        l = static_cast<std::size_t>(joints[links[l].parent].parent);
      }
      if (walk_of[l] == start && links[l].parent >= 0)
        fail("the joints form a cycle through link \"" + quote(links[l].name) + "\" (" +
             describe(links[l].node) + ")");
    }
  }

  auto find = [&](const std::string& name, const char* role) {
    auto it = index.find(name);
    if (it == index.end()) fail(std::string(role) + " link \"" + quote(name) + "\" not found");
    return it->second;
  };
  int base = -1;
  if (!base_name.empty()) {
    base = find(base_name, "base");
  } else {
    std::vector<int> roots;
    for (std::size_t l = 0; l < links.size(); ++l)
      if (links[l].parent < 0) roots.push_back(static_cast<int>(l));
    if (roots.size() != 1)
      fail("the links form " + std::to_string(roots.size()) + " trees (roots " +
           quoted_list(links, roots) + "): give the base link");
    base = roots[0];
  }
  // Links below the base, depth first (parents before children).
  std::vector<int> order;
  std::vector<int> stack = {base};
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    order.push_back(l);
    for (auto it = links[l].children.rbegin(); it != links[l].children.rend(); ++it)
      stack.push_back(joints[*it].child);
  }
  int tip = -1;
  if (!tip_name.empty()) {
    tip = find(tip_name, "tip");
  } else {
    std::vector<int> leaves;
    for (int l : order)
      if (links[l].children.empty()) leaves.push_back(l);
    if (leaves.size() != 1)
      fail("the tree below base \"" + quote(links[base].name) + "\" has " +
           std::to_string(leaves.size()) + " leaves (" + quoted_list(links, leaves) +
           "): give the tip link");
    tip = leaves[0];
  }
  if (tip == base)
    fail("tip link \"" + quote(links[tip].name) +
         "\" is the base link: the chain needs a tip below the base");
  std::vector<bool> on_path(joints.size(), false);
  for (int l = tip; l != base;) {
    const int j = links[l].parent;
    if (j < 0)
      fail("tip link \"" + quote(links[tip].name) + "\" is not below base link \"" +
           quote(links[base].name) + "\"");
    on_path[j] = true;
    l = joints[j].parent;
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (!on_path[k]) continue;
    const Joint& j = joints[k];
    if (j.kind == Kind::Floating || j.kind == Kind::Planar)
      fail(describe(j.node) + ": a " + (j.kind == Kind::Floating ? "floating" : "planar") +
           " joint on the chain from \"" + quote(links[base].name) + "\" to \"" +
           quote(links[tip].name) +
           "\" is not supported");
    if (movable(j.kind) && j.mimic)
      fail(describe(j.node) + ": a mimic joint on the chain is not supported");
  }
  // Values of the locked side-branch joints (rule 4), checked in the map's order.
  std::vector<double> q_locked(joints.size(), 0.0);
  if (!options.lock.empty()) {
    std::unordered_map<std::string, std::size_t> joint_index;
    joint_index.reserve(joints.size());
    for (std::size_t k = 0; k < joints.size(); ++k) joint_index.emplace(joints[k].name, k);
    for (const auto& [name, value] : options.lock) {
      auto it = joint_index.find(name);
      if (it == joint_index.end()) fail("locked joint \"" + quote(name) + "\" not found");
      const Joint& j = joints[it->second];
      const std::string at = describe(j.node);
      if (on_path[it->second])
        fail(at + ": joint \"" + quote(name) + "\" is on the chain and cannot be locked");
      if (!std::isfinite(value)) fail(at + ": the locked value " + fmt_g(value) + " is not finite");
      if (!movable(j.kind) && value != 0.0)
        fail(at + ": only revolute, continuous and prismatic joints can be locked at a value "
                  "other than 0");
      if ((j.kind == Kind::Revolute || j.kind == Kind::Prismatic) &&
          !(value >= j.limit.lower && value <= j.limit.upper))
        fail(at + ": the locked value " + fmt_g(value) + " is outside its limits [" +
             fmt_g(j.limit.lower) + ", " + fmt_g(j.limit.upper) + "]");
      q_locked[it->second] = value;
    }
  }

  // Home poses, chain bodies (0 = base body), the chain joints in path order.
  std::vector<arma::mat44> pose(links.size(), arma::mat44(arma::fill::eye));
  std::vector<int> body(links.size(), 0);
  std::vector<int> chain;
  std::vector<arma::mat44> frames;
  for (int l : order) {
    for (int k : links[l].children) {
      const Joint& j = joints[k];
      const arma::mat44 frame = pose[l] * j.origin;
      pose[j.child] = frame * motion(j.kind, j.axis, on_path[k] ? 0.0 : q_locked[k]);
      const bool in_chain = on_path[k] && movable(j.kind);
      body[j.child] = body[l] + (in_chain ? 1 : 0);
      if (in_chain) {
        chain.push_back(k);
        frames.push_back(frame);
      }
    }
  }
  // Only the links that carry dynamics (below the first chain joint, body > 0) are
  // weighed, in document order.
  for (std::size_t l = 0; l < links.size(); ++l)
    if (body[l] > 0 && links[l].has_inertial)
      check_physics(describe(links[l].node), links[l].inertial, options.inertia);
  const std::size_t n = chain.size();
  robot.M = pose[tip];
  robot.Slist.zeros(6, n);
  robot.lower.set_size(n);
  robot.upper.set_size(n);
  robot.velocity.set_size(n);
  robot.effort.set_size(n);
  const double inf = arma::datum::inf;
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = joints[chain[i]];
    const arma::vec3 a = frames[i].submat(0, 0, 2, 2) * j.axis;
    const arma::vec3 p = frames[i].submat(0, 3, 2, 3);
    if (j.kind == Kind::Prismatic) {
      robot.Slist.submat(3, i, 5, i) = a;
    } else {
      robot.Slist.submat(0, i, 2, i) = a;
      robot.Slist.submat(3, i, 5, i) = arma::cross(p, a);
    }
    robot.joints.push_back(j.name);
    robot.types.push_back(j.kind == Kind::Revolute     ? JointType::Revolute
                          : j.kind == Kind::Continuous ? JointType::Continuous
                                                       : JointType::Prismatic);
    const bool bounded = j.kind != Kind::Continuous;
    robot.lower(i) = bounded ? j.limit.lower : -inf;
    robot.upper(i) = bounded ? j.limit.upper : inf;
    robot.velocity(i) = j.has_limit && j.limit.has_velocity ? j.limit.velocity : inf;
    robot.effort(i) = j.has_limit && j.limit.has_effort ? j.limit.effort : inf;
  }
  // Eq. 4.16.
  robot.Blist = Adjoint(inverse(robot.M)) * robot.Slist;

  std::vector<arma::mat44> body_frame(n), body_inv(n);
  for (std::size_t i = 0; i < n; ++i) {
    body_frame[i] = pose[joints[chain[i]].child];
    body_inv[i] = inverse(body_frame[i]);
  }
  std::vector<double> mass(n, 0.0);
  std::vector<arma::vec3> first(n, arma::vec3(arma::fill::zeros));
  for (int l : order) {
    const int b = body[l];
    if (b == 0 || !links[l].has_inertial) continue;
    const Inertial& in = links[l].inertial;
    const arma::mat44 t = body_inv[b - 1] * pose[l] * in.origin;
    mass[b - 1] += in.mass;
    first[b - 1] += in.mass * arma::vec3(t.submat(0, 3, 2, 3));
  }
  std::vector<arma::vec3> com(n, arma::vec3(arma::fill::zeros));
  for (std::size_t i = 0; i < n; ++i)
    if (mass[i] > 0) com[i] = first[i] / mass[i];
  std::vector<arma::mat33> icom(n, arma::mat33(arma::fill::zeros));
  for (int l : order) {
    const int b = body[l];
    if (b == 0 || !links[l].has_inertial) continue;
    const Inertial& in = links[l].inertial;
    const arma::mat44 t = body_inv[b - 1] * pose[l] * in.origin;
    const arma::mat33 r = t.submat(0, 0, 2, 2);
    const arma::vec3 d = arma::vec3(t.submat(0, 3, 2, 3)) - com[b - 1];
    // Rotated inertia plus the parallel-axis term m(‖d‖²I₃ − d dᵀ).
    icom[b - 1] += r * in.inertia * r.t() +
                   in.mass * (arma::dot(d, d) * arma::mat33(arma::fill::eye) - d * d.t());
  }
  arma::mat44 prev(arma::fill::eye);
  for (std::size_t i = 0; i < n; ++i) {
    arma::mat44 h = body_frame[i];
    const arma::vec4 c = body_frame[i] * arma::vec4({com[i](0), com[i](1), com[i](2), 1.0});
    h.submat(0, 3, 2, 3) = c.head(3);
    robot.Mlist.push_back(inverse(prev) * h);
    prev = h;
    arma::mat g(6, 6, arma::fill::zeros);
    // Halved before the sum, so that entries near the largest double do not overflow.
    g.submat(0, 0, 2, 2) = 0.5 * icom[i] + 0.5 * icom[i].t();
    g.submat(3, 3, 5, 5) = mass[i] * arma::mat33(arma::fill::eye);
    robot.Glist.push_back(g);
  }
  robot.Mlist.push_back(inverse(prev) * robot.M);
  robot.g = {0.0, 0.0, -9.81};
  robot.base = links[base].name;
  robot.tip = links[tip].name;
  bool finite = robot.M.is_finite() && robot.Slist.is_finite() && robot.Blist.is_finite();
  for (const arma::mat& m : robot.Mlist) finite = finite && m.is_finite();
  for (const arma::mat& g : robot.Glist) finite = finite && g.is_finite();
  if (!finite)
    fail("the robot is not finite (an origin, a mass or an inertia too large to represent)");
  return robot;
}

/// The largest URDF file read (docs/SPEC.md §8 rule 11): 64 MiB.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t{64} << 20;

/// `<what>: <strerror> (os error N)`, the way Rust's std::io::Error prints an OS error.
std::string os_error(int code) {
  return std::string(std::strerror(code)) + " (os error " + std::to_string(code) + ")";
}

/// `<path> is <size> bytes, more than the limit of 67108864 (64 MiB)`.
[[noreturn]] void too_big(const std::string& path, const std::string& size) {
  fail(path + " is " + size + " bytes, more than the limit of " +
       std::to_string(kMaxFileBytes) + " (64 MiB)");
}

/// Closes a file descriptor at the end of the scope.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

/// The bytes of the regular file at `path` (docs/SPEC.md §8 rule 11): the path is looked
/// at before it is opened, so a directory, a FIFO, a device or a socket is refused without
/// blocking; a file larger than kMaxFileBytes is refused before it is read, and the read
/// stops one byte past the limit if the file grows meanwhile.
std::string read_file(const std::string& path) {
  // (Rust's own words for such a path; the C ABI cannot pass one.)
  if (path.find('\0') != std::string::npos) fail("file name contained an unexpected NUL byte");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail("cannot read " + path + ": " + os_error(errno));
  if (!S_ISREG(st.st_mode)) fail(path + " is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > kMaxFileBytes)
    too_big(path, std::to_string(st.st_size));
  // O_NONBLOCK: if the path was swapped for a FIFO since stat, open does not wait for a
  // writer; fstat then sees what was opened.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (f.fd < 0) fail("cannot read " + path + ": " + os_error(errno));
  if (::fstat(f.fd, &st) != 0) fail("cannot read " + path + ": " + os_error(errno));
  if (!S_ISREG(st.st_mode)) fail(path + " is not a regular file");
  if (static_cast<std::uint64_t>(st.st_size) > kMaxFileBytes)
    too_big(path, std::to_string(st.st_size));
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  const std::size_t cap = static_cast<std::size_t>(kMaxFileBytes) + 1;
  char more[4096];
  for (;;) {
    // Into the text while it has room, then into `more`: the file may have grown since
    // fstat, and the read stops one byte past the limit.
    const bool room = got < text.size();
    char* into = room ? &text[got] : more;
    const std::size_t want = room ? text.size() - got : std::min(sizeof more, cap - got);
    const ssize_t r = ::read(f.fd, into, want);
    if (r < 0) {
      if (errno == EINTR) continue;
      fail("cannot read " + path + ": " + os_error(errno));
    }
    if (r == 0) break;
    if (!room) text.append(more, static_cast<std::size_t>(r));
    got += static_cast<std::size_t>(r);
    if (got >= cap) break;
  }
  if (got > kMaxFileBytes) too_big(path, "at least " + std::to_string(got));
  text.resize(got);
  const std::string utf8 = utf8_error(text);
  if (!utf8.empty()) fail(path + " is not UTF-8 text (" + utf8 + ")");
  return text;
}

/// The document itself when the string holds a '<', else the file it names.
Robot load(const std::string& text_or_path, const UrdfOptions& options) {
  if (text_or_path.find('<') != std::string::npos) return import(text_or_path, options);
  return import(read_file(text_or_path), options);
}


// --- the robot JSON (docs/SPEC.md §8 rule 9), as the Rust crate's robot/json.rs -----------
namespace json {

[[noreturn]] void bad(const std::string& what) { throw invalid_value("RobotFromJSON: " + what); }

/// A finite double as Rust's `{:?}` prints it: the shortest digits that read back the same,
/// in decimal notation with at least one fractional digit (`2.0`, `0.1`, `-0.0`) when
/// 1e-4 ≤ |x| < 1e16, else in scientific notation with a bare exponent (`1e-7`, `1.5e16`).
void put_num(std::string& out, double x) {
  if (x == 0.0) {
    out += std::signbit(x) ? "-0.0" : "0.0";
    return;
  }
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  std::string s(buf, res.ptr);
  const std::size_t e = s.find('e');
  std::string mant = s.substr(0, e);
  const int exp = std::atoi(s.c_str() + e + 1);
  const bool neg = mant[0] == '-';
  if (neg) mant.erase(0, 1);
  std::string digits;
  for (char c : mant)
    if (c != '.') digits += c;
  if (neg) out += '-';
  const double a = std::fabs(x);
  if (a < 1e-4 || a >= 1e16) {
    out += digits[0];
    if (digits.size() > 1) {
      out += '.';
      out.append(digits, 1, std::string::npos);
    }
    out += 'e' + std::to_string(exp);
    return;
  }
  if (exp < 0) {
    out += "0.";
    out.append(static_cast<std::size_t>(-exp - 1), '0');
    out += digits;
  } else if (static_cast<std::size_t>(exp) + 1 >= digits.size()) {
    out += digits;
    out.append(static_cast<std::size_t>(exp) + 1 - digits.size(), '0');
    out += ".0";
  } else {
    out.append(digits, 0, static_cast<std::size_t>(exp) + 1);
    out += '.';
    out.append(digits, static_cast<std::size_t>(exp) + 1, std::string::npos);
  }
}

/// A string as serde_json writes it: `"` and `\` escaped, \b \f \n \r \t, other control
/// characters as \u00xx; everything else (DEL, non-ASCII) as it is.
void put_str(std::string& out, const std::string& s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void put_matrix(std::string& out, const arma::mat& m, const char* indent) {
  out += '[';
  for (arma::uword i = 0; i < m.n_rows; ++i) {
    if (i > 0) out += ',';
    out += '\n';
    out += indent;
    out += "  [";
    for (arma::uword j = 0; j < m.n_cols; ++j) {
      if (j > 0) out += ", ";
      put_num(out, m(i, j));
    }
    out += ']';
  }
  out += '\n';
  out += indent;
  out += ']';
}

void put_matrices(std::string& out, const std::vector<arma::mat>& list) {
  out += '[';
  for (std::size_t k = 0; k < list.size(); ++k) {
    out += k > 0 ? ",\n    " : "\n    ";
    put_matrix(out, list[k], "    ");
  }
  out += list.empty() ? "]" : "\n  ]";
}

const char* type_name(JointType t) {
  return t == JointType::Revolute ? "revolute" : t == JointType::Continuous ? "continuous" : "prismatic";
}

std::string write(const Robot& r) {
  std::string o;
  o.reserve(4096 + 2048 * r.dof());
  o += "{\n  \"name\": ";
  put_str(o, r.name);
  o += ",\n  \"base\": ";
  put_str(o, r.base);
  o += ",\n  \"tip\": ";
  put_str(o, r.tip);
  o += ",\n  \"n\": " + std::to_string(r.dof());
  o += ",\n  \"joints\": [";
  for (std::size_t k = 0; k < r.joints.size(); ++k) {
    if (k > 0) o += ", ";
    put_str(o, r.joints[k]);
  }
  o += "],\n  \"types\": [";
  for (std::size_t k = 0; k < r.types.size(); ++k) {
    if (k > 0) o += ", ";
    put_str(o, type_name(r.types[k]));
  }
  o += "],\n  \"M\": ";
  put_matrix(o, r.M, "  ");
  o += ",\n  \"Slist\": ";
  put_matrix(o, r.Slist, "  ");
  o += ",\n  \"Blist\": ";
  put_matrix(o, r.Blist, "  ");
  o += ",\n  \"Mlist\": ";
  put_matrices(o, r.Mlist);
  o += ",\n  \"Glist\": ";
  put_matrices(o, r.Glist);
  const std::pair<const char*, const arma::vec*> limits[] = {
      {"lower", &r.lower}, {"upper", &r.upper}, {"velocity", &r.velocity}, {"effort", &r.effort}};
  for (const auto& [key, v] : limits) {
    o += ",\n  \"";
    o += key;
    o += "\": [";
    for (arma::uword k = 0; k < v->n_elem; ++k) {
      if (k > 0) o += ", ";
      if (std::isfinite((*v)(k))) put_num(o, (*v)(k));
      else o += "null";
    }
    o += ']';
  }
  o += ",\n  \"g\": [";
  for (arma::uword k = 0; k < 3; ++k) {
    if (k > 0) o += ", ";
    put_num(o, r.g(k));
  }
  o += "]\n}\n";
  return o;
}

/// A parsed JSON value (objects keep their keys sorted, as serde_json's default map does;
/// a key given twice keeps its last value, as serde_json does).
struct Value {
  enum Kind { Null, Bool, Number, String, Array, Object } kind = Null;
  bool b = false;
  double num = 0.0;
  bool is_uint = false;  ///< an integer literal without sign, fraction or exponent
  unsigned long long uint = 0;
  bool uint_overflow = false;
  std::string str;
  std::vector<Value> items;
  std::map<std::string, Value> fields;
};

/// A strict JSON parser (RFC 8259), nesting at most 128 levels as serde_json.
class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}
  Value document() {
    ws();
    Value v = value(0);
    ws();
    if (i_ != t_.size()) error("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void error(const std::string& what) const {
    std::size_t line = 1, col = 1;
    for (std::size_t k = 0; k < i_ && k < t_.size(); ++k) {
      if (t_[k] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    bad("not JSON: " + what + " at line " + std::to_string(line) + " column " +
        std::to_string(col));
  }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r'))
      ++i_;
  }
  bool eat(const char* word) {
    const std::size_t n = std::strlen(word);
    if (t_.compare(i_, n, word) != 0) return false;
    i_ += n;
    return true;
  }
  Value value(int depth) {
    if (i_ >= t_.size()) error("EOF while parsing a value");
    Value v;
    const char c = t_[i_];
    if (c == '{' || c == '[') {
      if (depth >= 128) error("recursion limit exceeded");
      ++i_;
      ws();
      const char close = c == '{' ? '}' : ']';
      v.kind = c == '{' ? Value::Object : Value::Array;
      if (i_ < t_.size() && t_[i_] == close) {
        ++i_;
        return v;
      }
      for (;;) {
        ws();
        if (v.kind == Value::Object) {
          if (i_ >= t_.size() || t_[i_] != '"') error("key must be a string");
          std::string key = string();
          ws();
          if (i_ >= t_.size() || t_[i_] != ':') error("expected `:`");
          ++i_;
          ws();
          v.fields[key] = value(depth + 1);
        } else {
          v.items.push_back(value(depth + 1));
        }
        ws();
        if (i_ < t_.size() && t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < t_.size() && t_[i_] == close) {
          ++i_;
          return v;
        }
        error(v.kind == Value::Object ? "expected `,` or `}`" : "expected `,` or `]`");
      }
    }
    if (c == '"') {
      v.kind = Value::String;
      v.str = string();
      return v;
    }
    if (eat("null")) return v;
    if (eat("true")) {
      v.kind = Value::Bool;
      v.b = true;
      return v;
    }
    if (eat("false")) {
      v.kind = Value::Bool;
      return v;
    }
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    error("expected value");
  }
  Value number() {
    const std::size_t start = i_;
    auto digit = [&] { return i_ < t_.size() && t_[i_] >= '0' && t_[i_] <= '9'; };
    bool integer = true;
    if (t_[i_] == '-') ++i_;
    if (!digit()) error("invalid number");
    if (t_[i_] == '0') {
      ++i_;
    } else {
      while (digit()) ++i_;
    }
    if (i_ < t_.size() && t_[i_] == '.') {
      integer = false;
      ++i_;
      if (!digit()) error("invalid number");
      while (digit()) ++i_;
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      integer = false;
      ++i_;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (!digit()) error("invalid number");
      while (digit()) ++i_;
    }
    const std::string text = t_.substr(start, i_ - start);
    Value v;
    v.kind = Value::Number;
    v.num = strtod_l(text.c_str(), nullptr, c_locale());
    if (integer && text[0] != '-') {
      v.is_uint = true;
      errno = 0;
      v.uint = std::strtoull(text.c_str(), nullptr, 10);
      v.uint_overflow = errno == ERANGE;
    }
    if (!std::isfinite(v.num)) error("number out of range");
    return v;
  }
  unsigned hex4() {
    if (i_ + 4 > t_.size()) error("EOF while parsing a string");
    unsigned u = 0;
    for (int k = 0; k < 4; ++k) {
      const char h = t_[i_++];
      u <<= 4;
      if (h >= '0' && h <= '9') u |= static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f') u |= static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') u |= static_cast<unsigned>(h - 'A' + 10);
      else error("invalid escape");
    }
    return u;
  }
  static void utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  std::string string() {
    ++i_;  // the opening quote
    std::string out;
    for (;;) {
      if (i_ >= t_.size()) error("EOF while parsing a string");
      const unsigned char c = static_cast<unsigned char>(t_[i_]);
      if (c == '"') {
        ++i_;
        return out;
      }
      if (c < 0x20) error("control character (\\u0000-\\u001F) found while parsing a string");
      if (c != '\\') {
        out += static_cast<char>(c);
        ++i_;
        continue;
      }
      ++i_;
      if (i_ >= t_.size()) error("EOF while parsing a string");
      const char e = t_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xDC00 && cp <= 0xDFFF) error("lone leading surrogate in hex escape");
          if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (!(eat("\\u"))) error("unexpected end of hex escape");
            const unsigned lo = hex4();
            if (lo < 0xDC00 || lo > 0xDFFF) error("lone leading surrogate in hex escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          utf8(out, cp);
          break;
        }
        default:
          error("invalid escape");
      }
    }
  }

  const std::string& t_;
  std::size_t i_ = 0;
};

using Map = std::map<std::string, Value>;

const char* const kKeys[16] = {"name",  "base",  "tip",   "n",     "joints",   "types",
                               "M",     "Slist", "Blist", "Mlist", "Glist",    "lower",
                               "upper", "velocity", "effort", "g"};

const Value& get(const Map& doc, const std::string& key) {
  auto it = doc.find(key);
  if (it == doc.end()) bad("key \"" + key + "\" missing");
  return it->second;
}

std::string text(const Map& doc, const std::string& key) {
  const Value& v = get(doc, key);
  if (v.kind != Value::String) bad("\"" + key + "\" is not a string");
  return v.str;
}

double finite(const Value& v, const std::string& what) {
  if (v.kind != Value::Number || !std::isfinite(v.num)) bad(what + " is not a finite number");
  return v.num;
}

arma::mat read_matrix(const Value& v, const std::string& what, std::size_t rows, std::size_t cols) {
  if (v.kind != Value::Array) bad(what + " is not a list of rows");
  if (v.items.size() != rows)
    bad(what + " has " + std::to_string(v.items.size()) + " rows (need " + std::to_string(rows) + ")");
  arma::mat m(rows, cols);
  for (std::size_t i = 0; i < rows; ++i) {
    const Value& row = v.items[i];
    if (row.kind != Value::Array) bad(what + " row " + std::to_string(i) + " is not a list");
    if (row.items.size() != cols)
      bad(what + " row " + std::to_string(i) + " has " + std::to_string(row.items.size()) +
          " entries (need " + std::to_string(cols) + ")");
    for (std::size_t j = 0; j < cols; ++j)
      m(i, j) = finite(row.items[j], what + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
  }
  return m;
}

std::vector<arma::mat> frames(const Map& doc, const std::string& key, std::size_t count,
                              std::size_t size) {
  const Value& v = get(doc, key);
  if (v.kind != Value::Array) bad("\"" + key + "\" is not a list of matrices");
  if (v.items.size() != count)
    bad("\"" + key + "\" has " + std::to_string(v.items.size()) + " matrices (need " +
        std::to_string(count) + ")");
  std::vector<arma::mat> out;
  out.reserve(count);
  for (std::size_t k = 0; k < count; ++k)
    out.push_back(read_matrix(v.items[k], key + "[" + std::to_string(k) + "]", size, size));
  return out;
}

arma::vec limits(const Map& doc, const std::string& key, std::size_t n, double none) {
  const Value& v = get(doc, key);
  if (v.kind != Value::Array) bad("\"" + key + "\" is not a list");
  if (v.items.size() != n)
    bad("\"" + key + "\" has " + std::to_string(v.items.size()) + " entries (need n = " +
        std::to_string(n) + ")");
  arma::vec out(n);
  for (std::size_t k = 0; k < n; ++k)
    out(k) = v.items[k].kind == Value::Null ? none
                                            : finite(v.items[k], key + "[" + std::to_string(k) + "]");
  return out;
}

double largest(const arma::mat& m) {
  double a = 0.0;
  for (double x : m) a = std::max(a, std::fabs(x));
  return a;
}

void rigid(const arma::mat& t, const std::string& what) {
  const arma::mat33 r = t.submat(0, 0, 2, 2);
  const double orth = arma::norm(arma::mat33(r.t() * r - arma::mat33(arma::fill::eye)), "fro");
  const double det = arma::det(r);
  const bool is_rigid = orth <= 1e-6 && det > 0.0 && t(3, 0) == 0.0 && t(3, 1) == 0.0 &&
                        t(3, 2) == 0.0 && t(3, 3) == 1.0;
  if (!is_rigid)
    bad(what + " is not a rigid transform (‖RᵀR − I‖ = " + fmt_g(orth) + ", det R = " + fmt_g(det) +
        ", bottom row " + fmt_g(t(3, 0)) + ", " + fmt_g(t(3, 1)) + ", " + fmt_g(t(3, 2)) + ", " +
        fmt_g(t(3, 3)) + ")");
}

/// What RobotFromURDF guarantees of a robot (rule 9), as the Rust crate checks it.
void check(const Robot& r) {
  constexpr double kTol = 1e-9;
  const std::size_t n = r.dof();
  for (std::size_t k = 0; k < n; ++k)
    if (std::isfinite(r.lower(k)) && std::isfinite(r.upper(k)) && r.lower(k) > r.upper(k))
      bad("lower[" + std::to_string(k) + "] = " + fmt_g(r.lower(k)) + " is above upper[" +
          std::to_string(k) + "] = " + fmt_g(r.upper(k)));
  const std::pair<const char*, const arma::vec*> rates[] = {{"velocity", &r.velocity},
                                                            {"effort", &r.effort}};
  for (const auto& [key, v] : rates)
    for (std::size_t k = 0; k < n; ++k)
      if ((*v)(k) < 0.0)
        bad(std::string(key) + "[" + std::to_string(k) + "] = " + fmt_g((*v)(k)) + " is negative");
  rigid(r.M, "\"M\"");
  for (std::size_t k = 0; k < r.Mlist.size(); ++k) rigid(r.Mlist[k], "Mlist[" + std::to_string(k) + "]");
  for (std::size_t i = 0; i < n; ++i) {
    const double w = arma::norm(arma::vec(r.Slist.submat(0, i, 2, i)));
    const double v = arma::norm(arma::vec(r.Slist.submat(3, i, 5, i)));
    const bool unit = r.types[i] == JointType::Prismatic ? w <= kTol && std::fabs(v - 1.0) <= kTol
                                                         : std::fabs(w - 1.0) <= kTol;
    if (!unit)
      bad("Slist column " + std::to_string(i) + " is not a unit screw of a " +
          type_name(r.types[i]) + " joint (‖ω‖ = " + fmt_g(w) + ", ‖v‖ = " + fmt_g(v) + ")");
  }
  const arma::mat want = Adjoint(inverse(arma::mat44(r.M))) * r.Slist;
  const double scale = std::max(largest(r.Blist), 1.0);
  double diff = 0.0;
  for (arma::uword k = 0; k < want.n_elem; ++k) {
    const double d = r.Blist(k) - want(k);
    diff = std::isnan(d) || std::isnan(diff) ? arma::datum::nan : std::max(diff, std::fabs(d));
  }
  if (!(diff <= kTol * scale)) bad("Blist is not [Ad_(M^-1)] Slist (they differ by " + fmt_g(diff) + ")");
  for (std::size_t k = 0; k < r.Glist.size(); ++k) {
    const arma::mat& g = r.Glist[k];
    const double sc = largest(g);
    if (!(largest(arma::mat(g - g.t())) <= kTol * sc))
      bad("Glist[" + std::to_string(k) + "] is not symmetric");
    const double m[3] = {g(3, 3), g(4, 4), g(5, 5)};
    if (m[0] < 0.0 || m[1] < 0.0 || m[2] < 0.0)
      bad("Glist[" + std::to_string(k) + "] has a negative mass (" + fmt_g(m[0]) + ", " +
          fmt_g(m[1]) + ", " + fmt_g(m[2]) + ")");
    const double top = std::max({std::fabs(m[0]), std::fabs(m[1]), std::fabs(m[2])});
    for (double x : m)
      if (std::fabs(x - m[0]) > kTol * top)
        bad("Glist[" + std::to_string(k) + "] has unequal masses (" + fmt_g(m[0]) + ", " +
            fmt_g(m[1]) + ", " + fmt_g(m[2]) + ") on its lower diagonal");
  }
}

Robot read(const std::string& input) {
  // As the C ABI takes the text (a C string of UTF-8): a NUL ends nothing here, it is not JSON.
  if (input.find('\0') != std::string::npos) bad("not JSON: a NUL character in the text");
  if (!utf8_error(input).empty()) bad("json is not valid UTF-8");
  const Value value = Parser(input).document();
  if (value.kind != Value::Object) bad("the document is not a JSON object");
  const Map& doc = value.fields;
  for (const auto& kv : doc)
    if (std::find_if(std::begin(kKeys), std::end(kKeys),
                     [&](const char* k) { return kv.first == k; }) == std::end(kKeys))
      bad("unknown key \"" + quote(kv.first) + "\"");
  for (const char* k : kKeys)
    if (doc.find(k) == doc.end()) bad(std::string("key \"") + k + "\" missing");
  const Value& nv = get(doc, "n");
  if (nv.kind != Value::Number || !nv.is_uint || nv.uint_overflow)
    bad("\"n\" is not a non-negative integer");
  if (nv.uint > static_cast<unsigned long long>(std::numeric_limits<std::size_t>::max()))
    bad("\"n\" = " + std::to_string(nv.uint) + " is too large");
  const std::size_t n = static_cast<std::size_t>(nv.uint);
  auto names = [&](const std::string& key) {
    const Value& v = get(doc, key);
    if (v.kind != Value::Array) bad("\"" + key + "\" is not a list");
    if (v.items.size() != n)
      bad("\"" + key + "\" has " + std::to_string(v.items.size()) + " entries (need n = " +
          std::to_string(n) + ")");
    std::vector<std::string> out;
    out.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
      if (v.items[k].kind != Value::String) bad(key + "[" + std::to_string(k) + "] is not a string");
      out.push_back(v.items[k].str);
    }
    return out;
  };
  Robot r;
  r.joints = names("joints");
  const std::vector<std::string> types = names("types");
  for (std::size_t k = 0; k < n; ++k) {
    if (types[k] == "revolute") r.types.push_back(JointType::Revolute);
    else if (types[k] == "continuous") r.types.push_back(JointType::Continuous);
    else if (types[k] == "prismatic") r.types.push_back(JointType::Prismatic);
    else
      bad("types[" + std::to_string(k) + "] = \"" + quote(types[k]) +
          "\" is not revolute, continuous or prismatic");
  }
  r.M = read_matrix(get(doc, "M"), "\"M\"", 4, 4);
  r.Slist = read_matrix(get(doc, "Slist"), "\"Slist\"", 6, n);
  r.Blist = read_matrix(get(doc, "Blist"), "\"Blist\"", 6, n);
  r.Mlist = frames(doc, "Mlist", n + 1, 4);
  r.Glist = frames(doc, "Glist", n, 6);
  const Value& g = get(doc, "g");
  if (g.kind != Value::Array) bad("\"g\" is not a list");
  if (g.items.size() != 3) bad("\"g\" has " + std::to_string(g.items.size()) + " entries (need 3)");
  r.g = {finite(g.items[0], "g[0]"), finite(g.items[1], "g[1]"), finite(g.items[2], "g[2]")};
  r.name = text(doc, "name");
  r.base = text(doc, "base");
  r.tip = text(doc, "tip");
  r.lower = limits(doc, "lower", n, -arma::datum::inf);
  r.upper = limits(doc, "upper", n, arma::datum::inf);
  r.velocity = limits(doc, "velocity", n, arma::datum::inf);
  r.effort = limits(doc, "effort", n, arma::datum::inf);
  check(r);
  return r;
}

}  // namespace json

}  // namespace

Robot RobotFromURDF(const std::string& text_or_path, const UrdfOptions& options) {
  try {
    return load(text_or_path, options);
  } catch (const std::bad_alloc&) {
    fail("out of memory while importing the document");
  } catch (const std::length_error&) {
    fail("out of memory while importing the document");
  }
}

Robot RobotFromURDF(const std::string& text_or_path, const std::string& base,
                    const std::string& tip) {
  UrdfOptions options;
  options.base = base;
  options.tip = tip;
  return RobotFromURDF(text_or_path, options);
}

std::string RobotToJSON(const Robot& robot) {
  detail::robot_json_check(robot);
  // Only a robot that RobotFromJSON reads back is written (the Rust backend writes through
  // the crate's Robot, which holds only such robots): the same checks, the same messages.
  json::check(robot);
  return json::write(robot);
}

Robot RobotFromJSON(const std::string& text) {
  try {
    return json::read(text);
  } catch (const std::bad_alloc&) {
    json::bad("out of memory while reading the document");
  }
}

}  // namespace mr
