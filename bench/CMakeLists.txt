# Benchmarks: a separate target that prints figures (never run by the tests).
find_package(benchmark REQUIRED)
add_executable(check_benchmark check_benchmark.cpp)
target_link_libraries(check_benchmark PRIVATE benchmark::benchmark)
pillow_use_front_ends(check_benchmark)
add_executable(adapt_benchmark adapt_benchmark.cpp)
target_link_libraries(adapt_benchmark PRIVATE benchmark::benchmark)
pillow_use_front_ends(adapt_benchmark)
