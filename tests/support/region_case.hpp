#pragma once
/// @file region_case.hpp
/// One test input: a structured grid (uniform, graded or smoothly warped
/// node coordinates) and a region Ω_URZ of it, with the ASCII picture that
/// failure reports show (a 2D region as rows, a 3D region as z-slices).
/// Used by the property tests (region_generators.hpp) and the exhaustive
/// small-scope checks (tests/exhaustive_regions.cpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/check/input_grid.hpp"
#include "common/kernel/structured_grid.hpp"
#include "common/kernel/uniform_refinement_zone.hpp"
#include "common/numerics/index_box.hpp"

namespace pillow_test {

using pillow::Index;
using pillow::Point;

/// How the grid's nodes are placed.
enum class Warp {
  Uniform,  ///< unit spacing
  Graded,   ///< per-axis spacings, each in [1/2, 2]
  Smooth,   ///< uniform plus a smooth sine displacement of each axis along the next
  CylindricalShell,  ///< axis 0 the radius r in [1, 2], axis 1 the angle in [0, pi/2], axis 2 (3D) the height
  SphericalShell,    ///< 3D: r in [1, 2], polar angle in [pi/4, 3pi/4], azimuth in [0, pi/2] (2D: as cylindrical)
};

inline const char* to_string(Warp w) {
  switch (w) {
    case Warp::Uniform: return "uniform";
    case Warp::Graded: return "graded";
    case Warp::Smooth: return "smooth";
    case Warp::CylindricalShell: return "cylindrical shell";
    case Warp::SphericalShell: return "spherical shell sector";
  }
  return "?";
}

template <int D>
struct RegionCase {
  Index<D> extents{};
  std::vector<char> selected;  ///< per cell, lexicographic with axis 0 fastest
  Warp warp = Warp::Uniform;
  std::vector<std::vector<double>> spacing;  ///< Graded: per axis, one spacing per layer
  double amplitude = 0;                      ///< Smooth: displacement amplitude in cell units

  std::int64_t cell_count() const {
    std::int64_t n = 1;
    for (int d = 0; d < D; ++d) n *= extents[d];
    return n;
  }

  pillow::UniformRefinementZone<D> zone() const {
    pillow::UniformRefinementZone<D> z(extents);
    for (std::int64_t c = 0; c < cell_count(); ++c) z.set(c, selected[static_cast<std::size_t>(c)] != 0);
    return z;
  }

  /// The grid's node coordinates. A smooth warp whose amplitude would invert
  /// a cell is halved until every cell is positively oriented, so the grid
  /// is valid by construction.
  pillow::StructuredGrid<D> grid() const {
    const pillow::StructuredGrid<D> uniform(extents);
    if (warp == Warp::Uniform) return uniform;
    std::vector<Point<D>> x = uniform.nodes();
    if (warp == Warp::Graded) {
      for (auto& p : x)
        for (int d = 0; d < D; ++d) {
          double s = 0;
          const int k = static_cast<int>(std::lround(p[d]));
          for (int l = 0; l < k; ++l) s += spacing[d][l];
          p[d] = s;
        }
      return pillow::StructuredGrid<D>(extents, x);
    }
    if (warp == Warp::CylindricalShell || warp == Warp::SphericalShell) {
      for (auto& p : x) {
        const double r = 1 + p[0] / extents[0];
        if (D == 3 && warp == Warp::SphericalShell) {
          const double polar = M_PI / 4 + (M_PI / 2) * p[1] / extents[1];
          const double azimuth = (M_PI / 2) * p[D - 1] / extents[D - 1];
          p[0] = r * std::sin(polar) * std::cos(azimuth);
          p[1] = r * std::sin(polar) * std::sin(azimuth);
          p[D - 1] = r * std::cos(polar);
        } else {
          const double angle = (M_PI / 2) * p[1] / extents[1];
          p[0] = r * std::cos(angle);
          p[1] = r * std::sin(angle);
          if constexpr (D == 3) p[2] = p[2] / extents[2];
        }
      }
      return pillow::StructuredGrid<D>(extents, x);
    }
    for (double a = amplitude;; a /= 2) {
      std::vector<Point<D>> y = x;
      for (auto& p : y) {
        const Point<D> q = p;
        for (int d = 0; d < D; ++d) {
          const int e = (d + 1) % D;
          p[d] += a * std::sin(2 * M_PI * q[e] / extents[e]) * std::sin(M_PI * q[d] / extents[d]);
        }
      }
      pillow::StructuredGrid<D> g(extents, y);
      if (pillow::check::positively_oriented(g).ok || a < 1e-6) return g;
    }
  }

  /// Cell index helpers (numerics/index_box.hpp's lexicographic code).
  Index<D> cell_index(std::int64_t id) const { return pillow::multi_index(extents, id); }
  std::int64_t cell_id(const Index<D>& c) const { return pillow::linear_index(extents, c); }
  bool at(const Index<D>& c) const { return selected[static_cast<std::size_t>(cell_id(c))] != 0; }
};

/// Scattered cells of a 6 x 6 (x 4) grid: single cells, diagonal neighbours (sharing an edge or a node), one on
/// the outer side (r = 2 on a shell): the worst transition elements of a scattered selection, small.
template <int D>
RegionCase<D> scattered_cells(Warp warp) {
  RegionCase<D> rc;
  rc.warp = warp;
  for (int d = 0; d < D; ++d) rc.extents[d] = d < 2 ? 6 : 4;
  rc.selected.assign(static_cast<std::size_t>(rc.cell_count()), 0);
  for (const std::array<int, 3>& c : {std::array<int, 3>{1, 1, 1}, {2, 2, 1}, {5, 3, 2}, {3, 4, 2}, {2, 3, 3}})
    rc.selected[static_cast<std::size_t>(c[0] + 6 * (c[1] + (D == 3 ? 6 * c[2] : 0)))] = 1;
  return rc;
}

/// The region as text: '#' selected, '.' not; the y axis upward; a 3D
/// region as one picture per z-slice, side by side.
template <int D>
std::string picture(const RegionCase<D>& r) {
  std::ostringstream o;
  o << "grid ";
  for (int d = 0; d < D; ++d) o << (d ? "x" : "") << r.extents[d];
  o << ", " << to_string(r.warp) << " nodes";
  if (r.warp == Warp::Smooth) o << " (amplitude " << r.amplitude << ")";
  o << ", " << std::count(r.selected.begin(), r.selected.end(), 1) << " cells selected\n";
  const int nz = D == 3 ? r.extents[D - 1] : 1;
  if (D == 3) {
    for (int z = 0; z < nz; ++z) {
      std::string label = "z=" + std::to_string(z);
      label.resize(static_cast<std::size_t>(std::max(r.extents[0], static_cast<int>(label.size()))) + 2, ' ');
      o << label;
    }
    o << "\n";
  }
  for (int y = r.extents[1] - 1; y >= 0; --y) {
    for (int z = 0; z < nz; ++z) {
      int width = r.extents[0];
      for (int x = 0; x < r.extents[0]; ++x) {
        Index<D> c{};
        c[0] = x;
        c[1] = y;
        if constexpr (D == 3) c[2] = z;
        o << (r.at(c) ? '#' : '.');
      }
      if (D == 3) {
        const int label = static_cast<int>(("z=" + std::to_string(z)).size());
        for (int k = width; k < std::max(width, label) + 2; ++k) o << ' ';
      }
    }
    o << "\n";
  }
  return o.str();
}

/// rapidcheck prints a counterexample through showValue (found by ADL).
template <int D>
void showValue(const RegionCase<D>& r, std::ostream& os) {
  os << "\n" << picture(r);
}

/// Facts about a region, for RC_CLASSIFY and for the exhaustive checks' tallies.
template <int D>
struct RegionTraits {
  bool concave = false;           ///< not a box (not equal to its bounding box)
  bool touches_boundary = false;  ///< some selected cell lies on the domain boundary
  bool odd_offset = false;        ///< the bounding box starts at an odd layer on some axis
  bool odd_axis = false;          ///< some grid extent is odd
};

template <int D>
RegionTraits<D> traits(const RegionCase<D>& r) {
  RegionTraits<D> t;
  Index<D> lo, hi;
  lo.fill(1 << 30);
  hi.fill(-1);
  std::int64_t count = 0;
  for (std::int64_t id = 0; id < r.cell_count(); ++id) {
    if (!r.selected[static_cast<std::size_t>(id)]) continue;
    ++count;
    const Index<D> c = r.cell_index(id);
    for (int d = 0; d < D; ++d) {
      lo[d] = std::min(lo[d], c[d]);
      hi[d] = std::max(hi[d], c[d]);
      if (c[d] == 0 || c[d] == r.extents[d] - 1) t.touches_boundary = true;
    }
  }
  std::int64_t box = count ? 1 : 0;
  for (int d = 0; d < D && count; ++d) {
    box *= hi[d] - lo[d] + 1;
    if (lo[d] % 2) t.odd_offset = true;
  }
  for (int d = 0; d < D; ++d)
    if (r.extents[d] % 2) t.odd_axis = true;
  t.concave = box != count;
  return t;
}

}  // namespace pillow_test
