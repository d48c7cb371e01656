#pragma once
/// @file vtk_types.hpp
/// VTK cell types and data type names as the VTK file formats define them
/// (VTK User's Guide, "VTK File Formats": cell type numbers of Figures 2 and
/// 3; legacy dataType names; XML DataArray type names).

#include <optional>
#include <string>

#include "binary_data.hpp"

namespace pillow::io {

/// Dimension and name of a VTK cell type; nullopt for a number VTK does not define.
struct VtkCellType {
  int dimension;
  const char* name;
};
std::optional<VtkCellType> vtk_cell_type_info(int t);

/// Legacy dataType names (and vtktypeint64 / vtktypeuint64 of version 5.1).
std::optional<NumberType> vtk_legacy_type(const std::string& s);

/// XML DataArray type names (Int8 ... UInt64, Float32, Float64).
std::optional<NumberType> vtk_xml_type(const std::string& s);

}  // namespace pillow::io
