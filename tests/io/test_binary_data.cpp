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
