#pragma once
/// @file claims.inl
/// Bodies of claims.hpp: every claim of the register on one refinement.

#include "claims.hpp"

namespace pillow::check {

template <int D>
std::vector<Report> check_result(const RefinementResult<D>& r, const UniformRefinementZone<D>& urz, Report pairing,
                                 const Report& pillows) {
  std::vector<Report> out;
  out.push_back(all_cubes(r.mesh));
  out.push_back(conformal(r.mesh));
  pairing.claim = Claim::PairingRule;
  out.push_back(std::move(pairing));
  Report counts = element_counts(r, urz);
  if (!pillows.ok) counts.fail(pillows.first);
  out.push_back(std::move(counts));
  out.push_back(positive_jacobians(r.mesh));
  out.push_back(geometry_preserved(r.mesh, urz));
  return out;
}

template <int D>
CheckedRefinement<D> refine_and_check(std::shared_ptr<const StructuredGrid<D>> grid,
                                      const UniformRefinementZone<D>& urz, const RefinementOptions& opt,
                                      const RefinementObserver<D>& observer, bool external, Materialise how,
                                      const BeforeWindow<D>& before_window) {
  Report pairing, pillows;
  std::int64_t before = 0;
  // One sweep's observer; a windowed refinement may sweep more than once, each sweep's reports afresh.
  auto sweep_observer = [&](int) {
    pairing = Report{};
    pillows = Report{};
    RefinementObserver<D> obs;
    obs.selected = [&](const Mesh<D>& mesh, const ShrinkSet& s, int pass, RefinementRule rule) {
      const PairingContext ctx{pass,
                               rule,
                               opt.pair_offset,
                               uses_congruence(opt.alternative),
                               opt.saddle_repair,
                               opt.selection == ShrinkSetSelection::Element,
                               opt.refinement == 3 ? 1 : 2};
      pairing_rule(mesh, urz, s, ctx, pairing);
      before = mesh.element_count();
      if (observer.selected) observer.selected(mesh, s, pass, rule);
    };
    obs.pillowed = [&](const Mesh<D>& mesh, const ShrinkSet& s, const PairRecord& rec) {
      if (mesh.element_count() - before != static_cast<std::int64_t>(s.surface.size()))
        pillows.fail("the pillow of pass X" + std::to_string(rec.pass + 1) + ", layer " +
                     std::to_string(rec.pair.first_layer) + " added " + std::to_string(mesh.element_count() - before) +
                     " elements for |F| = " + std::to_string(s.surface.size()));
      if (observer.pillowed) observer.pillowed(mesh, s, rec);
    };
    return obs;
  };
  const bool windowed = refines_on_window(how, *grid, urz);
  CheckedRefinement<D> out{windowed ? two_refine_on_window<D>(grid, urz, opt, sweep_observer, before_window)
                                    : two_refine<D>(grid, urz, opt, sweep_observer(0)),
                           {}};
  out.reports = check_result(out.result, urz, std::move(pairing), pillows);
  const bool on_window = !out.result.mesh.window().is_whole(grid->extents());
  if (external)
    out.reports.push_back(
        external_check_claim(check_refinement(out.result.mesh, urz, refines_every_axis<D>(opt), opt.refinement)));
  // A failure's report names the elements of the mesh it was found on: the whole grid's, for the user.
  if (on_window && !out.ok()) {
    if (before_window) before_window(CellWindow<D>::whole(grid->extents()));
    return refine_and_check<D>(grid, urz, opt, observer, external, Materialise::WholeGrid);
  }
  return out;
}

}  // namespace pillow::check
