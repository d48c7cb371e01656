// io/binary_data.hpp: base64 (RFC 4648 vectors) and zlib.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;


TEST_CASE("base64: RFC 4648 vectors and two streams one after the other") {
  const std::string s = "foobar";
  CHECK(io::base64_encode(reinterpret_cast<const unsigned char*>(s.data()), 1) == "Zg==");
  CHECK(io::base64_encode(reinterpret_cast<const unsigned char*>(s.data()), 5) == "Zm9vYmE=");
  CHECK(io::base64_encode(reinterpret_cast<const unsigned char*>(s.data()), 6) == "Zm9vYmFy");
  const io::Bytes two = io::base64_decode("Zg==Zm9vYmE=");
  CHECK(std::string(two.begin(), two.end()) == "ffooba");
  const io::Bytes z = io::zlib_compress(reinterpret_cast<const unsigned char*>(s.data()), s.size());
  const io::Bytes back = io::zlib_uncompress(z.data(), z.size(), s.size());
  CHECK(std::string(back.begin(), back.end()) == s);
}

TEST_CASE("ZlibBlockWriter: VTK's block layout, 32 KiB blocks, each inflating to its part of the array") {
  io::ZlibBlockWriter w;
  const std::size_t n = 10000;  // 80 000 bytes: blocks of 32 768, 32 768 and 14 464
  for (std::size_t k = 0; k < n; ++k) w.put_little_endian<double>(0.5 * static_cast<double>(k));
  const io::Bytes out = w.finish();
  auto u64 = [&](std::size_t at) { return io::decode_unsigned(out.data() + at, 8, false); };
  REQUIRE(out.size() > 48);
  CHECK(u64(0) == 3);
  CHECK(u64(8) == 32768);
  CHECK(u64(16) == 80000 - 2 * 32768);
  std::size_t at = 48;
  io::Bytes whole;
  for (int b = 0; b < 3; ++b) {
    const std::size_t size = u64(24 + 8 * static_cast<std::size_t>(b));
    const std::size_t expect = b < 2 ? 32768 : 80000 - 2 * 32768;
    const io::Bytes part = io::zlib_uncompress(out.data() + at, size, expect);
    whole.insert(whole.end(), part.begin(), part.end());
    at += size;
  }
  CHECK(at == out.size());
  const std::vector<double> v = io::decode_numbers(whole.data(), whole.size(), n, {8, io::NumberType::Real}, false);
  for (std::size_t k = 0; k < n; k += 997) CHECK(v[k] == 0.5 * static_cast<double>(k));
  // Empty: no blocks.
  io::ZlibBlockWriter empty;
  const io::Bytes e = empty.finish();
  CHECK(e.size() == 24);
  CHECK(io::decode_unsigned(e.data(), 8, false) == 0);
}

TEST_CASE("ZlibBlockWriter: a value straddling two blocks is split between them, byte for byte") {
  io::ZlibBlockWriter w;
  io::Bytes expected;
  auto put = [&](auto v) {
    w.put_little_endian(v);
    const auto b = io::little_endian_bytes(v);
    expected.insert(expected.end(), b.begin(), b.end());
  };
  put(std::uint8_t{7});  // every double after it straddles a 32 KiB boundary
  for (int k = 0; k < 5000; ++k) put(1.0 + k);
  const io::Bytes out = w.finish();
  auto u64 = [&](std::size_t at) { return io::decode_unsigned(out.data() + at, 8, false); };
  REQUIRE(u64(0) == 2);
  CHECK(u64(16) == expected.size() - 32768);
  io::Bytes whole;
  std::size_t at = 24 + 16;
  for (std::size_t b = 0; b < 2; ++b) {
    const std::size_t size = u64(24 + 8 * b), n = b == 0 ? 32768 : expected.size() - 32768;
    const io::Bytes part = io::zlib_uncompress(out.data() + at, size, n);
    whole.insert(whole.end(), part.begin(), part.end());
    at += size;
  }
  CHECK(whole == expected);
}

TEST_CASE("RawArrayWriter: a UInt64 byte count, then the values, across several of its buffers") {
  std::ostringstream o;
  const std::size_t n = 3 * io::RawArrayWriter::kBufferSize / 8 + 5;  // more than three buffers of doubles
  io::RawArrayWriter w(o, n * 8);
  for (std::size_t k = 0; k < n; ++k) w.put_little_endian(0.25 * static_cast<double>(k));
  w.finish();
  const std::string s = o.str();
  REQUIRE(s.size() == 8 + n * 8);
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  CHECK(io::decode_unsigned(p, 8, false) == n * 8);
  for (std::size_t k : {std::size_t{0}, std::size_t{1}, n / 2, n - 1})
    CHECK(io::decode_number(p + 8 + 8 * k, {8, io::NumberType::Real}, false) == 0.25 * static_cast<double>(k));
}

TEST_CASE("RawArrayWriter: fewer or more bytes than announced is an error, not a corrupt file") {
  std::ostringstream o;
  io::RawArrayWriter shorter(o, 16);
  shorter.put_little_endian(1.0);
  CHECK_THROWS_WITH_AS(shorter.finish(), "raw .vtu array: 8 bytes written, 16 announced", std::logic_error);
  io::RawArrayWriter longer(o, 4);
  longer.put_little_endian(1.0);
  CHECK_THROWS_AS(longer.finish(), std::logic_error);
}
