// The XML check of the URDF importer (docs/SPEC.md §8 rule 8, "One XML grammar"): expat,
// a conforming parser, reads the document before tinyxml2 (which is not one) builds the
// tree, and records what tinyxml2 cannot know.
#ifndef MODERN_ROBOTICS_SRC_URDF_XML_HPP
#define MODERN_ROBOTICS_SRC_URDF_XML_HPP

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace mr {
namespace urdf_xml {

/// What expat saw in a well-formed document, for the tree tinyxml2 builds from the same
/// text. Elements are numbered in document order (the order of their start tags).
struct Facts {
  /// Per element: 1 if it is in a namespace (a prefix, or a default namespace declared
  /// with `xmlns="…"`), so not a URDF element.
  std::vector<unsigned char> in_namespace;
  /// The elements in a default namespace (no prefix), with its URI, in order.
  std::vector<std::pair<std::size_t, std::string>> default_namespace;
  /// The byte ranges [first, first + count) of the processing instructions (tinyxml2
  /// takes them only before the root element).
  std::vector<std::pair<std::size_t, std::size_t>> instructions;
  /// An element whose start tag holds a tab, CR or LF, with its attributes in no
  /// namespace as XML normalises them (a literal tab or line break in a value is a
  /// space; tinyxml2 keeps it).
  struct Attributes {
    std::size_t element;                                     ///< its number
    std::vector<std::pair<std::string, std::string>> values;  ///< name, value
  };
  /// The elements whose attribute values tinyxml2 may read differently, in order.
  std::vector<Attributes> normalised;
};

/// Checks that `text` is a well-formed XML 1.0 document with namespaces, in UTF-8, without
/// a document type declaration, and returns what tinyxml2 needs to read it as expat does.
/// \throws mr::invalid_value `RobotFromURDF: not XML (line N): <expat's description>`
///         (a DTD: `… a document type declaration (DTD) is not allowed`)
/// \throws std::bad_alloc if expat runs out of memory
Facts check(const std::string& text);

}  // namespace urdf_xml
}  // namespace mr

#endif  // MODERN_ROBOTICS_SRC_URDF_XML_HPP
