#include "msa/sys/text.hpp"

#include <cstdio>

namespace msa::sys {

namespace {

// Length of the well-formed UTF-8 sequence starting at text[i], or 0 if there is none
// (Unicode 15, table 3-7: the ranges of valid second bytes exclude overlong forms and surrogates).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) {
    return 1;
  }
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    low = b0 == 0xE0 ? 0xA0 : 0x80;
    high = b0 == 0xED ? 0x9F : 0xBF;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    low = b0 == 0xF0 ? 0x90 : 0x80;
    high = b0 == 0xF4 ? 0x8F : 0xBF;
  } else {
    return 0;
  }
  if (i + length > text.size()) {
    return 0;
  }
  if (byte(i + 1) < low || byte(i + 1) > high) {
    return 0;
  }
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) {
      return 0;
    }
  }
  return length;
}

// U+2028, U+2029 (line and paragraph separators), U+202A..U+202E and U+2066..U+2069 (bidirectional
// embeddings, overrides and isolates): they can make a terminal show text other than what it is.
bool is_format_control(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  if (byte(i) != 0xE2 || (byte(i + 1) != 0x80 && byte(i + 1) != 0x81)) {
    return false;
  }
  // 0xE2 0x80..0x81 0x80..0xBF encodes U+2000..U+207F: code is the offset from U+2000.
  const unsigned code = (static_cast<unsigned>(byte(i + 1) & 0x3F) << 6) | (byte(i + 2) & 0x3F);
  return (code >= 0x28 && code <= 0x2E) || (code >= 0x66 && code <= 0x69);
}

}  // namespace

bool is_printable_text(std::string_view text) {
  return escaped(text, text.size() + 1) == text;
}

bool is_valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_sequence_length(text, i);
    if (length == 0) {
      return false;
    }
    i += length;
  }
  return true;
}

std::string escaped(std::string_view text, std::size_t max_characters) {
  std::string out;
  std::size_t characters = 0;
  std::size_t i = 0;
  for (; i < text.size() && characters < max_characters; ++characters) {
    const std::size_t length = utf8_sequence_length(text, i);
    const unsigned char b = static_cast<unsigned char>(text[i]);
    // C0 controls, DEL and the C1 controls (U+0080..U+009F, 0xC2 0x80..0x9F) could drive a
    // terminal: escaped like invalid bytes.
    const bool control = length == 1 ? (b < 0x20 || b == 0x7F)
                                     : (length == 2 && b == 0xC2 &&
                                        static_cast<unsigned char>(text[i + 1]) < 0xA0) ||
                                           (length == 3 && is_format_control(text, i));
    if (length == 0 || control) {
      char buffer[8];
      if (b == '\n') {
        out += "\\n";
      } else if (b == '\t') {
        out += "\\t";
      } else if (b == '\r') {
        out += "\\r";
      } else {
        std::snprintf(buffer, sizeof(buffer), "\\x%02X", static_cast<unsigned>(b));
        out += buffer;
      }
      ++i;  // an escaped sequence is taken byte by byte
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  if (i < text.size()) {
    out += "...(" + std::to_string(text.size()) + " bytes)";
  }
  return out;
}

std::string quoted(std::string_view text, std::size_t max_characters) {
  return "'" + escaped(text, max_characters) + "'";
}

}  // namespace msa::sys
