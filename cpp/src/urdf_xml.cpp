// expat's check of a URDF document (see urdf_xml.hpp).
#include "urdf_xml.hpp"

#include <expat.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>

#include "modern_robotics/errors.hpp"

namespace mr {
namespace urdf_xml {
namespace {

/// Separates a namespace URI from the local name in the names expat reports; a name in no
/// namespace holds none (names never hold a control character).
constexpr XML_Char kSeparator = '\x1f';

/// The largest piece of the document handed to XML_Parse at once (its length is an int).
constexpr std::size_t kChunk = std::size_t{1} << 24;

struct State {
  XML_Parser parser;
  const std::string& text;
  Facts& facts;
  bool dtd = false;
  unsigned long dtd_line = 0;
  bool out_of_memory = false;
};

/// Stops the parse when a handler cannot allocate (std::bad_alloc, or std::length_error
/// from a string past its maximum size): no exception may cross expat's C frames.
template <class F>
void guarded(State& s, F&& f) {
  try {
    f();
  } catch (...) {
    s.out_of_memory = true;
    XML_StopParser(s.parser, XML_FALSE);
  }
}

void XMLCALL on_start(void* user, const XML_Char* name, const XML_Char** atts) {
  State& s = *static_cast<State*>(user);
  guarded(s, [&] {
    // With triplets on, a name is `local`, `uri SEP local` (a default namespace) or
    // `uri SEP local SEP prefix`.
    const std::size_t element = s.facts.in_namespace.size();
    const char* sep = std::strchr(name, kSeparator);
    s.facts.in_namespace.push_back(sep != nullptr ? 1 : 0);
    if (sep != nullptr && std::strchr(sep + 1, kSeparator) == nullptr)
      s.facts.default_namespace.emplace_back(element, std::string(name, sep));
    const XML_Index at = XML_GetCurrentByteIndex(s.parser);
    const int count = XML_GetCurrentByteCount(s.parser);
    if (at < 0 || count <= 0) return;
    const char* tag = s.text.data() + at;
    const bool spaced = std::any_of(tag, tag + count,
                                    [](char c) { return c == '\t' || c == '\r' || c == '\n'; });
    if (!spaced) return;
    Facts::Attributes a{element, {}};
    for (std::size_t k = 0; atts[k] != nullptr; k += 2)
      if (std::strchr(atts[k], kSeparator) == nullptr) a.values.emplace_back(atts[k], atts[k + 1]);
    s.facts.normalised.push_back(std::move(a));
  });
}

void XMLCALL on_instruction(void* user, const XML_Char*, const XML_Char*) {
  State& s = *static_cast<State*>(user);
  guarded(s, [&] {
    const XML_Index at = XML_GetCurrentByteIndex(s.parser);
    const int count = XML_GetCurrentByteCount(s.parser);
    if (at >= 0 && count > 0)
      s.facts.instructions.emplace_back(static_cast<std::size_t>(at),
                                        static_cast<std::size_t>(count));
  });
}

/// A DTD is refused, never read: the parse stops at its first byte.
void XMLCALL on_doctype(void* user, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  State& s = *static_cast<State*>(user);
  s.dtd = true;
  s.dtd_line = static_cast<unsigned long>(XML_GetCurrentLineNumber(s.parser));
  XML_StopParser(s.parser, XML_FALSE);
}

[[noreturn]] void not_xml(unsigned long line, const std::string& what) {
  throw invalid_value("RobotFromURDF: not XML (line " + std::to_string(line) + "): " + what);
}

}  // namespace

Facts check(const std::string& text) {
  // UTF-8 whatever the XML declaration says (the Rust importer reads UTF-8 only).
  const std::unique_ptr<std::remove_pointer<XML_Parser>::type, void (*)(XML_Parser)> parser(
      XML_ParserCreateNS("UTF-8", kSeparator), XML_ParserFree);
  if (!parser) throw std::bad_alloc();
  Facts facts;
  State s{parser.get(), text, facts};
  XML_SetUserData(s.parser, &s);
  XML_SetReturnNSTriplet(s.parser, 1);
  XML_SetStartElementHandler(s.parser, on_start);
  XML_SetProcessingInstructionHandler(s.parser, on_instruction);
  XML_SetStartDoctypeDeclHandler(s.parser, on_doctype);
  XML_SetParamEntityParsing(s.parser, XML_PARAM_ENTITY_PARSING_NEVER);
  std::size_t at = 0;
  do {
    const std::size_t len = std::min(kChunk, text.size() - at);
    const bool last = at + len == text.size();
    if (XML_Parse(s.parser, text.data() + at, static_cast<int>(len), last ? 1 : 0) !=
        XML_STATUS_OK) {
      if (s.out_of_memory) throw std::bad_alloc();
      if (s.dtd) not_xml(s.dtd_line, "a document type declaration (DTD) is not allowed");
      const XML_Error code = XML_GetErrorCode(s.parser);
      if (code == XML_ERROR_NO_MEMORY) throw std::bad_alloc();
      not_xml(static_cast<unsigned long>(XML_GetCurrentLineNumber(s.parser)),
              XML_ErrorString(code));
    }
    at += len;
  } while (at < text.size());
  return facts;
}

}  // namespace urdf_xml
}  // namespace mr
