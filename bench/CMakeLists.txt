# Micro-benchmarks (Google Benchmark, Debian's libbenchmark-dev). Built only with
# -DTILTSIM_BUILD_BENCHMARKS=ON, never run by CTest: `build/bench/tiltsim_bench`.
find_package(benchmark REQUIRED)

add_executable(tiltsim_bench
  bench_main.cpp
  bench_fixtures.cpp
  bench_step.cpp
  bench_stages.cpp
  bench_csv.cpp
  bench_config.cpp
  bench_libm.cpp
  bench_allocation.cpp
)
target_link_libraries(tiltsim_bench PRIVATE tiltsim_core benchmark::benchmark tiltsim_options)
target_compile_definitions(tiltsim_bench PRIVATE TILTSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
