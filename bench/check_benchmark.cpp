// Benchmarks (Google Benchmark; a separate target, not a test): how long
// `pillowref check`'s library takes on meshes our refinement makes, and how
// long the readers and writers take on them, as the mesh grows. Prints
// elements per second (and the writers' bytes); run build/bench/check_benchmark.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <unistd.h>

#include "bench_main.hpp"
#include "common/check/external/mesh_check.hpp"
#include "common/io/gmsh_writer.hpp"
#include "common/io/mesh_writer.hpp"
#include "common/io/vtk_writer.hpp"
#include "common/kernel/two_refinement.hpp"

using namespace pillow;

namespace {

/// A refinement of an n^3 grid on a centred ball of radius n/3 and its read form.
struct Case {
  StructuredGrid<3> grid;
  UniformRefinementZone<3> zone;
  io::ReadMesh read;
  std::string vtu, vtu_binary, vtu_zlib, vtk_binary, msh;
  std::vector<Point<3>> points;
  std::vector<std::array<NodeId, 8>> cells;
  io::CellFields fields;
  explicit Case(int n) : grid({n, n, n}), zone(grid.extents()) {
    for (std::int64_t c = 0; c < grid.cell_count(); ++c) {
      const Index<3> i = grid.cell_index(c);
      const Point<3> centre(i[0] + 0.5 - n / 2.0, i[1] + 0.5 - n / 2.0, i[2] + 0.5 - n / 2.0);
      if (centre.norm() < n / 3.0) zone.set(c, true);
    }
    const auto r = two_refine(grid, zone, RefinementOptions{});
    // Named by process, so that two runs at once (a build and a sanitizer build's ctest) do not share files.
    const std::string stem = (std::filesystem::temp_directory_path() /
                              ("pillowref-bench-" + std::to_string(getpid()) + "-" + std::to_string(n)))
                                 .string();
    vtu = stem + ".vtu";
    vtu_binary = stem + "-binary.vtu";
    vtu_zlib = stem + "-zlib.vtu";
    vtk_binary = stem + ".vtk";
    msh = stem + ".msh";
    const io::CellFields f = io::cell_fields(r.mesh, zone);
    io::write_mesh<3>(vtu, r.mesh, f);
    io::write_mesh<3>(vtu_binary, r.mesh, f, io::Encoding::Binary);
    io::write_mesh<3>(vtu_zlib, r.mesh, f, io::Encoding::Zlib);
    io::write_mesh<3>(vtk_binary, r.mesh, f, io::Encoding::Binary);
    io::write_mesh<3>(msh, r.mesh, f);
    read = io::read_mesh(vtu);
    points = r.mesh.points();
    cells = r.mesh.elements();
    fields = f;
  }
  ~Case() {
    for (const std::string* p : {&vtu, &vtu_binary, &vtu_zlib, &vtk_binary, &msh}) std::filesystem::remove(*p);
  }
  Case(const Case&) = delete;
  Case& operator=(const Case&) = delete;
};

Case& case_of(int n) {
  static std::map<int, std::unique_ptr<Case>> cases;
  auto& c = cases[n];
  if (!c) c = std::make_unique<Case>(n);
  return *c;
}

void BM_check(benchmark::State& state) {
  Case& c = case_of(static_cast<int>(state.range(0)));
  const auto domain = check::original_from_grid<3>(c.grid, &c.zone);
  for (auto _ : state) {
    const auto r = check::check_mesh<3>(c.read, "bench", domain, check::MeshCheckOptions{});
    if (!r.ok()) state.SkipWithError("the refinement failed the check");
    benchmark::DoNotOptimize(r.violations.size());
  }
  state.counters["elements"] = static_cast<double>(c.read.cells.size());
  state.counters["elements/s"] =
      benchmark::Counter(static_cast<double>(c.read.cells.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_read(benchmark::State& state, int which) {
  Case& c = case_of(static_cast<int>(state.range(0)));
  const std::string* paths[] = {&c.vtu, &c.vtk_binary, &c.msh, &c.vtu_binary, &c.vtu_zlib};
  const std::string& path = *paths[which];
  for (auto _ : state) benchmark::DoNotOptimize(io::read_mesh(path).cells.size());
  state.counters["elements/s"] =
      benchmark::Counter(static_cast<double>(c.read.cells.size()), benchmark::Counter::kIsIterationInvariantRate);
}

/// Encoding a mesh (into memory: the format's own cost, not the disk's).
void BM_write(benchmark::State& state, int which) {
  Case& c = case_of(static_cast<int>(state.range(0)));
  const io::MeshArrays<3> mesh{c.points, c.cells};
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream o;
    if (which == 0) io::write_vtu<3>(o, mesh, c.fields, io::Encoding::Ascii);
    if (which == 1) io::write_vtu<3>(o, mesh, c.fields, io::Encoding::Binary);
    if (which == 2) io::write_vtu<3>(o, mesh, c.fields, io::Encoding::Zlib);
    if (which == 3) io::write_legacy_vtk<3>(o, mesh, c.fields, io::Encoding::Binary);
    if (which == 4) io::write_gmsh<3>(o, mesh, c.fields);
    bytes = o.str().size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["elements/s"] =
      benchmark::Counter(static_cast<double>(c.cells.size()), benchmark::Counter::kIsIterationInvariantRate);
}

/// Every benchmark at its sizes, or (smoke) once on the smallest case.
void register_all(bool smoke) {
  auto size = [smoke](benchmark::internal::Benchmark* b, int n) {
    b->Arg(smoke ? 6 : n)->Unit(benchmark::kMillisecond);
    if (smoke) b->Iterations(1);
    return b;
  };
  for (int n : {12, 24, 36}) {
    size(benchmark::RegisterBenchmark("BM_check", BM_check), n);
    if (smoke) break;
  }
  const char* formats[] = {"vtu_ascii", "vtk_binary", "msh_ascii", "vtu_binary_raw", "vtu_binary_zlib"};
  for (int which = 0; which < 5; ++which)
    size(benchmark::RegisterBenchmark((std::string("BM_read/") + formats[which]).c_str(), BM_read, which), 24);
  const char* writers[] = {"vtu_ascii", "vtu_binary_raw", "vtu_binary_zlib", "vtk_binary", "msh_ascii"};
  for (int which = 0; which < 5; ++which)
    size(benchmark::RegisterBenchmark((std::string("BM_write/") + writers[which]).c_str(), BM_write, which), 36);
}

}  // namespace

int main(int argc, char** argv) { return pillow::bench::run(argc, argv, register_all); }
