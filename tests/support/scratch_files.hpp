#pragma once
/// @file scratch_files.hpp
/// Scratch directories and whole-file reads and writes for the tests of
/// files on disk (readers, writers, whole-file output, the commands).

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace pillow_test {

/// An empty directory of its own under the system's temporary directory.
/// @param name  distinguishes the test's directory from every other test's
/// @post the directory exists and holds nothing
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("pillowref-test-reliability-" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The bytes of file `p` ("" if it cannot be read).
inline std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// How many entries directory `d` holds (a left-over temporary shows here).
inline std::size_t entries(const std::filesystem::path& d) {
  return static_cast<std::size_t>(
      std::distance(std::filesystem::directory_iterator(d), std::filesystem::directory_iterator()));
}

/// Write `s` to file `p`, replacing it.
inline void spit(const std::filesystem::path& p, const std::string& s) {
  std::ofstream o(p, std::ios::binary);
  o << s;
}

}  // namespace pillow_test
