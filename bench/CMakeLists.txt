# Benchmarks (Google Benchmark). Performance targets are ratios measured in one run, never timed tests.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE coral_sim benchmark::benchmark)
