// io/mesh_reader.hpp and the readers behind it: corrupt files give one-line
// errors that name the file and the place; counts bounded by the file.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "support/mesh_files.hpp"

using namespace pillow;
using namespace pillow_test;


TEST_CASE("corrupt files: one-line errors naming the file and where") {
  const auto d = scratch();
  const std::string good = (d / "good.vtk").string(), goodu = (d / "good.vtu").string(),
                    goodb = (d / "good-b.vtk").string(), goodr = (d / "good-raw.vtu").string();
  const auto r = small_refinement<2>();
  UniformRefinementZone<2> z(r.mesh.grid().extents());
  io::write_mesh<2>(good, r.mesh, io::cell_fields(r.mesh, z));
  io::write_mesh<2>(goodu, r.mesh, io::cell_fields(r.mesh, z), io::Encoding::Zlib);
  io::write_mesh<2>(goodr, r.mesh, io::cell_fields(r.mesh, z), io::Encoding::Binary);
  io::write_mesh<2>(goodb, r.mesh, io::cell_fields(r.mesh, z), io::Encoding::Binary);
  auto fails = [&](const std::string& name, const std::string& text, const std::string& expected) {
    const std::string p = (d / name).string();
    spit(p, text);
    CHECK_THROWS_WITH(io::read_mesh(p), doctest::Contains(expected.c_str()));
    try {
      io::read_mesh(p);
    } catch (const std::exception& e) {
      CHECK(std::string(e.what()).find('\n') == std::string::npos);
      CHECK(std::string(e.what()).rfind(p, 0) == 0);
    }
  };
  std::string t = slurp(good);
  fails("cut.vtk", t.substr(0, t.size() / 2), "");
  fails("badtype.vtk", t.substr(0, t.find("CELL_TYPES")) + "CELL_TYPES 1\n77\n", "cell types");
  std::string b = slurp(goodb);
  fails("cut-binary.vtk", b.substr(0, b.find("CELLS") + 40), "cells announced, the file is shorter");
  // Zlib .vtu: raw appended data, each array zlib-compressed; the points come first (a header of 4 UInt64 for
  // one block, then the block): a byte of that block broken, and the appended data cut short.
  std::string u = slurp(goodu);
  const auto appended = u.find("<AppendedData encoding=\"raw\">\n_") + 31;
  std::string badz = u;
  badz[appended + 32 + 2] = static_cast<char>(badz[appended + 32 + 2] ^ 0x5a);
  fails("badzlib.vtu", badz, "Points");
  fails("cut.vtu", u.substr(0, appended + 40), "cut.vtu: Points: compressed block 0 runs past the data");
  // Raw (uncompressed) appended data cut inside the points: their UInt64 byte count says more than is left.
  const std::string raw = slurp(goodr);
  fails("cut-raw.vtu", raw.substr(0, raw.find("<AppendedData encoding=\"raw\">\n_") + 31 + 40),
        "cut-raw.vtu: Points: " + std::to_string(24 * r.mesh.node_count()) + " bytes announced, 32 present");
  fails("huge.vtk",
        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 2000000000 double\n0 0 0\n",
        "line 5: 2000000000 points announced");
  fails("binary.msh", "$MeshFormat\n4.1 1 8\n$EndMeshFormat\n", "binary MSH files are not read");
  fails("ghost.msh",
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 3 0 1 2 3 "
        "4\n$EndElements\n",
        "element 1 refers to node 2, which is not in $Nodes");
  fails("twice.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n",
        "line 7: node 1 is defined twice");
  fails("tet.msh",
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 99 0 1\n$EndElements\n",
        "Gmsh type 99");
  CHECK_THROWS_WITH(io::read_mesh((d / "mesh.stl").string()), doctest::Contains("unknown mesh format"));
}

TEST_CASE(
    "readers: counts whose product is not in the file, zlib headers that promise too much, other VTK attributes, "
    "voxels") {
  const auto d = scratch();
  auto read_text = [&](const std::string& name, const std::string& text) {
    const std::string p = (d / name).string();
    spit(p, text);
    return p;
  };
  const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  const std::string voxel =
      "POINTS 8 double\n0 0 0 1 0 0 0 1 0 1 1 0 0 0 1 1 0 1 0 1 1 1 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES "
      "1\n11\n";
  CHECK_THROWS_WITH(
      io::read_mesh(read_text("field.vtk", head + "FIELD FieldData 1\nTimeValue 100 100 double\n0\n" + voxel)),
      doctest::Contains("100 x 100 values announced"));
  // A voxel (VTK type 11) is a hex in the internal bit order; point data of other kinds is read past.
  const io::ReadMesh v = io::read_mesh(
      read_text("voxel.vtk", head + voxel + "POINT_DATA 8\nTEXTURE_COORDINATES tc 2 float\n" +
                                 std::string(16 * 2, '0').replace(1, 30, " 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0") +
                                 "\nGLOBAL_IDS ids int\n0 1 2 3 4 5 6 7\n"));
  REQUIRE(v.cells.size() == 1);
  for (int c = 0; c < 8; ++c) CHECK(v.cells[0][static_cast<std::size_t>(c)] == c);
  // A zlib block header announcing 2^31 bytes from 12 compressed ones.
  io::Bytes header;
  for (std::uint32_t x : {1u, 1u << 31, 1u << 31, 12u}) io::append_little_endian<std::uint32_t>(header, x);
  const std::string bomb =
      "<VTKFile type=\"UnstructuredGrid\" "
      "compressor=\"vtkZLibDataCompressor\"><UnstructuredGrid><Piece><Points><DataArray type=\"Float64\" "
      "NumberOfComponents=\"3\" format=\"binary\">" +
      io::base64_encode(header) + io::base64_encode(io::Bytes(12, 0)) +
      "</DataArray></Points></Piece></UnstructuredGrid></VTKFile>";
  CHECK_THROWS_WITH(io::read_mesh(read_text("bomb.vtu", bomb)), doctest::Contains("more than zlib can"));
  const std::string bad_offset =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece><Points><DataArray type=\"Float64\" "
      "format=\"appended\" offset=\"-1\"/></Points></Piece></UnstructuredGrid><AppendedData "
      "encoding=\"raw\">_</AppendedData></VTKFile>";
  CHECK_THROWS_WITH(io::read_mesh(read_text("offset.vtu", bad_offset)),
                    doctest::Contains("appended without a valid offset (found '-1')"));
  std::filesystem::create_directories(d / "folder.vtk");
  CHECK_THROWS_WITH(io::read_mesh((d / "folder.vtk").string()), doctest::Contains("folder.vtk: is a directory"));
}
