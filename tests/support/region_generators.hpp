#pragma once
/// @file region_generators.hpp
/// rapidcheck generators of valid test inputs, built directly (never
/// filtered): grid extents from 1 up to 24 per axis in 2D and 16 in 3D
/// (growing with rapidcheck's size), regions made as unions and differences
/// of boxes (holes, concave shapes, regions touching the domain boundary, odd
/// offsets) or as random masks, and uniform, graded or smoothly warped node
/// coordinates. Every draw is labelled; a failing case prints as a picture
/// (region_case.hpp).

#include <rapidcheck.h>

#include <algorithm>

#include "common/kernel/alternative.hpp"
#include "common/kernel/shrink_set.hpp"
#include "common/numerics/index_box.hpp"
#include "region_case.hpp"

namespace pillow {
/// How drawn options print in a counterexample (found by ADL).
inline void showValue(Alternative a, std::ostream& os) { os << "Alternative " << to_char(a); }
inline void showValue(ShrinkSetSelection s, std::ostream& os) {
  os << (s == ShrinkSetSelection::Element ? "element-level" : "whole-cell");
}
}  // namespace pillow

namespace pillow_test {

/// Largest extent per axis at rapidcheck size 100 (the default max_size);
/// the bound scales linearly with the size.
template <int D>
constexpr int kMaxExtent = D == 2 ? 24 : 16;

/// Call f on every cell of the half-open box b.first <= c < b.second, axis 0 fastest.
template <int D, typename F>
void for_each_cell(const std::pair<Index<D>, Index<D>>& b, F&& f) {
  pillow::for_each_index(b.first, b.second, f);
}

/// A half-open box lo <= c < hi inside `extents`, each corner drawn uniformly.
template <int D>
rc::Gen<std::pair<Index<D>, Index<D>>> box_in(const Index<D>& extents, const char* label) {
  return rc::gen::exec([extents] {
           Index<D> lo{}, hi{};
           for (int d = 0; d < D; ++d) {
             lo[d] = *rc::gen::inRange(0, extents[d]).as("box low corner");
             hi[d] = *rc::gen::inRange(lo[d] + 1, extents[d] + 1).as("box high corner");
           }
           return std::make_pair(lo, hi);
         })
      .as(label);
}

template <int D>
rc::Gen<RegionCase<D>> region_case() {
  return rc::gen::withSize([](int size) {
    const int max_extent =
        std::max(1, 1 + size * (kMaxExtent<D> - 1) / 100);  // grows past kMaxExtent when max_size > 100
    // The draws inside use their whole ranges (rapidcheck's inRange would
    // otherwise shrink them with the size a second time).
    return rc::gen::resize(
        100, rc::gen::exec([max_extent] {
          RegionCase<D> r;
          for (int d = 0; d < D; ++d) r.extents[d] = *rc::gen::inRange(1, max_extent + 1).as("grid extent");
          r.selected.assign(static_cast<std::size_t>(r.cell_count()), 0);
          auto paint = [&r](const std::pair<Index<D>, Index<D>>& b, char on) {
            for_each_cell<D>(b, [&](const Index<D>& c) { r.selected[static_cast<std::size_t>(r.cell_id(c))] = on; });
          };
          const int kind = *rc::gen::inRange(0, 5).as(
              "region kind (0 boxes, 1 boxes minus boxes, 2 random mask, 3 isolated cells, 4 diagonal neighbours)");
          RC_CLASSIFY(kind == 0, "boxes");
          RC_CLASSIFY(kind == 1, "boxes minus boxes");
          RC_CLASSIFY(kind == 2, "random mask");
          RC_CLASSIFY(kind == 3, "isolated cells");
          RC_CLASSIFY(kind == 4, "diagonal neighbours");
          std::pair<Index<D>, Index<D>> first = *box_in<D>(r.extents, "first box");
          auto cell_in = [&r](const char* label) {
            Index<D> c{};
            for (int d = 0; d < D; ++d) c[d] = *rc::gen::inRange(0, r.extents[d]).as(label);
            return c;
          };
          if (kind == 3) {
            // A few single cells anywhere: far apart or close together.
            const int n = *rc::gen::inRange(1, 7).as("isolated cells");
            for (int k = 0; k < n; ++k) r.selected[static_cast<std::size_t>(r.cell_id(cell_in("isolated cell")))] = 1;
          } else if (kind == 4) {
            // Pairs of cells that share only an edge or a node (in 2D: a node).
            const int n = *rc::gen::inRange(1, 4).as("diagonal pairs");
            for (int k = 0; k < n; ++k) {
              const Index<D> c = cell_in("diagonal pair's first cell");
              Index<D> o = c;
              int moved = 0;
              for (int d = 0; d < D; ++d) {
                const int step = *rc::gen::inRange(-1, 2).as("diagonal offset");
                if (step != 0 && o[d] + step >= 0 && o[d] + step < r.extents[d]) {
                  o[d] += step;
                  ++moved;
                }
              }
              r.selected[static_cast<std::size_t>(r.cell_id(c))] = 1;
              if (moved >= 2) r.selected[static_cast<std::size_t>(r.cell_id(o))] = 1;
            }
          } else if (kind == 2) {
            // A random mask inside one box: scattered cells, holes, saddles.
            const int density = *rc::gen::inRange(5, 91).as("mask density (percent)");
            for_each_cell<D>(first, [&](const Index<D>& c) {
              // The draw shrinks toward 0, which leaves the cell unselected, so a
              // shrunk counterexample keeps only the cells that matter.
              const bool on =
                  99 - *rc::gen::inRange(0, 100).as("mask cell draw (selected when 99 - draw < density)") < density;
              r.selected[static_cast<std::size_t>(r.cell_id(c))] = on;
            });
          } else {
            paint(first, 1);
            const int more = *rc::gen::inRange(0, 3).as("further boxes");
            for (int k = 0; k < more; ++k) paint(*box_in<D>(r.extents, "further box"), 1);
            if (kind == 1) {
              const int holes = *rc::gen::inRange(1, 3).as("boxes taken away");
              for (int k = 0; k < holes; ++k) paint(*box_in<D>(r.extents, "box taken away"), 0);
            }
          }
          // Never empty: keep the first box's low cell.
          if (std::find(r.selected.begin(), r.selected.end(), 1) == r.selected.end())
            r.selected[static_cast<std::size_t>(r.cell_id(first.first))] = 1;

          // Curvilinear grids in 2D only: in 3D a transition element's boundary
          // facet can cross a crease of the shell's faceted boundary, which
          // `pillowref check` sees as a volume change (issue 14, open).
          r.warp = D == 2 ? *rc::gen::element(Warp::Uniform, Warp::Graded, Warp::Smooth, Warp::CylindricalShell)
                                 .as("node coordinates")
                          : *rc::gen::element(Warp::Uniform, Warp::Graded, Warp::Smooth).as("node coordinates");
          RC_CLASSIFY(r.warp == Warp::CylindricalShell, "cylindrical shell");
          if (r.warp == Warp::Graded) {
            r.spacing.resize(D);
            for (int d = 0; d < D; ++d)
              for (int l = 0; l < r.extents[d]; ++l)
                r.spacing[d].push_back(*rc::gen::inRange(50, 201).as("layer spacing (percent)") / 100.0);
          } else if (r.warp == Warp::Smooth) {
            r.amplitude = *rc::gen::inRange(5, 21).as("warp amplitude (percent of a cell)") / 100.0;
          }
          return r;
        }));
  });
}

}  // namespace pillow_test

namespace rc {
template <int D>
struct Arbitrary<pillow_test::RegionCase<D>> {
  static Gen<pillow_test::RegionCase<D>> arbitrary() { return pillow_test::region_case<D>(); }
};
}  // namespace rc
