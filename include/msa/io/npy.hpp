#pragma once
/// @file
/// NumPy's file formats, written without NumPy: .npy (one array: a header that is a Python dict
/// literal, then the raw little-endian data) and .npz (a zip archive of .npy files, stored
/// uncompressed), as numpy.load reads them (numpy's format.py: NEP 1, versions 1.0 and 3.0).

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace msa::io {

/// The header of a .npy file: `fields` are (name, type) pairs of a structured record ('<f8',
/// '|i1', ...), or one pair with an empty name for a plain array of that type; `shape` its
/// dimensions. With `shape_width` > 0 the first dimension is padded to that many characters, so
/// that a streamed file can rewrite it in place once the row count is known. Version 1.0 when
/// the header is ASCII, else 3.0 (UTF-8 names); the data start on a 64-byte boundary.
std::string npy_header(const std::vector<std::pair<std::string, std::string>>& fields,
                       const std::vector<std::size_t>& shape, int shape_width = 0);

/// A .npz archive of (member name without ".npy", complete .npy bytes) entries, uncompressed
/// (ZIP "stored" with CRC-32 from zlib).
std::string npz_archive(const std::vector<std::pair<std::string, std::string>>& members);

/// A .npy file of float64 values with the given shape (C order).
std::string npy_doubles(const std::vector<double>& values, const std::vector<std::size_t>& shape);

/// A .npy file of int8 values with the given shape (C order).
std::string npy_int8(const std::vector<signed char>& values, const std::vector<std::size_t>& shape);

}  // namespace msa::io
