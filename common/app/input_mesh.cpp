/// @file input_mesh.cpp
/// Reading a mesh named on the command line (input_mesh.hpp).

#include "input_mesh.hpp"

namespace pillow::app {

io::ReadMesh read_input_mesh(const std::string& file, const std::string& max_memory, bool allow_special_files) {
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
