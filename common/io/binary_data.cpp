/// @file binary_data.cpp
/// Base64, zlib and binary numbers (binary_data.hpp).

#include "binary_data.hpp"

namespace pillow::io {

std::string base64_encode(const unsigned char* data, std::size_t n) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b = (std::uint32_t{data[i]} << 16) | (i + 1 < n ? std::uint32_t{data[i + 1]} << 8 : 0) |
                            (i + 2 < n ? data[i + 2] : 0);
    out += alphabet[(b >> 18) & 63];
    out += alphabet[(b >> 12) & 63];
    out += i + 1 < n ? alphabet[(b >> 6) & 63] : '=';
    out += i + 2 < n ? alphabet[b & 63] : '=';
  }
  return out;
}

std::string base64_encode(const Bytes& b) { return base64_encode(b.data(), b.size()); }

Bytes base64_decode(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  Bytes out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t acc = 0;
  int have = 0;  // sextets in acc of the current group
  int pad = 0;
  auto flush = [&] {  // end of a group of 4 characters (with `pad` of them '=')
    for (int k = 0; k < 3 - pad; ++k) out.push_back(static_cast<unsigned char>((acc >> (16 - 8 * k)) & 0xff));
    acc = 0;
    have = 0;
    pad = 0;
  };
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') {
      acc <<= 6;
      ++have;
      ++pad;
    } else {
      const int v = value(c);
      if (v < 0 || pad) throw std::invalid_argument(std::string("invalid base64 character '") + c + "'");
      acc = (acc << 6) | static_cast<std::uint32_t>(v);
      ++have;
    }
    if (have == 4) flush();
  }
  if (have) throw std::invalid_argument("base64 text ends inside a group of four characters");
  return out;
}

Bytes zlib_compress(const unsigned char* data, std::size_t n) {
  uLongf size = compressBound(static_cast<uLong>(n));
  Bytes out(size);
  if (compress(out.data(), &size, data, static_cast<uLong>(n)) != Z_OK)
    throw std::runtime_error("zlib compression failed");
  out.resize(size);
  return out;
}

Bytes zlib_compress(const unsigned char* data, std::size_t n, int level) {
  uLongf size = compressBound(static_cast<uLong>(n));
  Bytes out(size);
  if (compress2(out.data(), &size, data, static_cast<uLong>(n), level) != Z_OK)
    throw std::runtime_error("zlib compression failed");
  out.resize(size);
  return out;
}

void ZlibBlockWriter::flush() {
  if (block_.empty()) return;
  compressed_.push_back(zlib_compress(block_.data(), block_.size(), kLevel));
  last_ = block_.size();
  block_.clear();
}

Bytes ZlibBlockWriter::finish() {
  flush();
  Bytes out;
  append_little_endian<std::uint64_t>(out, compressed_.size());
  append_little_endian<std::uint64_t>(out, kBlockSize);
  append_little_endian<std::uint64_t>(out, compressed_.empty() ? 0 : last_);
  std::size_t total = out.size() + 8 * compressed_.size();
  for (const Bytes& b : compressed_) {
    append_little_endian<std::uint64_t>(out, b.size());
    total += b.size();
  }
  out.reserve(total);
  for (const Bytes& b : compressed_) out.insert(out.end(), b.begin(), b.end());
  compressed_.clear();
  last_ = 0;
  return out;
}

Bytes zlib_uncompress(const unsigned char* data, std::size_t n, std::size_t expected) {
  Bytes out(expected);
  uLongf size = static_cast<uLongf>(expected);
  const int rc = uncompress(out.data(), &size, data, static_cast<uLong>(n));
  if (rc != Z_OK || size != expected)
    throw std::invalid_argument("a zlib block does not inflate to its announced " + std::to_string(expected) +
                                " bytes");
  return out;
}

double decode_number(const unsigned char* p, NumberType t, bool big_endian) {
  unsigned char b[8];
  for (int i = 0; i < t.size; ++i)
    b[i] = big_endian == (std::endian::native == std::endian::big) ? p[i] : p[t.size - 1 - i];
  switch (t.kind) {
    case NumberType::Real:
      if (t.size == 4) {
        float f;
        std::memcpy(&f, b, 4);
        return f;
      } else {
        double d;
        std::memcpy(&d, b, 8);
        return d;
      }
    case NumberType::Signed:
      switch (t.size) {
        case 1: {
          std::int8_t v;
          std::memcpy(&v, b, 1);
          return v;
        }
        case 2: {
          std::int16_t v;
          std::memcpy(&v, b, 2);
          return v;
        }
        case 4: {
          std::int32_t v;
          std::memcpy(&v, b, 4);
          return v;
        }
        default: {
          std::int64_t v;
          std::memcpy(&v, b, 8);
          return static_cast<double>(v);
        }
      }
    case NumberType::Unsigned:
      switch (t.size) {
        case 1:
          return b[0];
        case 2: {
          std::uint16_t v;
          std::memcpy(&v, b, 2);
          return v;
        }
        case 4: {
          std::uint32_t v;
          std::memcpy(&v, b, 4);
          return v;
        }
        default: {
          std::uint64_t v;
          std::memcpy(&v, b, 8);
          return static_cast<double>(v);
        }
      }
  }
  return 0;
}

std::uint64_t decode_unsigned(const unsigned char* p, int size, bool big_endian) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= std::uint64_t{p[big_endian ? size - 1 - i : i]} << (8 * i);
  return v;
}

std::vector<double> decode_numbers(const unsigned char* p, std::size_t available, std::size_t n, NumberType t,
                                   bool big_endian) {
  if (n > available / static_cast<std::size_t>(t.size))
    throw std::invalid_argument(std::to_string(n) + " values announced, " + std::to_string(available) +
                                " bytes present");
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = decode_number(p + k * static_cast<std::size_t>(t.size), t, big_endian);
  return v;
}

}  // namespace pillow::io
