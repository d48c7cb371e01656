// Exhaustive small-scope verification (ctest label `proof`): every region of
// a small grid, refined with one Alternative, and every claim of the
// register (proofs/README.md) checked on it: C1–C6 on every region, C7 by a
// second run of every 64th region. The first failing region is printed as a
// picture with the claim it breaks.
//
//   exhaustive_regions --grid 3x3x2 --alternative D [--refinement 2|3] [--shard 0/4]
//   exhaustive_regions --levels 2 --grid 4x4 --nested fine|coarse ...
//
// With --levels 2 (nested levels, kernel/nested_levels.hpp) the grid is
// enumerated at one level and the other is fixed: `fine` takes level 1 as
// the whole grid of half the extents and level 2 as every region of the
// grid given; `coarse` takes level 1 as every region of the grid given and
// level 2 as every fine cell the nesting condition admits (none: skipped).
// Every claim of both levels, C4 across them, and `pillowref check` on the
// final mesh of every 64th.
//
// Shard k/n checks the regions whose bit mask is k modulo n, so that ctest
// can spread one grid over several cores.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/app/nested_refine.hpp"
#include "common/check/claims.hpp"
#include "support/region_case.hpp"

using namespace pillow;

namespace {

struct Tally {
  std::int64_t regions = 0, concave = 0, touching = 0, with_repairs = 0, untiled = 0, strays = 0, urz_strays = 0,
               determinism_runs = 0, external_checks = 0;
  double min_scaled_jacobian = 2;
};

template <int D>
int run(const Index<D>& extents, Alternative alt, int refinement, int shard, int shards) {
  pillow_test::RegionCase<D> region;
  region.extents = extents;
  const std::int64_t cells = region.cell_count();
  if (cells > 24) throw std::invalid_argument("an exhaustive check of more than 24 cells would take too long");
  const StructuredGrid<D> grid(extents);
  RefinementOptions opt;
  opt.alternative = alt;
  opt.refinement = refinement;
  Tally t;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t mask = shard; mask < (std::int64_t{1} << cells); mask += shards) {
    region.selected.assign(static_cast<std::size_t>(cells), 0);
    for (std::int64_t c = 0; c < cells; ++c)
      region.selected[static_cast<std::size_t>(c)] = static_cast<char>(mask >> c & 1);
    const UniformRefinementZone<D> zone = region.zone();
    // `pillowref check` (the external check) on every 64th region, like C7:
    // on every one it would triple the run.
    const bool sampled = t.regions % 64 == 0;
    const check::CheckedRefinement<D> checked = check::refine_and_check(grid, zone, opt, {}, sampled);
    t.external_checks += sampled;
    std::vector<check::Report> reports = checked.reports;
    if (t.regions % 64 == 0) {
      reports.push_back(check::same_mesh(checked.result.mesh, two_refine(grid, zone, opt).mesh));
      ++t.determinism_runs;
    }
    for (const check::Report& r : reports)
      if (!r.ok) {
        std::cout << "FAILED: claim " << check::claim_name(r.claim) << " on region mask " << mask << " (Alternative "
                  << to_char(alt) << "):\n  " << r.first << "\n"
                  << pillow_test::picture(region);
        return 1;
      }
    const auto traits = pillow_test::traits(region);
    ++t.regions;
    t.concave += traits.concave;
    t.touching += traits.touches_boundary;
    t.with_repairs += !checked.result.repairs.empty();
    const check::CellLocality loc = check::cell_locality(checked.result.mesh, zone);
    t.untiled += loc.untiled_cells > 0;
    t.strays += loc.centroids_outside > 0;
    t.urz_strays += loc.urz_centroids_outside > 0;
    for (ElementId e = 0; e < checked.result.mesh.element_count(); ++e)
      t.min_scaled_jacobian = std::min(t.min_scaled_jacobian, element_scaled_jacobian(checked.result.mesh, e));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "grid ";
  for (int d = 0; d < D; ++d) std::cout << (d ? "x" : "") << extents[d];
  std::cout << ", Alternative " << to_char(alt) << (refinement == 3 ? ", three-refinement" : "") << ", shard " << shard << "/" << shards << ": " << t.regions
            << " regions, claims C1-C6 hold on every one, C7 on " << t.determinism_runs << " re-runs, pillowref check on "
            << t.external_checks << "; " << t.concave
            << " concave, " << t.touching << " touching the boundary, " << t.with_repairs
            << " needed a manifold or saddle repair; not claims: " << t.untiled
            << " with a cell not tiled exactly by its own descendants, " << t.strays
            << " with an element centroid outside its own cell (" << t.urz_strays
            << " of an Ω_URZ cell); min scaled Jacobian " << std::fixed << std::setprecision(4) << t.min_scaled_jacobian
            << "; " << std::setprecision(1) << seconds << " s\n";
  return 0;
}

/// Two nested levels, one of them enumerated (see the file's comment).
template <int D>
int run_nested(const Index<D>& extents, Alternative alt, bool enumerate_fine, int shard, int shards) {
  pillow_test::RegionCase<D> region;
  region.extents = extents;
  const std::int64_t cells = region.cell_count();
  if (cells > 24) throw std::invalid_argument("an exhaustive check of more than 24 cells would take too long");
  Index<D> coarse_ext = extents;
  if (enumerate_fine)
    for (int d = 0; d < D; ++d) {
      if (extents[d] % 2) throw std::invalid_argument("--nested fine needs even extents (level 2 of a whole grid)");
      coarse_ext[d] = extents[d] / 2;
    }
  const auto grid = std::make_shared<const StructuredGrid<D>>(coarse_ext);
  RefinementOptions opt;
  opt.alternative = alt;
  SmoothOptions none;
  none.method = SmoothMethod::None;
  const int margin = nesting_margin<D>(alt);
  std::int64_t regions = 0, skipped = 0, external = 0, level2_cells = 0;
  double min_sj = 2;
  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t mask = shard; mask < (std::int64_t{1} << cells); mask += shards) {
    region.selected.assign(static_cast<std::size_t>(cells), 0);
    for (std::int64_t c = 0; c < cells; ++c)
      region.selected[static_cast<std::size_t>(c)] = static_cast<char>(mask >> c & 1);
    UniformRefinementZone<D> z1(coarse_ext);
    if (enumerate_fine)
      z1.set_box(Index<D>{}, coarse_ext, true);
    else
      z1 = region.zone();
    if (z1.empty()) continue;
    const app::LevelRegion<D> level2 = [&](int, const StructuredGrid<D>& g, const UniformRefinementZone<D>& coarser) {
      if (enumerate_fine) return region.zone();
      UniformRefinementZone<D> z(g.extents());
      for (std::int64_t c = 0; c < z.cell_count(); ++c)
        if (nests<D>(coarser, z.index(c), margin)) z.set(c, true);
      return z;
    };
    if (enumerate_fine && region.zone().empty()) continue;
    if (!enumerate_fine && level2(2, StructuredGrid<D>(children(z1).extents()), z1).empty()) {
      ++skipped;
      continue;
    }
    const bool sampled = regions % 64 == 0;
    const app::NestedRefined<D> r = app::refine_nested<D>(grid, z1, 2, level2, opt, none, sampled);
    external += sampled;
    for (const check::Report& rep : r.summary.claims)
      if (!rep.ok) {
        std::cout << "FAILED: claim " << check::claim_name(rep.claim) << " at level " << rep.level
                  << " on region mask " << mask << " (Alternative " << to_char(alt) << ", nested "
                  << (enumerate_fine ? "fine" : "coarse") << "):\n  " << rep.first << "\n"
                  << pillow_test::picture(region);
        return 1;
      }
    ++regions;
    level2_cells += r.summary.levels[1].region_cells;
    min_sj = std::min(min_sj, r.summary.min_scaled_jacobian);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "two nested levels, " << (enumerate_fine ? "every level-2 region of grid " : "every level-1 region of grid ");
  for (int d = 0; d < D; ++d) std::cout << (d ? "x" : "") << extents[d];
  std::cout << ", Alternative " << to_char(alt) << ", shard " << shard << "/" << shards << ": " << regions
            << " regions (" << skipped << " admitting no level-2 cell skipped), " << level2_cells
            << " level-2 cells in all; claims C1-C6 hold on every one at both levels, with C4 across them, pillowref "
               "check on "
            << external << "; min scaled Jacobian " << std::fixed << std::setprecision(4) << min_sj << "; "
            << std::setprecision(1) << seconds << " s\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Exhaustive small-scope check of every claim over every region of a small grid"};
  std::string grid_text, alt_text = "D", shard_text = "0/1";
  int refinement = 2, levels = 1;
  std::string nested = "fine";
  app.add_option("--grid", grid_text, "grid extents, e.g. 4x4 or 3x3x2")->required();
  app.add_option("--alternative", alt_text, "A, B, C or D");
  app.add_option("--shard", shard_text, "k/n: check the masks equal to k modulo n");
  app.add_option("--refinement", refinement, "2 (two-refinement) or 3 (three-refinement)")->check(CLI::IsMember({2, 3}));
  app.add_option("--levels", levels, "1, or 2: two nested levels (see --nested)")->check(CLI::IsMember({1, 2}));
  app.add_option("--nested", nested, "with --levels 2: fine (enumerate level 2) or coarse (enumerate level 1)")
      ->check(CLI::IsMember({"fine", "coarse"}));
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<int> ext;
    std::stringstream ss(grid_text);
    for (std::string part; std::getline(ss, part, 'x');) ext.push_back(std::stoi(part));
    const auto alt = parse_alternative(alt_text);
    if (!alt) throw std::invalid_argument("--alternative " + alt_text + ": expected A, B, C or D");
    const auto slash = shard_text.find('/');
    if (slash == std::string::npos) throw std::invalid_argument("--shard " + shard_text + ": expected k/n");
    const int shard = std::stoi(shard_text.substr(0, slash)), shards = std::stoi(shard_text.substr(slash + 1));
    if (shards < 1 || shard < 0 || shard >= shards)
      throw std::invalid_argument("--shard " + shard_text + ": need 0 <= k < n");
    if (levels == 2 && ext.size() == 2) return run_nested<2>({ext[0], ext[1]}, *alt, nested == "fine", shard, shards);
    if (levels == 2 && ext.size() == 3)
      return run_nested<3>({ext[0], ext[1], ext[2]}, *alt, nested == "fine", shard, shards);
    if (ext.size() == 2) return run<2>({ext[0], ext[1]}, *alt, refinement, shard, shards);
    if (ext.size() == 3) return run<3>({ext[0], ext[1], ext[2]}, *alt, refinement, shard, shards);
    throw std::invalid_argument("--grid " + grid_text + ": expected 2 or 3 extents");
  } catch (const std::exception& e) {
    std::cerr << "exhaustive_regions: " << e.what() << "\n";
    return 2;
  }
}
