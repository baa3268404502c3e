#include "msa/io/npy.hpp"

#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace msa::io {

namespace {

std::string python_string(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\\' || c == '\'') {
      out += '\\';
    }
    out += c;
  }
  return out + "'";
}

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int k = 0; k < bytes; ++k) {
    out += static_cast<char>((value >> (8 * k)) & 0xff);
  }
}

}  // namespace

std::string npy_header(const std::vector<std::pair<std::string, std::string>>& fields,
                       const std::vector<std::size_t>& shape, int shape_width) {
  std::string descr;
  bool ascii = true;
  if (fields.size() == 1 && fields.front().first.empty()) {
    descr = python_string(fields.front().second);
  } else {
    descr = "[";
    for (const auto& [name, type] : fields) {
      for (unsigned char c : name) {
        ascii = ascii && c < 0x80;
      }
      descr += (descr.size() > 1 ? ", " : "") + std::string("(") + python_string(name) + ", " +
               python_string(type) + ")";
    }
    descr += "]";
  }
  std::string dimensions = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    char number[32];
    std::snprintf(number, sizeof(number), "%*zu", k == 0 ? shape_width : 0, shape[k]);
    dimensions += std::string(number) + (shape.size() == 1 || k + 1 < shape.size() ? "," : "");
  }
  dimensions += ")";
  std::string dict =
      "{'descr': " + descr + ", 'fortran_order': False, 'shape': " + dimensions + ", }";
  const bool version1 = ascii && dict.size() < 65000;
  const std::size_t prefix = version1 ? 10 : 12;  // magic (6), version (2), length (2 or 4)
  dict.append((64 - (prefix + dict.size() + 1) % 64) % 64, ' ');
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += static_cast<char>(version1 ? 1 : 3);
  out += '\0';
  put_le(out, dict.size(), version1 ? 2 : 4);
  return out + dict;
}

std::string npy_doubles(const std::vector<double>& values, const std::vector<std::size_t>& shape) {
  std::string out = npy_header({{"", "<f8"}}, shape);
  const std::size_t start = out.size();
  out.resize(start + 8 * values.size());
  std::memcpy(out.data() + start, values.data(), 8 * values.size());  // little-endian hosts
  return out;
}

std::string npy_int8(const std::vector<signed char>& values,
                     const std::vector<std::size_t>& shape) {
  std::string out = npy_header({{"", "|i1"}}, shape);
  out.append(reinterpret_cast<const char*>(values.data()), values.size());
  return out;
}

std::string npz_archive(const std::vector<std::pair<std::string, std::string>>& members) {
  // ZIP (APPNOTE 6.3): a local header and the data per member, then the central directory.
  // ZIP64 is not written: a member or the archive beyond 4 GiB is refused.
  std::string out, directory;
  for (const auto& member : members) {
    // (Named references, not a structured binding: C++17 lambdas cannot capture bindings.)
    const std::string& data = member.second;
    const std::string name = member.first + ".npy";
    if (data.size() >= 0xffffffffu || out.size() >= 0xffffffffu) {
      throw std::length_error("a .npz member beyond 4 GiB");
    }
    const std::uint32_t crc = static_cast<std::uint32_t>(
        ::crc32(::crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(data.data()),
                static_cast<uInt>(data.size())));
    const std::uint64_t offset = out.size();
    const auto common = [&](std::string& record) {
      put_le(record, 20, 2);            // version needed to extract: 2.0
      put_le(record, 0, 2);             // flags
      put_le(record, 0, 2);             // method: stored
      put_le(record, 0, 2);             // time
      put_le(record, (1 << 5) | 1, 2);  // date: 1980-01-01
      put_le(record, crc, 4);
      put_le(record, data.size(), 4);  // compressed size
      put_le(record, data.size(), 4);  // uncompressed size
      put_le(record, name.size(), 2);
      put_le(record, 0, 2);  // extra field length
    };
    put_le(out, 0x04034b50, 4);
    common(out);
    out += name;
    out += data;
    put_le(directory, 0x02014b50, 4);
    put_le(directory, 20, 2);  // version made by
    common(directory);
    put_le(directory, 0, 2);  // comment length
    put_le(directory, 0, 2);  // disk number
    put_le(directory, 0, 2);  // internal attributes
    put_le(directory, 0, 4);  // external attributes
    put_le(directory, offset, 4);
    directory += name;
  }
  const std::uint64_t directory_offset = out.size();
  out += directory;
  put_le(out, 0x06054b50, 4);
  put_le(out, 0, 2);
  put_le(out, 0, 2);
  put_le(out, members.size(), 2);
  put_le(out, members.size(), 2);
  put_le(out, directory.size(), 4);
  put_le(out, directory_offset, 4);
  put_le(out, 0, 2);
  return out;
}

}  // namespace msa::io
