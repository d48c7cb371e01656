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
io::ReadMesh read_input_mesh(const std::string& file, const std::string& max_memory, bool allow_special_files);

}  // namespace pillow::app
