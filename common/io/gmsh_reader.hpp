#pragma once
/// @file gmsh_reader.hpp
/// Reading Gmsh meshes (Gmsh reference manual, "MSH file format"): version
/// 4.1 ASCII ($Entities read past; $Nodes and $Elements in entity blocks)
/// and version 2.2 ASCII (the legacy format: one line per node and per
/// element). $ElementData views with one component become cell data, named
/// by their string tag. Other sections are read past. Errors name the file
/// and the line.

#include <string>
#include "read_mesh.hpp"

namespace pillow::io {

/// Nodes, dimension and name of a Gmsh element type (manual, "MSH file
/// format", element types 1-19); nodes = 0 for a number not listed there.
struct GmshElementType {
  int nodes = 0, dimension = 0;
  const char* name = "";
};
GmshElementType gmsh_element_type(int t);

/// Read a Gmsh MSH 4.1 or 2.2 ASCII mesh of quads or hexes.
/// @throws std::runtime_error with a one-line message naming the file.
ReadMesh read_gmsh(const std::string& file, const std::string& text);

}  // namespace pillow::io
