// Benchmarks (Google Benchmark; a separate target, not a test) of issue 15's
// figures for two-refinement itself: the ball series (radius n/4 in n^3), a
// fixed 8^3 box in ever larger grids, 2D balls, the default smoothing, the
// share of each phase of `pillowref refine`, and the throughput of the
// property tests' random regions. Every refinement runs every claim (C1-C6)
// and the external check, as `pillowref refine` does; nothing is written to
// disk. Rates are per CPU-second. `refine_benchmark --smoke` runs each once at
// a tiny size (the ctest bench.smoke, so that the benchmarks cannot rot);
// scripts/bench.sh runs the full sizes and prints one table.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <optional>
#include <sstream>
#include <string>

#include "bench_main.hpp"
#include "common/app/summary.hpp"
#include "common/check/claims.hpp"
#include "common/check/external/check_refinement.hpp"
#include "common/io/vtk_writer.hpp"
#include "common/smooth/smooth.hpp"

using namespace pillow;

namespace {

/// CPU time of this process (both cores' worth when threads run).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The cells of an n^D grid whose centre lies within radius r of the grid's centre (index space).
template <int D>
UniformRefinementZone<D> ball(const StructuredGrid<D>& grid, double r) {
  UniformRefinementZone<D> z(grid.extents());
  for (std::int64_t c = 0; c < grid.cell_count(); ++c) {
    const Index<D> i = grid.cell_index(c);
    double d2 = 0;
    for (int a = 0; a < D; ++a) d2 += (i[a] + 0.5 - grid.extents()[a] / 2.0) * (i[a] + 0.5 - grid.extents()[a] / 2.0);
    if (d2 < r * r) z.set(c, true);
  }
  return z;
}

template <int D>
Index<D> cube_extents(int n) {
  Index<D> e;
  e.fill(n);
  return e;
}

/// Refinement, C1-C6 and the external check: what `pillowref refine --smooth none` does before it summarises, on a
/// window around the zone as `refine` makes it (kernel/refinement_window.hpp). Returns the whole mesh's element
/// count (the cells beyond the window one each).
template <int D>
std::int64_t refine_checked(const std::shared_ptr<const StructuredGrid<D>>& grid, const UniformRefinementZone<D>& z,
                            benchmark::State& state, const RefinementOptions& opt = {}) {
  const auto r = check::refine_and_check<D>(grid, z, opt, {}, true, Materialise::Window);
  if (!r.ok()) state.SkipWithError("a claim failed");
  const Mesh<D>& m = r.result.mesh;
  return m.element_count() + (grid->cell_count() - m.window().cell_count());
}

/// Ball of radius n/4 in n^D (the series).
template <int D>
void BM_ball(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = std::make_shared<const StructuredGrid<D>>(cube_extents<D>(n));
  const UniformRefinementZone<D> z = ball<D>(*grid, n / 4.0);
  std::int64_t elements = 0;
  for (auto _ : state) elements = refine_checked<D>(grid, z, state);
  state.counters["elements"] = static_cast<double>(elements);
  state.counters["elements_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(elements), benchmark::Counter::kIsIterationInvariantRate);
}

/// A fixed 8^3 box at the centre of an n^3 grid: the cost of the cells nobody selected.
void BM_box_in_grid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = std::make_shared<const StructuredGrid<3>>(cube_extents<3>(n));
  UniformRefinementZone<3> z(grid->extents());
  z.set_box({n / 2 - 4, n / 2 - 4, n / 2 - 4}, {n / 2 + 4, n / 2 + 4, n / 2 + 4}, true);
  std::int64_t elements = 0;
  for (auto _ : state) elements = refine_checked<3>(grid, z, state);
  state.counters["elements"] = static_cast<double>(elements);
  state.counters["grid_cells"] = static_cast<double>(grid->cell_count());
}

/// The default smoothing (optimize, scope created) of the refined n^3 ball, beside its refinement's time.
void BM_smooth_ball(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = std::make_shared<const StructuredGrid<3>>(cube_extents<3>(n));
  const UniformRefinementZone<3> z = ball<3>(*grid, n / 4.0);
  double refine_s = 0, smooth_s = 0, before = 0, after = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const double t0 = cpu_seconds();
    auto r = check::refine_and_check<3>(grid, z, RefinementOptions{});
    refine_s = cpu_seconds() - t0;
    state.ResumeTiming();
    const double t1 = cpu_seconds();
    const SmoothReport s = smooth(r.result.mesh, SmoothOptions{});
    smooth_s = cpu_seconds() - t1;
    before = s.min_scaled_jacobian_before;
    after = s.min_scaled_jacobian_after;
  }
  state.counters["refine_cpu_s"] = refine_s;
  state.counters["smooth_over_refine"] = smooth_s / refine_s;
  state.counters["min_sj_before"] = before;
  state.counters["min_sj_after"] = after;
}

/// One run of `pillowref refine --smooth none --whole-grid` split into its
/// phases (CPU seconds each, and their shares of the whole; the whole grid, as
/// the series of these shares began): the kernel's passes; the
/// claims C1-C6 (refine_and_check without the external check, less the
/// kernel); the external check; the summary; binary .vtu into memory. The
/// kernel and refine_and_check each take the least of three runs: the claims
/// are their difference, and one run's noise in the kernel (about 2 %) would
/// be a fifth of the claims' share.
void BM_phases_ball(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto grid = std::make_shared<const StructuredGrid<3>>(cube_extents<3>(n));
  const UniformRefinementZone<3> z = ball<3>(*grid, n / 4.0);
  double kernel = 0, claims = 0, external = 0, summary = 0, write = 0, c1 = 0, c2 = 0, c4 = 0, c5 = 0, c6 = 0;
  for (auto _ : state) {
    double t = 0, with_claims = INFINITY;
    kernel = INFINITY;
    std::optional<check::CheckedRefinement<3>> checked;
    for (int run = 0; run < 3; ++run) {
      t = cpu_seconds();
      { benchmark::DoNotOptimize(two_refine<3>(grid, z, RefinementOptions{}).mesh.element_count()); }
      kernel = std::min(kernel, cpu_seconds() - t);
      checked.reset();
      t = cpu_seconds();
      checked.emplace(check::refine_and_check<3>(grid, z, RefinementOptions{}, {}, false));
      with_claims = std::min(with_claims, cpu_seconds() - t);
    }
    const auto& r = *checked;
    claims = with_claims - kernel;
    // The claims that run after the passes, each again on its own; C3 (during the passes) is the rest.
    t = cpu_seconds();
    benchmark::DoNotOptimize(check::all_cubes<3>(r.result.mesh).ok);
    c1 += cpu_seconds() - t;
    t = cpu_seconds();
    benchmark::DoNotOptimize(check::conformal<3>(r.result.mesh).ok);
    c2 += cpu_seconds() - t;
    t = cpu_seconds();
    benchmark::DoNotOptimize(check::element_counts<3>(r.result, z).ok);
    c4 += cpu_seconds() - t;
    t = cpu_seconds();
    benchmark::DoNotOptimize(check::positive_jacobians<3>(r.result.mesh).ok);
    c5 += cpu_seconds() - t;
    t = cpu_seconds();
    benchmark::DoNotOptimize(check::geometry_preserved<3>(r.result.mesh, z).ok);
    c6 += cpu_seconds() - t;
    t = cpu_seconds();
    const auto ext = check::check_refinement<3>(r.result.mesh, z);
    external = cpu_seconds() - t;
    if (!r.ok() || !ext.ok()) state.SkipWithError("a claim failed");
    t = cpu_seconds();
    benchmark::DoNotOptimize(summarize<3>(r.result, z, Alternative::D, &r.reports).elements);
    summary = cpu_seconds() - t;
    t = cpu_seconds();
    std::ostringstream o;
    io::write_vtu<3>(o, io::MeshArrays<3>{r.result.mesh.points(), r.result.mesh.elements()},
                     io::cell_fields<3>(r.result.mesh, z), io::Encoding::Binary);
    write = cpu_seconds() - t;
    state.counters["elements"] = static_cast<double>(r.result.mesh.element_count());
  }
  const double total = kernel + claims + external + summary + write;
  state.counters["total_cpu_s"] = total;
  state.counters["kernel_pct"] = 100 * kernel / total;
  state.counters["claims_pct"] = 100 * claims / total;
  state.counters["external_pct"] = 100 * external / total;
  state.counters["C1_pct"] = 100 * c1 / total;
  state.counters["C2_pct"] = 100 * c2 / total;
  state.counters["C3_pct"] = 100 * (claims - c1 - c2 - c4 - c5 - c6) / total;
  state.counters["C4_pct"] = 100 * c4 / total;
  state.counters["C5_pct"] = 100 * c5 / total;
  state.counters["C6_pct"] = 100 * c6 / total;
  state.counters["summary_pct"] = 100 * summary / total;
  state.counters["write_pct"] = 100 * write / total;
}

/// splitmix64: a platform-independent stream for the random regions.
std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The property tests' kind of case: a grid of 1 to `max` cells per axis, a
/// random density in 5-60 %, every claim; reports regions per CPU-second.
void BM_random_regions(benchmark::State& state) {
  const int max = static_cast<int>(state.range(0));
  std::uint64_t seed = 20261217;
  std::int64_t regions = 0;
  for (auto _ : state) {
    Index<3> e;
    for (int a = 0; a < 3; ++a) e[a] = 1 + static_cast<int>(splitmix(seed) % static_cast<std::uint64_t>(max));
    const auto grid = std::make_shared<const StructuredGrid<3>>(e);
    UniformRefinementZone<3> z(e);
    const std::uint64_t percent = 5 + splitmix(seed) % 56;
    while (z.size() == 0)  // an empty draw is drawn again: every region counted is refined
      for (std::int64_t c = 0; c < grid->cell_count(); ++c) z.set(c, splitmix(seed) % 100 < percent);
    RefinementOptions opt;
    opt.alternative = static_cast<Alternative>(splitmix(seed) % 4);
    refine_checked<3>(grid, z, state, opt);
    ++regions;
  }
  state.counters["regions_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(regions), benchmark::Counter::kIsRate);
}

/// Every benchmark at the sizes of issue 15, or (smoke) once at a tiny size.
void register_all(bool smoke) {
  auto sizes = [smoke](benchmark::internal::Benchmark* b, std::initializer_list<int> full, int tiny) {
    if (smoke) {
      b->Arg(tiny)->Iterations(1);
    } else {
      for (int n : full) b->Arg(n);
    }
    b->Unit(benchmark::kMillisecond);
  };
  sizes(benchmark::RegisterBenchmark("ball3", BM_ball<3>), {16, 32, 64, 96}, 8);
  sizes(benchmark::RegisterBenchmark("box8_in_grid", BM_box_in_grid), {32, 64, 128, 256}, 12);
  sizes(benchmark::RegisterBenchmark("ball2", BM_ball<2>), {128, 256, 512, 1024}, 16);
  sizes(benchmark::RegisterBenchmark("smooth_ball3", BM_smooth_ball)->Iterations(1), {32}, 8);
  sizes(benchmark::RegisterBenchmark("phases_ball3", BM_phases_ball)->Iterations(1), {64}, 8);
  auto* regions = benchmark::RegisterBenchmark("random_regions", BM_random_regions);
  if (smoke)
    regions->Arg(3)->Iterations(20);
  else
    regions->Arg(6)->Iterations(2000);
}

}  // namespace

int main(int argc, char** argv) { return pillow::bench::run(argc, argv, register_all); }
