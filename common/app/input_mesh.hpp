#pragma once
/// @file input_mesh.hpp
/// Reading a mesh given on the command line (`check`, `quality`, `render`)
/// within the memory a run may use (issue 12): the file's size bounds what
/// reading and checking it will take (kCheckBytesPerFileByte, README
/// "Memory"); a file whose estimate is over the limit is refused before it
/// is read.

#include <sys/stat.h>

#include <cstdint>
#include <string>

#include "../io/mesh_reader.hpp"
#include "../kernel/structured_grid.hpp"
#include "memory_budget.hpp"

namespace pillow::app {

/// Peak bytes of reading and checking a mesh, per byte of its file
/// (measured on ASCII and binary .vtu, .vtk and .msh files of refined
/// meshes, rounded up; README "Memory").
inline constexpr std::uint64_t kCheckBytesPerFileByte = 24;
inline constexpr std::uint64_t kCheckBaseBytes = 24u << 20;

/// @throws std::runtime_error with one line naming the file.
inline io::ReadMesh read_input_mesh(const std::string& file, const std::string& max_memory, bool allow_special_files) {
  const MemoryLimit limit = memory_limit(max_memory);
  io::ReadOptions opt;
  opt.allow_special_files = allow_special_files;
  opt.max_bytes = limit.bytes > kCheckBaseBytes ? (limit.bytes - kCheckBaseBytes) / kCheckBytesPerFileByte : 0;
  io::check_mesh_file(file, io::input_format(file), opt);  // kind and first bytes before the estimate
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    require_memory("reading " + file + " (" + format_bytes(static_cast<std::uint64_t>(st.st_size)) + ")",
                   kCheckBaseBytes + kCheckBytesPerFileByte * static_cast<std::uint64_t>(st.st_size), limit);
  return in_phase("reading " + file, [&] { return io::read_mesh(file, opt); });
}

}  // namespace pillow::app
