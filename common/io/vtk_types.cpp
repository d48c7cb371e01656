/// @file vtk_types.cpp
/// VTK's cell and data types (vtk_types.hpp).

#include "vtk_types.hpp"

namespace pillow::io {

std::optional<VtkCellType> vtk_cell_type_info(int t) {
  switch (t) {
    case 1:
      return VtkCellType{0, "vertex"};
    case 2:
      return VtkCellType{0, "poly-vertex"};
    case 3:
      return VtkCellType{1, "line"};
    case 4:
      return VtkCellType{1, "poly-line"};
    case 5:
      return VtkCellType{2, "triangle"};
    case 6:
      return VtkCellType{2, "triangle strip"};
    case 7:
      return VtkCellType{2, "polygon"};
    case 8:
      return VtkCellType{2, "pixel"};
    case 9:
      return VtkCellType{2, "quad"};
    case 10:
      return VtkCellType{3, "tetrahedron"};
    case 11:
      return VtkCellType{3, "voxel"};
    case 12:
      return VtkCellType{3, "hexahedron"};
    case 13:
      return VtkCellType{3, "wedge"};
    case 14:
      return VtkCellType{3, "pyramid"};
    case 21:
      return VtkCellType{1, "quadratic edge"};
    case 22:
      return VtkCellType{2, "quadratic triangle"};
    case 23:
      return VtkCellType{2, "quadratic quad"};
    case 24:
      return VtkCellType{3, "quadratic tetrahedron"};
    case 25:
      return VtkCellType{3, "quadratic hexahedron"};
    case 26:
      return VtkCellType{3, "quadratic wedge"};
    case 27:
      return VtkCellType{3, "quadratic pyramid"};
    case 28:
      return VtkCellType{2, "biquadratic quad"};
    case 29:
      return VtkCellType{3, "triquadratic hexahedron"};
    default:
      return std::nullopt;
  }
}

std::optional<NumberType> vtk_legacy_type(const std::string& s) {
  if (s == "unsigned_char") return NumberType{1, NumberType::Unsigned};
  if (s == "char") return NumberType{1, NumberType::Signed};
  if (s == "unsigned_short") return NumberType{2, NumberType::Unsigned};
  if (s == "short") return NumberType{2, NumberType::Signed};
  if (s == "unsigned_int") return NumberType{4, NumberType::Unsigned};
  if (s == "int") return NumberType{4, NumberType::Signed};
  if (s == "unsigned_long" || s == "vtktypeuint64") return NumberType{8, NumberType::Unsigned};
  if (s == "long" || s == "vtktypeint64") return NumberType{8, NumberType::Signed};
  if (s == "vtkIdType") return NumberType{4, NumberType::Signed};  // the legacy writer stores ids as 32-bit ints
  if (s == "float") return NumberType{4, NumberType::Real};
  if (s == "double") return NumberType{8, NumberType::Real};
  return std::nullopt;
}

std::optional<NumberType> vtk_xml_type(const std::string& s) {
  if (s == "Int8") return NumberType{1, NumberType::Signed};
  if (s == "UInt8") return NumberType{1, NumberType::Unsigned};
  if (s == "Int16") return NumberType{2, NumberType::Signed};
  if (s == "UInt16") return NumberType{2, NumberType::Unsigned};
  if (s == "Int32") return NumberType{4, NumberType::Signed};
  if (s == "UInt32") return NumberType{4, NumberType::Unsigned};
  if (s == "Int64") return NumberType{8, NumberType::Signed};
  if (s == "UInt64") return NumberType{8, NumberType::Unsigned};
  if (s == "Float32") return NumberType{4, NumberType::Real};
  if (s == "Float64") return NumberType{8, NumberType::Real};
  return std::nullopt;
}

}  // namespace pillow::io
