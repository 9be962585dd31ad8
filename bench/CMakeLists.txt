# Benchmarks (Google Benchmark). Performance targets are ratios measured in one run, never timed tests.

# One executable per benchmark file, linked with the libraries it measures.
function(coral_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} coral_common benchmark::benchmark)
endfunction()

coral_bench(bench_sim coral_sensors coral_sim)
coral_bench(bench_radar coral_sensors)
coral_bench(bench_ego_velocity coral_estimator)
coral_bench(bench_leg_velocity coral_estimator)
coral_bench(bench_eval coral_eval)
coral_bench(bench_render coral_experiments)
coral_bench(bench_odometry coral_experiments)
coral_bench(bench_sensor_mechanisms coral_sensors coral_sim)
coral_bench(bench_bag coral_bag)
coral_bench(bench_leg_velocity_scale coral_experiments)
coral_bench(bench_foothold coral_sim)
