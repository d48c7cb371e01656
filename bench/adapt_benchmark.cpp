// Benchmark (Google Benchmark; a separate target, not a test): `pillowref
// adapt` of a sphere in an n^3 grid over L nested levels (issue 17), every
// claim of every level, C4 across them and the external check included, no
// smoothing, nothing written. Prints the wall and CPU time, the final mesh's
// elements and elements per CPU-second; run build/bench/adapt_benchmark.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unistd.h>

#include "bench_main.hpp"
#include "common/app/adapt_command.hpp"

using namespace pillow;

namespace {

void BM_adapt_sphere(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), levels = static_cast<int>(state.range(1));
  app::AdaptRequest q;
  q.base.grid = {n, n, n};
  q.base.smooth = SmoothMethod::None;
  q.base.quiet = true;
  const double c = n / 2.0;
  std::ostringstream sphere;
  sphere << "sphere:" << c << "," << c << "," << c << "," << 0.3125 * n;
  q.geometry = {sphere.str()};
  q.levels = levels;
  std::int64_t elements = 0;
  for (auto _ : state) {
    std::ostringstream out, err;
    if (app::run_adapt<3>(q, out, err) != 0) state.SkipWithError("a claim failed");
    benchmark::DoNotOptimize(elements);
  }
  // The element count, from a second run's summary (not timed).
  q.base.summary =
      (std::filesystem::temp_directory_path() / ("pillowref-bench-adapt-" + std::to_string(getpid()) + ".json")).string();
  std::ostringstream out, err;
  app::run_adapt<3>(q, out, err);
  std::ifstream in(q.base.summary);
  const std::string json((std::istreambuf_iterator<char>(in)), {});
  const auto at = json.find("\"elements\": ");
  elements = at == std::string::npos ? 0 : std::stoll(json.substr(at + 12));
  state.counters["elements"] = static_cast<double>(elements);
  state.counters["elements_per_s"] =
      benchmark::Counter(static_cast<double>(elements) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// 16^3 over 2 levels; 32^3 over 3 levels (the case: about 1.4
/// million hexes, 3 GB); smoke: 8^3 over 2 levels.
void register_all(bool smoke) {
  auto* b = benchmark::RegisterBenchmark("BM_adapt_sphere", BM_adapt_sphere)->Unit(benchmark::kSecond)->Iterations(1);
  if (smoke)
    b->Args({8, 2});
  else
    b->Args({16, 2})->Args({32, 3});
}

}  // namespace

int main(int argc, char** argv) { return pillow::bench::run(argc, argv, register_all); }
