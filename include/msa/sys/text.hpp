#pragma once
/// @file
/// Text that crosses the program's boundary: input echoed in messages, names written to JSON, CSV
/// headers and pictures. Input may hold anything (terminal escapes, NUL, invalid UTF-8, megabytes
/// on one line); what the program prints of it is bounded and escaped (docs/reliability.md).

#include <cstddef>
#include <string>
#include <string_view>

namespace msa::sys {

/// Whether `text` is well-formed UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
bool is_valid_utf8(std::string_view text);

/// Valid UTF-8 without control characters (C0, DEL, C1, bidirectional and line-separator
/// controls): what escaped() leaves as it is. Names from input files must be this.
bool is_printable_text(std::string_view text);

/// `text` for a message: control characters and bytes that are not valid UTF-8 escaped as \xNN
/// (\n, \t, \r as themselves escaped), and cut after `max_characters` characters with
/// "...(N bytes)". Printable UTF-8 is kept as it is.
std::string escaped(std::string_view text, std::size_t max_characters = 60);

/// escaped(text) between single quotes: the form every message uses for a value it echoes.
std::string quoted(std::string_view text, std::size_t max_characters = 60);

}  // namespace msa::sys
