// UTF-8 validation with Rust's wording (private to the library: both backends' bodies include
// it, so that a string the crate would refuse is refused by the C++ API first, with the same
// description).
#ifndef MODERN_ROBOTICS_DETAIL_UTF8_HPP
#define MODERN_ROBOTICS_DETAIL_UTF8_HPP

#include <cstddef>
#include <string>

namespace mr::detail {

/// The first invalid UTF-8 in `text` as Rust's `Utf8Error` describes it (`invalid utf-8
/// sequence of N bytes from index I`, `incomplete utf-8 byte sequence from index I`), or ""
/// for valid UTF-8: a file is text in UTF-8, checked before it is parsed, as the Rust
/// importer reads it.
inline std::string utf8_error(const std::string& text) {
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

}  // namespace mr::detail

#endif  // MODERN_ROBOTICS_DETAIL_UTF8_HPP
