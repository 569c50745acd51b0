// Robots from URDF (docs/SPEC.md §8): the depth check, expat's check (urdf_xml.cpp),
// tinyxml2 → link tree → the chain from base to tip in Modern Robotics form. Three passes,
// and nothing is returned until all succeed: read every
// <link> and <joint> of <robot> checking each attribute; build the tree (one parent per
// link, no cycle), pick base and tip, find the path; place every link below the base at
// the home configuration, assign each link to the chain body it moves with, and sum the
// inertias of each body about its centre of mass.
#include "modern_robotics/robot.hpp"
#include "modern_robotics/rigid_body.hpp"
#include "urdf_xml.hpp"

#include <fcntl.h>
#include <locale.h>
#include <sys/stat.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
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

/// `x` printed by an ostream in the classic locale with `flags` and `precision`.
std::string classic(double x, std::ios_base::fmtflags flags, int precision) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o.flags(flags);
  o.precision(precision);
  o << x;
  return o.str();
}

/// A finite double as Rust's `{:e}` prints it: the shortest digits that read back the
/// same, in scientific notation with a bare exponent (`-3.53e-8`, `1e0`, `0e0`).
std::string fmt_e(double x) {
  std::string s;
  for (int digits = 0; digits <= 17; ++digits) {
    s = classic(x, std::ios_base::scientific, digits);
    if (strtod_l(s.c_str(), nullptr, c_locale()) == x) break;
  }
  const std::size_t e = s.find('e');
  if (e == std::string::npos) return s;  // inf, nan
  std::string mant = s.substr(0, e);
  if (mant.find('.') != std::string::npos) {
    while (mant.back() == '0') mant.pop_back();
    if (mant.back() == '.') mant.pop_back();
  }
  return mant + "e" + std::to_string(std::atoi(s.c_str() + e + 1));
}

/// C's `%g` (in the C locale), as the Rust importer's messages print a mass (docs/SPEC.md
/// §6 rule 8).
std::string fmt_g(double x) { return classic(x, std::ios_base::fmtflags{}, 6); }

/// `%g`-free formatting of a double close to Rust's `{}` for the messages.
std::string num(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  std::string s = o.str();
  // Shortest representation that reads back the same.
  for (int p = 1; p <= 17; ++p) {
    std::ostringstream t;
    t.precision(p);
    t << x;
    if (std::strtod(t.str().c_str(), nullptr) == x) return t.str();
  }
  return s;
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

std::string quoted_list(const std::vector<Link>& links, const std::vector<int>& list) {
  std::string s;
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (k > 0) s += ", ";
    s += "\"" + quote(links[list[k]].name) + "\"";
  }
  return s;
}

arma::mat44 motion(Kind kind, const arma::vec3& axis, double q) {
  if (q == 0.0 || !movable(kind)) return arma::mat44(arma::fill::eye);
  if (kind == Kind::Prismatic) return transform(arma::mat33(arma::fill::eye), axis * q);
  // Rodrigues (Eq. 3.51) about the unit axis.
  arma::mat33 w = {{0, -axis(2), axis(1)}, {axis(2), 0, -axis(0)}, {-axis(1), axis(0), 0}};
  arma::mat33 r = arma::mat33(arma::fill::eye) + std::sin(q) * w + (1 - std::cos(q)) * w * w;
  return transform(r, arma::vec3(arma::fill::zeros));
}

arma::mat66 adjoint(const arma::mat44& t) {
  const arma::mat33 r = t.submat(0, 0, 2, 2);
  const arma::vec3 p = t.submat(0, 3, 2, 3);
  const arma::mat33 ph = {{0, -p(2), p(1)}, {p(2), 0, -p(0)}, {-p(1), p(0), 0}};
  arma::mat66 a(arma::fill::zeros);
  a.submat(0, 0, 2, 2) = r;
  a.submat(3, 3, 5, 5) = r;
  a.submat(3, 0, 5, 2) = ph * r;
  return a;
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
        fail(describe(j.node) + ": <limit> effort=" + num(j.limit.effort) + " is negative");
      if (j.limit.has_velocity && j.limit.velocity < 0)
        fail(describe(j.node) + ": <limit> velocity=" + num(j.limit.velocity) + " is negative");
      if (needs) {
        if (!j.limit.has_effort) fail(describe(j.node) + ": <limit> has no effort");
        if (!j.limit.has_velocity) fail(describe(j.node) + ": <limit> has no velocity");
        if (j.limit.lower > j.limit.upper)
          fail(describe(j.node) + ": <limit> lower=" + num(j.limit.lower) + " is above upper=" +
               num(j.limit.upper));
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

  // Home poses, chain bodies (0 = base body), the chain joints in path order.
  std::vector<arma::mat44> pose(links.size(), arma::mat44(arma::fill::eye));
  std::vector<int> body(links.size(), 0);
  std::vector<int> chain;
  std::vector<arma::mat44> frames;
  for (int l : order) {
    for (int k : links[l].children) {
      const Joint& j = joints[k];
      const arma::mat44 frame = pose[l] * j.origin;
      pose[j.child] = frame * motion(j.kind, j.axis, 0.0);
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
  robot.Blist = adjoint(inverse(robot.M)) * robot.Slist;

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

/// The first invalid UTF-8 in `text` as Rust's `Utf8Error` describes it (`invalid utf-8
/// sequence of N bytes from index I`, `incomplete utf-8 byte sequence from index I`), or ""
/// for valid UTF-8: a file is text in UTF-8, checked before it is parsed, as the Rust
/// importer reads it.
std::string utf8_error(const std::string& text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  const auto bad = [](std::size_t at, int len) {
    return "invalid utf-8 sequence of " + std::to_string(len) + " bytes from index " +
           std::to_string(at);
  };
  const auto incomplete = [](std::size_t at) {
    return "incomplete utf-8 byte sequence from index " + std::to_string(at);
  };
  const auto cont = [](unsigned char c) { return (c & 0xC0) == 0x80; };
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    const int width = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3
                                              : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (width == 0) return bad(i, 1);
    if (i + 1 >= n) return incomplete(i);
    const unsigned char d = b[i + 1];
    // The second byte's range excludes overlong forms, surrogates and code points past
    // U+10FFFF.
    const bool second = c == 0xE0   ? d >= 0xA0 && d <= 0xBF
                        : c == 0xED ? d >= 0x80 && d <= 0x9F
                        : c == 0xF0 ? d >= 0x90 && d <= 0xBF
                        : c == 0xF4 ? d >= 0x80 && d <= 0x8F
                                    : cont(d);
    if (!second) return bad(i, 1);
    if (width >= 3) {
      if (i + 2 >= n) return incomplete(i);
      if (!cont(b[i + 2])) return bad(i, 2);
    }
    if (width == 4) {
      if (i + 3 >= n) return incomplete(i);
      if (!cont(b[i + 3])) return bad(i, 3);
    }
    i += static_cast<std::size_t>(width);
  }
  return "";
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
  return RobotFromURDF(text_or_path, UrdfOptions{base, tip, InertiaCheck::strict});
}

}  // namespace mr
