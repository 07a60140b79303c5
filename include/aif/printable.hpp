// Text as aif prints it back to a terminal or a log: whatever the user typed (a key, a value, a
// label, a file name) comes out on one line and can drive no terminal. Control characters are
// escaped (a newline as \n, a tab as \t, ESC as \x1b, NUL as \x00, DEL as \x7f), as are the C1
// controls (U+0080 to U+009F, which some terminals obey too) and bytes that are not UTF-8;
// valid UTF-8 ("é", "→") is kept. Text longer than `limit` bytes is cut in the middle with
// " … ", keeping its start (where) and its end (what was expected). Every error message goes
// through here: InputError and IoError apply it to the message they are given.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace aif {

inline constexpr size_t kMessageLimit = 1000;  // bytes of a printed message, before " … " cuts it

namespace printable_detail {

// The length of the well-formed UTF-8 sequence at s[i] (2 to 4 bytes, no overlong form, no
// surrogate, not past U+10FFFF, not a C1 control), or 0.
inline size_t utf8_sequence(std::string_view s, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c == 0xE0) n = 3, lo = 0xA0;
  else if (c == 0xED) n = 3, hi = 0x9F;
  else if (c >= 0xE1 && c <= 0xEF) n = 3;
  else if (c == 0xF0) n = 4, lo = 0x90;
  else if (c == 0xF4) n = 4, hi = 0x8F;
  else if (c >= 0xF1 && c <= 0xF3) n = 4;
  if (n == 0 || i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  if (c == 0xC2 && byte(i + 1) <= 0x9F) return 0;  // U+0080..U+009F: C1 controls
  return n;
}

// Appends the printed form of the character at s[i] to `out` (when not null) and returns the
// index after it; `width` gets the printed form's length.
inline size_t print_unit(std::string_view s, size_t i, std::string* out, size_t& width) {
  static constexpr char kHex[] = "0123456789abcdef";
  const unsigned char c = static_cast<unsigned char>(s[i]);
  if (c >= 0x20 && c < 0x7F) {
    width = 1;
    if (out) *out += static_cast<char>(c);
    return i + 1;
  }
  if (const size_t n = c >= 0x80 ? utf8_sequence(s, i) : 0) {
    width = n;
    if (out) out->append(s.substr(i, n));
    return i + n;
  }
  const char* named = c == '\n' ? "\\n" : c == '\t' ? "\\t" : c == '\r' ? "\\r" : nullptr;
  width = named ? 2 : 4;
  if (out) {
    if (named) {
      *out += named;
    } else {
      (*out += "\\x") += kHex[c >> 4];
      *out += kHex[c & 15];
    }
  }
  return i + 1;
}

}  // namespace printable_detail

inline std::string printable(std::string_view s, size_t limit = kMessageLimit) {
  using printable_detail::print_unit;
  size_t total = 0, width = 0;
  for (size_t i = 0; i < s.size();) {
    i = print_unit(s, i, nullptr, width);
    total += width;
  }
  std::string out;
  if (total <= limit) {
    out.reserve(total);
    for (size_t i = 0; i < s.size();) i = print_unit(s, i, &out, width);
    return out;
  }
  // Cut between characters: the first two thirds of the limit, " … ", the last third.
  const size_t head = limit * 2 / 3, tail = limit - head;
  size_t i = 0, printed = 0;
  while (i < s.size()) {
    const size_t next = print_unit(s, i, nullptr, width);
    if (printed + width > head) break;
    print_unit(s, i, &out, width);
    printed += width;
    i = next;
  }
  out += " … ";
  while (i < s.size() && total - printed > tail) {
    i = print_unit(s, i, nullptr, width);
    printed += width;
  }
  while (i < s.size()) i = print_unit(s, i, &out, width);
  return out;
}

}  // namespace aif
