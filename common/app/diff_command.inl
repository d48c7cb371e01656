#pragma once
/// @file diff_command.inl
/// Body of diff_report_d() (diff_command.hpp).

#include "diff_command.hpp"

namespace pillow::app {

template <int D>
check::DiffReport diff_report_d(const DiffRequest& q, const RefineRequest& region, const io::ReadMesh& theirs,
                                const std::string& reference_file, const io::ReadMesh& reference) {
  auto [grid, zone] = build_problem<D>(region, false);
  const check::OriginalDomain<D> domain = check::original_from_grid<D>(grid, zone.empty() ? nullptr : &zone);
  return in_phase("comparing " + q.theirs + " with " + reference_file, [&] {
    check::MeshCheckOptions opt = q.options;
    opt.expect = region.refinement;
    return check::diff_refinements<D>(theirs, q.theirs, reference, reference_file, domain, opt, q.by);
  });
}

}  // namespace pillow::app
