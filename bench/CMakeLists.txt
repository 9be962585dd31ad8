# Benchmarks (Google Benchmark). Performance targets are ratios measured in one run, never timed tests.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE coral_sensors coral_sim benchmark::benchmark)
add_executable(bench_radar bench_radar.cpp)
target_link_libraries(bench_radar PRIVATE coral_sensors benchmark::benchmark)
add_executable(bench_ego_velocity bench_ego_velocity.cpp)
target_link_libraries(bench_ego_velocity PRIVATE coral_estimator benchmark::benchmark)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE coral_render coral_sensors coral_sim benchmark::benchmark)
