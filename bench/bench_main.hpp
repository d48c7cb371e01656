#pragma once
/// @file bench_main.hpp
/// The benchmarks' main: `--smoke` registers every benchmark once at a tiny
/// size (the ctest bench.smoke, so that the benchmarks cannot rot); without
/// it, the sizes that scripts/bench.sh reports. Other arguments go to Google
/// Benchmark.
#include <benchmark/benchmark.h>

#include <cstring>

namespace pillow::bench {

/// Strip `--smoke`, register (register_all(smoke)), run what Google Benchmark's flags select.
inline int run(int argc, char** argv, void (*register_all)(bool smoke)) {
  bool smoke = false;
  int kept = 0;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strcmp(argv[i], "--smoke") == 0)
      smoke = true;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  register_all(smoke);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace pillow::bench
