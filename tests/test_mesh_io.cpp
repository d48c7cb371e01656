// Mesh files: every named vertex order lands on the corners its format's
// manual lists; what we write in each format we read back as the same mesh
// (points exactly, cells in the internal order, cell data); hand-written Gmsh
// 2.2 and 4.1 files are read with their tags; corrupt files give one-line
// errors that name the file and the place.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "common/io/mesh_writer.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;

namespace {

std::filesystem::path scratch() {
  const auto d = std::filesystem::temp_directory_path() / "pillowref-test-mesh-io";
  std::filesystem::create_directories(d);
  return d;
}

template <int D>
RefinementResult<D> small_refinement() {
  static const StructuredGrid<D> grid([] {
    Index<D> e{};
    for (int d = 0; d < D; ++d) e[d] = 3 + d;
    return e;
  }());
  UniformRefinementZone<D> z(grid.extents());
  Index<D> lo{}, hi{};
  for (int d = 0; d < D; ++d) {
    lo[d] = 1;
    hi[d] = 2;
  }
  z.set_box(lo, hi, true);
  return two_refine(grid, z, RefinementOptions{});
}

/// Write, read back, and compare with the mesh.
template <int D>
void round_trip(const std::string& name, io::Encoding enc) {
  const auto r = small_refinement<D>();
  const Mesh<D>& mesh = r.mesh;
  UniformRefinementZone<D> z(mesh.grid().extents());
  const io::CellFields fields = io::cell_fields(mesh, z);
  const std::string path = (scratch() / name).string();
  io::write_mesh<D>(path, mesh, fields, enc);
  const io::ReadMesh m = io::read_mesh(path);
  REQUIRE(m.dimension == D);
  REQUIRE(m.points.size() == static_cast<std::size_t>(mesh.node_count()));
  REQUIRE(m.cells.size() == static_cast<std::size_t>(mesh.element_count()));
  CHECK(m.other_cells.empty());
  for (NodeId n = 0; n < mesh.node_count(); ++n)
    for (int d = 0; d < D; ++d) REQUIRE(m.points[static_cast<std::size_t>(n)][d] == mesh.x(n)[d]);
  for (ElementId e = 0; e < mesh.element_count(); ++e)
    for (int c = 0; c < Cube<D>::corners; ++c)
      REQUIRE(m.cells[static_cast<std::size_t>(e)][static_cast<std::size_t>(c)] == mesh.element(e)[c]);
  for (const io::CellField& f : fields) {
    REQUIRE(m.cell_data.count(f.name) == 1);
    for (std::size_t e = 0; e < f.values.size(); ++e) REQUIRE(m.cell_data.at(f.name)[e] == f.values[e]);
  }
}

std::string slurp(const std::string& p) { return io::read_whole_file(p, "a test file"); }
void spit(const std::string& p, const std::string& s) {
  std::ofstream o(p, std::ios::binary);
  o << s;
}

}  // namespace

TEST_CASE("vertex orders: each format's named permutation lands on the corners its manual lists") {
  // Hexahedron vertices 0..7 as listed by VTK (VTK_HEXAHEDRON), Gmsh (8-node
  // hexahedron on [-1,1]^3, mapped to [0,1]^3), Abaqus (C3D8) and Exodus II
  // (HEX8): all four manuals give the same list.
  const int hex[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (VertexOrder o : {VertexOrder::Vtk, VertexOrder::Gmsh, VertexOrder::Abaqus, VertexOrder::Exodus}) {
    const auto p3 = corner_of_format_vertex<3>(o);
    const auto q3 = format_vertex_of_corner<3>(o);
    for (int v = 0; v < 8; ++v) {
      for (int d = 0; d < 3; ++d) CHECK(Cube<3>::coordinate(p3[v], d) == hex[v][d]);
      CHECK(q3[p3[v]] == v);
    }
    const auto p2 = corner_of_format_vertex<2>(o);
    for (int v = 0; v < 4; ++v)
      for (int d = 0; d < 2; ++d) CHECK(Cube<2>::coordinate(p2[v], d) == hex[v][d]);
  }
}

TEST_CASE("round trips: VTK legacy and XML (ASCII and binary) and Gmsh 4.1 read back as the mesh written") {
  for (const auto enc : {io::Encoding::Ascii, io::Encoding::Binary}) {
    const std::string tag = enc == io::Encoding::Ascii ? "ascii" : "binary";
    round_trip<3>("hex-" + tag + ".vtk", enc);
    round_trip<3>("hex-" + tag + ".vtu", enc);
    round_trip<2>("quad-" + tag + ".vtk", enc);
    round_trip<2>("quad-" + tag + ".vtu", enc);
  }
  round_trip<3>("hex.msh", io::Encoding::Ascii);
  round_trip<2>("quad.msh", io::Encoding::Ascii);
}

TEST_CASE("Abaqus: 1-based labels in C3D8 order and the URZ element set") {
  const auto r = small_refinement<3>();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  z.set_box({1, 1, 1}, {2, 2, 2}, true);
  const std::string text =
      io::to_abaqus<3>(io::MeshArrays<3>{r.mesh.points(), r.mesh.elements()}, io::cell_fields(r.mesh, z));
  const auto at = text.find("*ELEMENT, TYPE=C3D8, ELSET=ALL\n");
  REQUIRE(at != std::string::npos);
  std::istringstream in(text.substr(at + 31));
  long label = 0;
  char comma = 0;
  in >> label >> comma;
  CHECK(label == 1);
  const auto perm = corner_of_format_vertex<3>(VertexOrder::Abaqus);
  for (int v = 0; v < 8; ++v) {
    long n = 0;
    in >> n;
    if (v < 7) in >> comma;
    CHECK(n == r.mesh.element(0)[perm[v]] + 1);
  }
  CHECK(text.find("*ELSET, ELSET=URZ\n") != std::string::npos);
}

TEST_CASE("Exodus II: written when the build has it, else a one-line error and no file") {
  const auto r = small_refinement<3>();
  UniformRefinementZone<3> z(r.mesh.grid().extents());
  const std::string path = (scratch() / "hex.exo").string();
  std::filesystem::remove(path);
  if (io::exodus_available()) {
    io::write_mesh<3>(path, r.mesh, io::cell_fields(r.mesh, z));
    CHECK(std::filesystem::file_size(path) > 1000);
  } else {
    CHECK_THROWS_WITH(io::write_mesh<3>(path, r.mesh, io::cell_fields(r.mesh, z)),
                      doctest::Contains("built without Exodus II"));
    CHECK(!std::filesystem::exists(path));
  }
}

TEST_CASE("Gmsh 2.2 and 4.1 files by hand: tags kept, points ignored, hexes in internal order") {
  for (const char* name : {"two_hexes_v22.msh", "two_hexes_v41.msh"}) {
    const io::ReadMesh m = io::read_mesh(std::string(PILLOW_TEST_DATA) + "/msh/" + name);
    REQUIRE(m.dimension == 3);
    REQUIRE(m.cells.size() == 2);
    CHECK(m.lower_dimensional_cells == 1);  // the point element
    CHECK(m.cell_ids == std::vector<std::int64_t>{100, 101});
    CHECK(m.node_ids.front() == 10);
    // Internal corner c of the first hex is at (x, y, z) = bits of c.
    for (int c = 0; c < 8; ++c)
      for (int d = 0; d < 3; ++d)
        CHECK(m.points[static_cast<std::size_t>(m.cells[0][static_cast<std::size_t>(c)])][d] ==
              Cube<3>::coordinate(c, d));
  }
  const io::ReadMesh v4 = io::read_mesh(std::string(PILLOW_TEST_DATA) + "/msh/two_hexes_v41.msh");
  CHECK(v4.cell_data.at("weight") == std::vector<double>{0.5, 1.5});
}

TEST_CASE("corrupt files: one-line errors naming the file and where") {
  const auto d = scratch();
  const std::string good = (d / "good.vtk").string(), goodu = (d / "good.vtu").string(),
                    goodb = (d / "good-b.vtk").string();
  const auto r = small_refinement<2>();
  UniformRefinementZone<2> z(r.mesh.grid().extents());
  io::write_mesh<2>(good, r.mesh, io::cell_fields(r.mesh, z));
  io::write_mesh<2>(goodu, r.mesh, io::cell_fields(r.mesh, z), io::Encoding::Binary);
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
  std::string u = slurp(goodu);
  const auto arr = u.find("Name=\"connectivity\" format=\"binary\">\n") + 38;
  std::string bad64 = u;
  bad64[arr + 3] = '*';
  fails("bad64.vtu", bad64, "connectivity: invalid base64 character");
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
