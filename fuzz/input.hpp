// The byte decoder both fuzz harnesses read their inputs with (fuzz/README.md, "The byte
// format"): mr_fuzz.cpp (fuzz_capi, fuzz_diff) and robot_fuzz.cpp (fuzz_robot,
// fuzz_robot_diff). One algorithm, parametrised by the table of special values each harness
// passes in (and, for count(), its table of listed counts), so that every committed input of
// fuzz/regressions/ decodes to what it decoded to when it was found.
#ifndef MR_FUZZ_INPUT_HPP
#define MR_FUZZ_INPUT_HPP

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace mr_fuzz {

/// The byte stream of one input: reads past the end give zeros (so a short input means
/// exact shapes and the value 0).
class Input {
 public:
  /// Reads the n bytes at p; value() maps the bytes 0x00-0x1f onto `special`.
  template <std::size_t N>
  Input(const uint8_t* p, std::size_t n, const double (&special)[N])
      : p_(p), n_(n), special_(special), n_special_(N) {}

  /// The next byte (0 past the end).
  uint8_t u8() { return i_ < n_ ? p_[i_++] : 0; }

  /// The next 8 bytes as a little-endian 64-bit word.
  uint64_t raw64() {
    uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= uint64_t(u8()) << (8 * k);
    return v;
  }

  /// A double: 0x00-0x1f a special value (the byte modulo the table's length), 0x20-0xef
  /// (t - 0x88) / 16, 0xf0-0xff the next 8 bytes as an IEEE bit pattern (little-endian).
  double value() {
    const uint8_t t = u8();
    if (t >= 0xF0) {
      const uint64_t b = raw64();
      double d;
      std::memcpy(&d, &b, sizeof d);
      return d;
    }
    if (t < 0x20) return special_[t % n_special_];
    return (int(t) - 0x88) / 16.0;
  }

  /// A count: 0x00-0xdf t % 8, 0xe0-0xef an entry of `listed` ((t - 0xe0) modulo its
  /// length), 0xf0-0xff the next 8 bytes.
  template <std::size_t N>
  uint64_t count(const uint64_t (&listed)[N]) {
    const uint8_t t = u8();
    if (t >= 0xF0) return raw64();
    if (t >= 0xE0) return listed[(t - 0xE0) % N];
    return t % 8;
  }

  /// A name: a length byte (modulo 24), then that many bytes, a NUL byte read as 'a'.
  std::string name() {
    const std::size_t len = u8() % 24;
    std::string s;
    for (std::size_t k = 0; k < len; ++k) {
      const char c = char(u8());
      s.push_back(c == 0 ? 'a' : c);
    }
    return s;
  }

  /// The rest of the input as a string, up to its first NUL byte (what a NUL-terminated C
  /// string holds); nothing is left to read afterwards.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(p_ + i_), n_ - i_);
    i_ = n_;
    const auto nul = s.find('\0');
    if (nul != std::string::npos) s.resize(nul);
    return s;
  }

 private:
  const uint8_t* p_;
  std::size_t n_;
  std::size_t i_ = 0;
  const double* special_;
  std::size_t n_special_;
};

}  // namespace mr_fuzz

#endif  // MR_FUZZ_INPUT_HPP
