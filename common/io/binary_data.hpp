#pragma once
/// @file binary_data.hpp
/// Bytes to numbers and back for the binary encodings of the mesh formats:
/// base64 (RFC 4648, §4 alphabet, '=' padding), zlib streams (RFC 1950,
/// through Debian's zlib), and fixed-size integers and IEEE reals of either
/// byte order.

#include <zlib.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <utility>
#include <stdexcept>
#include <string>
#include <vector>

namespace pillow::io {

using Bytes = std::vector<unsigned char>;

inline std::string base64_encode(const unsigned char* data, std::size_t n) {
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b = (std::uint32_t{data[i]} << 16) | (i + 1 < n ? std::uint32_t{data[i + 1]} << 8 : 0) | (i + 2 < n ? data[i + 2] : 0);
    out += alphabet[(b >> 18) & 63];
    out += alphabet[(b >> 12) & 63];
    out += i + 1 < n ? alphabet[(b >> 6) & 63] : '=';
    out += i + 2 < n ? alphabet[b & 63] : '=';
  }
  return out;
}
inline std::string base64_encode(const Bytes& b) { return base64_encode(b.data(), b.size()); }

/// Base64 written to a stream as the bytes arrive (RFC 4648), so that a
/// large array is never held twice in memory; finish() writes the padding.
class Base64Writer {
 public:
  explicit Base64Writer(std::ostream& out) : out_(out) {}
  void put(const unsigned char* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      pending_[have_++] = p[i];
      if (have_ == 3) emit();
    }
  }
  template <class T>
  void put_little_endian(T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if constexpr (std::endian::native != std::endian::little)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    put(b, sizeof(T));
  }
  void finish() {
    if (have_) emit();
  }

 private:
  void emit() {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const std::uint32_t b = (std::uint32_t{pending_[0]} << 16) | (have_ > 1 ? std::uint32_t{pending_[1]} << 8 : 0) | (have_ > 2 ? pending_[2] : 0);
    const char c[4] = {alphabet[(b >> 18) & 63], alphabet[(b >> 12) & 63], have_ > 1 ? alphabet[(b >> 6) & 63] : '=', have_ > 2 ? alphabet[b & 63] : '='};
    out_.write(c, 4);
    have_ = 0;
  }
  std::ostream& out_;
  unsigned char pending_[3] = {0, 0, 0};
  int have_ = 0;
};

/// Write the bytes of a value in big-endian order (VTK legacy binary).
template <class T>
void write_big_endian(std::ostream& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if constexpr (std::endian::native != std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.write(reinterpret_cast<const char*>(b), sizeof(T));
}

/// Decode base64, skipping whitespace. Padding may occur inside the text
/// (VTK encodes a header and its data as two streams one after the other).
/// @throws std::invalid_argument on a character outside the alphabet.
inline Bytes base64_decode(const std::string& text) {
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

/// zlib-compress (default level).
inline Bytes zlib_compress(const unsigned char* data, std::size_t n) {
  uLongf size = compressBound(static_cast<uLong>(n));
  Bytes out(size);
  if (compress(out.data(), &size, data, static_cast<uLong>(n)) != Z_OK) throw std::runtime_error("zlib compression failed");
  out.resize(size);
  return out;
}

/// Inflate a zlib stream whose uncompressed size is known.
/// @throws std::invalid_argument when the stream is corrupt or of another size.
inline Bytes zlib_uncompress(const unsigned char* data, std::size_t n, std::size_t expected) {
  Bytes out(expected);
  uLongf size = static_cast<uLongf>(expected);
  const int rc = uncompress(out.data(), &size, data, static_cast<uLong>(n));
  if (rc != Z_OK || size != expected) throw std::invalid_argument("a zlib block does not inflate to its announced " + std::to_string(expected) + " bytes");
  return out;
}

/// The numeric types the formats name, with their size and kind.
struct NumberType {
  int size = 0;  ///< bytes
  enum Kind { Signed, Unsigned, Real } kind = Signed;
};

/// Read the k-th value of type t from raw bytes of the given byte order.
inline double decode_number(const unsigned char* p, NumberType t, bool big_endian) {
  unsigned char b[8];
  for (int i = 0; i < t.size; ++i) b[i] = big_endian == (std::endian::native == std::endian::big) ? p[i] : p[t.size - 1 - i];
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
        case 1: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
        case 2: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
        case 4: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
        default: { std::int64_t v; std::memcpy(&v, b, 8); return static_cast<double>(v); }
      }
    case NumberType::Unsigned:
      switch (t.size) {
        case 1: return b[0];
        case 2: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
        case 4: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
        default: { std::uint64_t v; std::memcpy(&v, b, 8); return static_cast<double>(v); }
      }
  }
  return 0;
}

/// An unsigned integer of `size` bytes (a size header), exactly: no detour
/// through double, so a header of 2^64 - 1 is read as such, not by an
/// undefined conversion.
inline std::uint64_t decode_unsigned(const unsigned char* p, int size, bool big_endian) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= std::uint64_t{p[big_endian ? size - 1 - i : i]} << (8 * i);
  return v;
}

/// Decode n values of type t from bytes; @throws when there are too few.
inline std::vector<double> decode_numbers(const unsigned char* p, std::size_t available, std::size_t n, NumberType t, bool big_endian) {
  if (n > available / static_cast<std::size_t>(t.size)) throw std::invalid_argument(std::to_string(n) + " values announced, " + std::to_string(available) + " bytes present");
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = decode_number(p + k * static_cast<std::size_t>(t.size), t, big_endian);
  return v;
}

/// Append the bytes of a value in little-endian order.
template <class T>
void append_little_endian(Bytes& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(b[std::endian::native == std::endian::little ? i : sizeof(T) - 1 - i]);
}
/// Append the bytes of a value in big-endian order (VTK legacy binary).
template <class T>
void append_big_endian(Bytes& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(b[std::endian::native == std::endian::big ? i : sizeof(T) - 1 - i]);
}

}  // namespace pillow::io
