/// @file conformance_cases.cpp
/// The kit's cases (conformance_cases.hpp).

#include "conformance_cases.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace pillow::app {

namespace {

/// A deterministic bit stream for the random selections (splitmix64): the
/// same cells on every platform and compiler, unlike std::uniform_*_distribution.
std::uint64_t splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// "box:a:b,c:d[,e:f]" of one cell.
std::string cell_box(const std::vector<int>& c) {
  std::string s = "box:";
  for (std::size_t d = 0; d < c.size(); ++d)
    s += (d ? "," : "") + std::to_string(c[d]) + ":" + std::to_string(c[d] + 1);
  return s;
}

/// Each cell of `grid` with probability percent/100, from `seed`.
std::vector<std::string> random_cells(const std::vector<int>& grid, int percent, std::uint64_t seed) {
  std::vector<std::string> out;
  std::uint64_t state = seed;
  const int nz = grid.size() == 3 ? grid[2] : 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < grid[1]; ++j)
      for (int i = 0; i < grid[0]; ++i)
        if (static_cast<int>(splitmix(state) % 100) < percent)
          out.push_back(cell_box(grid.size() == 3 ? std::vector<int>{i, j, k} : std::vector<int>{i, j}));
  return out;
}

struct Builder {
  std::vector<ConformanceCase> cases;

  ConformanceCase& add(std::string name, std::string description, int dimension, bool smoke) {
    ConformanceCase c;
    c.name = std::move(name);
    c.description = std::move(description);
    c.dimension = dimension;
    c.smoke = smoke;
    c.request.smooth = SmoothMethod::None;
    cases.push_back(std::move(c));
    return cases.back();
  }
  ConformanceCase& shape(std::string name, std::string description, int dimension, bool smoke, std::string shape,
                         Alternative a = Alternative::D) {
    ConformanceCase& c = add(std::move(name), std::move(description), dimension, smoke);
    c.request.shape = std::move(shape);
    c.request.alternative = a;
    return c;
  }
  ConformanceCase& region(std::string name, std::string description, std::vector<int> grid,
                          std::vector<std::string> select, bool smoke = false) {
    ConformanceCase& c = add(std::move(name), std::move(description), static_cast<int>(grid.size()), smoke);
    c.request.grid = std::move(grid);
    c.request.select = std::move(select);
    return c;
  }
};

std::vector<ConformanceCase> build_cases() {
  Builder b;
  const std::pair<Alternative, char> alternatives[] = {
      {Alternative::A, 'A'}, {Alternative::B, 'B'}, {Alternative::C, 'C'}, {Alternative::D, 'D'}};
  // 2D: the thesis's figures (Ch. 1) and the step-by-step example under every Alternative.
  for (const auto& [a, ch] : alternatives) {
    b.shape(std::string("fig-1-3-") + ch, "thesis Fig. 1-3, a 2x2 region of quads, Alternative " + std::string(1, ch), 2,
            ch == 'D', "fig-1-3", a);
    b.shape(std::string("example-2d-") + ch,
            "a concave L-shaped region with a notch, Alternative " + std::string(1, ch), 2, ch == 'D', "example-2d", a);
  }
  b.shape("fig-1-4-D", "thesis Fig. 1-4, a single quad: one-layer pairs on both axes", 2, true, "fig-1-4");
  b.shape("fig-1-5-D", "thesis Fig. 1-5, a 2x1 region of quads", 2, false, "fig-1-5");
  b.region("2d-boundary-edge", "a region touching one side of the domain (SPEC §3, domain boundary)", {8, 8},
           {"box:0:3,2:5"}, true);
  b.region("2d-boundary-corner", "a 3x3 region in a corner of the domain: odd extents on the boundary", {8, 8},
           {"box:0:3,0:3"});
  b.region("2d-whole-domain", "every cell selected: the pillows lie on the domain boundary only", {4, 4},
           {"box:0:4,0:4"});
  b.region("2d-one-layer", "a row one cell thick: one selected layer in each pair", {10, 8}, {"box:2:8,4:5"});
  b.region("2d-diagonal", "two cells touching only at a node (a saddle in 2D terms)", {8, 8},
           {"box:2:3,2:3", "box:3:4,3:4"}, true);
  b.region("2d-scattered", "isolated cells, near and far apart", {12, 12},
           {"box:1:2,1:2", "box:4:5,1:2", "box:9:10,3:4", "box:2:3,8:9", "box:6:7,6:7", "box:10:11,10:11"});
  b.region("2d-random-30", "each cell of a 12x12 grid with probability 0.3 (seeded)", {12, 12},
           random_cells({12, 12}, 30, 0x2d30));
  {
    ConformanceCase& c = b.shape("example-2d-axes-2-1", "the example region with the passes in the order 2, 1", 2,
                                 false, "example-2d");
    c.request.axes = {2, 1};
  }
  {
    ConformanceCase& c = b.shape("example-2d-pair-offset-1",
                                 "the example region with slice pairs {0}, {1,2}, ... (a one-layer pair first)", 2,
                                 false, "example-2d");
    c.request.pair_offset = 1;
  }
  b.region("2d-warped", "the example region's cells on a sine-warped grid (curvilinear)", {16, 14},
           {"box:3:12,3:7", "box:3:7,7:11"})
      .nodes = CaseNodes::Warped;
  b.region("2d-annulus", "a region of a quarter-annulus grid (curvilinear, radial axis 1)", {10, 12},
           {"box:2:6,3:9"}, true)
      .nodes = CaseNodes::Shell;
  // 3D: Table 3-1's shapes under every Alternative.
  for (const char* s : {"cube", "stair", "tripod", "chopped-odd", "chopped-even"})
    for (const auto& [a, ch] : alternatives) {
      const std::string name = s;
      const bool smoke = (name == "cube" && ch == 'D') || (name == "tripod" && ch == 'B');
      b.shape("table-3-1-" + name + "-" + ch, "thesis Table 3-1, " + name + ", Alternative " + std::string(1, ch), 3,
              smoke, name, a);
    }
  {
    ConformanceCase& c = b.shape("table-3-1-tripod-A-no-saddle-repair",
                                 "the tripod under Alternative A with the saddle repair off (SPEC §2: the counts of "
                                 "Table 3-1)",
                                 3, false, "tripod", Alternative::A);
    c.request.saddle_repair = false;
  }
  {
    ConformanceCase& c = b.shape("table-3-1-stair-whole-cell",
                                 "the stair with shrink sets gathered from whole original cells (SPEC §2 option)", 3,
                                 false, "stair");
    c.request.whole_cell = true;
  }
  {
    ConformanceCase& c = b.shape("table-3-1-stair-axes-3-1-2", "the stair with the passes in the order 3, 1, 2", 3,
                                 false, "stair");
    c.request.axes = {3, 1, 2};
  }
  {
    ConformanceCase& c = b.shape("table-3-1-stair-pair-offset-1",
                                 "the stair with slice pairs {0}, {1,2}, ... (one-layer pairs)", 3, false, "stair");
    c.request.pair_offset = 1;
  }
  b.region("3d-boundary-face", "a block touching one face of the domain (SPEC §3)", {6, 6, 6},
           {"box:0:2,2:4,2:4"}, true);
  b.region("3d-boundary-corner", "a 3x3x3 block in a corner of the domain: odd extents on three faces", {6, 6, 6},
           {"box:0:3,0:3,0:3"});
  b.region("3d-one-layer", "a slab one cell thick", {6, 6, 6}, {"box:1:5,1:5,3:4"});
  b.region("3d-edge-neighbours", "two cells sharing only an edge", {6, 6, 6}, {"box:2:3,2:3,2:4", "box:3:4,3:4,2:4"});
  b.region("3d-node-neighbours", "two cells sharing only a node (a saddle: SPEC §3 repairs)", {6, 6, 6},
           {"box:2:3,2:3,2:3", "box:3:4,3:4,3:4"}, true);
  b.region("3d-scattered", "isolated cells, near and far apart", {8, 8, 8},
           {"box:1:2,1:2,1:2", "box:3:4,1:2,1:2", "box:6:7,5:6,2:3", "box:2:3,6:7,6:7", "box:5:6,5:6,5:6"});
  b.region("3d-random-20", "each cell of a 6x6x6 grid with probability 0.2 (seeded)", {6, 6, 6},
           random_cells({6, 6, 6}, 20, 0x3d20));
  b.region("3d-ball", "the cells whose centre lies in a ball of radius 3", {10, 10, 10}, {"sphere:5,5,5,3"});
  b.region("3d-warped", "a stair of blocks on a sine-warped grid (curvilinear)", {8, 8, 8},
           {"box:2:6,2:4,2:4", "box:2:6,4:6,2:6"})
      .nodes = CaseNodes::Warped;
  b.region("3d-cylindrical-shell", "a block of a quarter cylindrical shell grid (curvilinear)", {8, 10, 4},
           {"box:2:5,3:7,1:3"})
      .nodes = CaseNodes::Shell;
  // Three-refinement (INTERPRETATIONS I24): one-layer pairs, 3^D per selected cell.
  auto three = [](ConformanceCase& c) -> ConformanceCase& {
    c.request.refinement = 3;
    return c;
  };
  three(b.shape("3ref-fig-1-3", "three-refinement of thesis Fig. 1-3's 2x2 quads", 2, true, "fig-1-3"));
  three(b.region("3ref-2d-boundary-corner", "three-refinement of a 3x3 region in a corner of the domain", {8, 8},
                 {"box:0:3,0:3"}));
  three(b.shape("3ref-table-3-1-cube-D", "three-refinement of Table 3-1's cube, Alternative D", 3, true, "cube"));
  three(b.shape("3ref-table-3-1-tripod-B", "three-refinement of the tripod, Alternative B (repairs)", 3, false, "tripod",
                Alternative::B));
  three(b.region("3ref-3d-corner", "three-refinement of a 2x2x2 block in a corner of the domain", {5, 5, 5},
                 {"box:0:2,0:2,0:2"}));
  return std::move(b.cases);
}

}  // namespace

const std::vector<ConformanceCase>& conformance_cases() {
  static const std::vector<ConformanceCase> cases = build_cases();
  return cases;
}

std::string generated_nodes(CaseNodes kind, const std::vector<int>& grid) {
  const int D = static_cast<int>(grid.size());
  const int nx = grid[0] + 1, ny = grid[1] + 1, nz = D == 3 ? grid[2] + 1 : 1;
  const double pi = std::numbers::pi;
  std::string out;
  char line[128];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double x = i, y = j, z = k;
        if (kind == CaseNodes::Warped) {
          x = i + 0.2 * std::sin(pi * j / grid[1]) * std::sin(2 * pi * i / grid[0]);
          y = j + 0.2 * std::sin(pi * i / grid[0]) * std::sin(2 * pi * j / grid[1]);
          if (D == 3) z = k + 0.2 * std::sin(pi * i / grid[0]) * std::sin(pi * j / grid[1]);
        } else if (kind == CaseNodes::Shell) {
          const double r = 4 + 0.5 * i, theta = 0.5 * pi * j / grid[1];
          x = r * std::cos(theta);
          y = r * std::sin(theta);
        }
        if (D == 2)
          std::snprintf(line, sizeof line, "%.15g %.15g\n", x, y);
        else
          std::snprintf(line, sizeof line, "%.15g %.15g %.15g\n", x, y, z);
        out += line;
      }
  return out;
}

}  // namespace pillow::app
