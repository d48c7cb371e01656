#pragma once
/// @file binary_data.hpp
/// Bytes to numbers and back for the binary encodings of the mesh formats:
/// base64 (RFC 4648, §4 alphabet, '=' padding), zlib streams (RFC 1950,
/// through Debian's zlib), and fixed-size integers and IEEE reals of either
/// byte order.

#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pillow::io {

using Bytes = std::vector<unsigned char>;

std::string base64_encode(const unsigned char* data, std::size_t n);
std::string base64_encode(const Bytes& b);

/// The bytes of a value in little-endian order.
template <class T>
std::array<unsigned char, sizeof(T)> little_endian_bytes(T value) {
  std::array<unsigned char, sizeof(T)> b;
  std::memcpy(b.data(), &value, sizeof(T));
  if constexpr (std::endian::native != std::endian::little)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  return b;
}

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
    const auto b = little_endian_bytes(value);
    put(b.data(), b.size());
  }
  void finish() {
    if (have_) emit();
  }

 private:
  void emit() {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const std::uint32_t b = (std::uint32_t{pending_[0]} << 16) | (have_ > 1 ? std::uint32_t{pending_[1]} << 8 : 0) |
                            (have_ > 2 ? pending_[2] : 0);
    const char c[4] = {alphabet[(b >> 18) & 63], alphabet[(b >> 12) & 63], have_ > 1 ? alphabet[(b >> 6) & 63] : '=',
                       have_ > 2 ? alphabet[b & 63] : '='};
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
Bytes base64_decode(const std::string& text);

/// zlib-compress (default level).
Bytes zlib_compress(const unsigned char* data, std::size_t n);

/// zlib-compress at `level` (1 fastest .. 9 smallest).
Bytes zlib_compress(const unsigned char* data, std::size_t n, int level);

/// One array as VTK's vtkZLibDataCompressor stores it in a `.vtu` file's
/// appended data with header_type UInt64 (VTK file formats, "XML File
/// Formats", compressed data): the number of blocks, the uncompressed block
/// size, the uncompressed size of the last block, each block's compressed
/// size, then the compressed blocks. Values arrive one at a time; each full
/// block is compressed as soon as it is full, so the uncompressed array is
/// never held whole.
class ZlibBlockWriter {
 public:
  static constexpr std::size_t kBlockSize = 32768;  ///< VTK's default block size
  /// zlib level 1 (fastest): against level 6 on the 36^3 ball of bench/check_benchmark.cpp it
  /// writes 4.1 times faster (108 against 439 ms) for a file 7 % larger (3.40 against 3.19 MB).
  static constexpr int kLevel = 1;

  template <class T>
  void put_little_endian(T value) {
    const auto b = little_endian_bytes(value);
    std::size_t i = 0;
    while (i < b.size()) {  // a value may straddle two blocks
      const std::size_t n = std::min(b.size() - i, kBlockSize - block_.size());
      block_.insert(block_.end(), b.begin() + static_cast<std::ptrdiff_t>(i),
                    b.begin() + static_cast<std::ptrdiff_t>(i + n));
      i += n;
      if (block_.size() == kBlockSize) flush();
    }
  }
  /// The header and the compressed blocks. @post the writer is empty.
  Bytes finish();

 private:
  void flush();
  Bytes block_;
  std::vector<Bytes> compressed_;
  std::uint64_t last_ = 0;  ///< uncompressed size of the last block flushed
};

/// One array of a `.vtu` file's raw (uncompressed) appended data, streamed
/// to `out` as the values arrive (VTK file formats, "XML File Formats",
/// appended data: a UInt64 byte count, then the bytes), through a buffer of
/// kBufferSize bytes, so that the array is never held whole.
/// @pre `bytes` is the number of bytes the values put will take.
class RawArrayWriter {
 public:
  static constexpr std::size_t kBufferSize = std::size_t{1} << 16;
  RawArrayWriter(std::ostream& out, std::uint64_t bytes) : out_(out), buffer_(kBufferSize), announced_(bytes) {
    put_little_endian<std::uint64_t>(bytes);
    put_ = 0;  // the count itself is not the array's
  }
  template <class T>
  void put_little_endian(T value) {
    if (used_ + sizeof(T) > kBufferSize) flush();
    const auto b = little_endian_bytes(value);
    std::memcpy(buffer_.data() + used_, b.data(), sizeof(T));
    used_ += sizeof(T);
    put_ += sizeof(T);
  }
  /// Write what is buffered. @post the array is complete on the stream.
  /// @throws std::logic_error when the values put are not the bytes announced (a corrupt file otherwise).
  void finish() {
    flush();
    if (put_ != announced_)
      throw std::logic_error("raw .vtu array: " + std::to_string(put_) + " bytes written, " +
                             std::to_string(announced_) + " announced");
  }

 private:
  void flush() {
    out_.write(reinterpret_cast<const char*>(buffer_.data()), static_cast<std::streamsize>(used_));
    used_ = 0;
  }
  std::ostream& out_;
  Bytes buffer_;
  std::size_t used_ = 0;
  std::uint64_t announced_ = 0, put_ = 0;
};

/// Inflate a zlib stream whose uncompressed size is known.
/// @throws std::invalid_argument when the stream is corrupt or of another size.
Bytes zlib_uncompress(const unsigned char* data, std::size_t n, std::size_t expected);

/// The numeric types the formats name, with their size and kind.
struct NumberType {
  int size = 0;  ///< bytes
  enum Kind { Signed, Unsigned, Real } kind = Signed;
};

/// Read the k-th value of type t from raw bytes of the given byte order.
double decode_number(const unsigned char* p, NumberType t, bool big_endian);

/// An unsigned integer of `size` bytes (a size header), exactly: no detour
/// through double, so a header of 2^64 - 1 is read as such, not by an
/// undefined conversion.
std::uint64_t decode_unsigned(const unsigned char* p, int size, bool big_endian);

/// Decode n values of type t from bytes; @throws when there are too few.
std::vector<double> decode_numbers(const unsigned char* p, std::size_t available, std::size_t n, NumberType t,
                                   bool big_endian);

/// Append the bytes of a value in little-endian order.
template <class T>
void append_little_endian(Bytes& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(b[std::endian::native == std::endian::little ? i : sizeof(T) - 1 - i]);
}
/// Append the bytes of a value in big-endian order (VTK legacy binary).
template <class T>
void append_big_endian(Bytes& out, T value) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(b[std::endian::native == std::endian::big ? i : sizeof(T) - 1 - i]);
}

}  // namespace pillow::io
