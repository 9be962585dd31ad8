include(GoogleTest)

# Labels: `ctest -L unit` runs the tests that simulate nothing (seconds); every other test, which records a
# run or calls `coral`, is `integration` (a test file not listed here is one).
set(coral_unit_tests test_robot_model test_scenario test_dataset test_radar_ego_velocity test_odometry_factors
    test_sliding_window_odometry test_result_tables test_plots test_run_spec
    test_input_limits test_terrain_pieces test_run_folder test_fault_schedule test_view_culling test_foothold_spot
    test_shank_clearance test_shank_contact_log)

# One executable per test file; each gets its own CTest entries through gtest_discover_tests.
function(coral_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} coral_common GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CORAL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set(label integration)
  if(name IN_LIST coral_unit_tests)
    set(label unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
endfunction()

coral_test(test_robot_model mujoco::mujoco Eigen3::Eigen ${urdfdom_LIBRARIES})
target_include_directories(test_robot_model PRIVATE ${urdfdom_INCLUDE_DIRS})

# Scenario parsing, route and world building (sim/scenario, sim/route, sim/actors, sim/world).
coral_test(test_scenario coral_sim)
coral_test(test_terrain_pieces coral_sim)  # cross slopes, spirals, open risers, turning landings, walkable limits
coral_test(test_route coral_sim)
coral_test(test_world coral_sim)
coral_test(test_foothold_spot coral_sim)
coral_test(test_shank_clearance coral_sim)  # the knee from the links, the shank over a nose, the rolling foot
coral_test(test_shank_contact_log coral_sim)  # where a shank touched: one episode per touch
coral_test(test_walking coral_sim)
coral_test(test_terrain_matrix coral_sim)  # issue 13: the terrain range, one CTest case per cell (ctest -j2)
coral_test(test_mujoco_messages coral_sim)
coral_test(test_occluder coral_sim)
coral_test(test_run_summary coral_sim nlohmann_json::nlohmann_json)
coral_test(test_atomic_file coral_common)
coral_test(test_dataset coral_messages)
# The readers' size limits and the places of errors that had none (sim/scenario, messages/dataset, URDF).
coral_test(test_input_limits coral_sim coral_estimator)
coral_test(test_run_folder coral_messages)  # the run folder's files besides the dataset (messages/run_folder)
coral_test(test_fault_schedule coral_sim)
coral_test(test_sensors coral_sensors)
coral_test(test_sensor_errors coral_sensors)
coral_test(test_radar coral_sensors)
coral_test(test_radar_mechanisms coral_sensors)
coral_test(test_radar_golden coral_experiments)  # the ideal profile records the earlier radar, bit for bit
coral_test(test_radar_ego_velocity coral_estimator)
# Both RANSACs on a real TI recording, read with Debian's ROS 1 bag library (librosbag-storage-dev; its headers
# include pluginlib's, class_loader's and rcpputils', which Debian installs in folders of their own).
find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage REQUIRED)
find_library(ROSCPP_SERIALIZATION_LIBRARY roscpp_serialization REQUIRED)
find_library(ROSTIME_LIBRARY rostime REQUIRED)
find_library(ROS_CPP_COMMON_LIBRARY cpp_common REQUIRED)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
coral_test(test_real_radar_recording coral_estimator ${ROSBAG_STORAGE_LIBRARY} ${ROSCPP_SERIALIZATION_LIBRARY}
           ${ROSTIME_LIBRARY} ${ROS_CPP_COMMON_LIBRARY} ${CONSOLE_BRIDGE_LIBRARY})
target_include_directories(test_real_radar_recording SYSTEM PRIVATE /usr/include/pluginlib /usr/include/class_loader
                           /usr/include/rcpputils /usr/include/rcutils /usr/include/ament_index_cpp)
coral_test(test_odometry_factors coral_estimator)
coral_test(test_sliding_window_odometry coral_estimator)
coral_test(test_trajectory_metrics coral_eval coral_sim)  # coral_sim: a real ground truth to score
target_compile_definitions(test_trajectory_metrics PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")  # `coral eval` end to end
add_dependencies(test_trajectory_metrics coral)
coral_test(test_result_tables coral_eval)
coral_test(test_leg_kinematics coral_experiments)
coral_test(test_leg_velocity coral_experiments)
coral_test(test_leg_velocity_scale coral_experiments)
coral_test(test_mechanism_figures coral_experiments)  # what each error mechanism leaves in a recording
coral_test(test_attitude_filter coral_experiments)
coral_test(test_ekf_rio coral_experiments)
coral_test(test_imu_spectrum coral_experiments)  # the accelerometer spectrum at rest and trotting
# Off-screen rendering, video and plots (render/): a short run simulated in the test, then rendered.
coral_test(test_render coral_experiments)
coral_test(test_plots coral_render)
coral_test(test_view_culling coral_render)
# The paper's six sequences (routes against Table I) and the stress scenarios (walked to the end).
coral_test(test_sequences coral_sim)
coral_test(test_graph_odometry coral_experiments)
coral_test(test_odometry_replay coral_experiments)  # the method table and the one replay
# The paper's claims as regressions on a CI-sized experiment, and `coral ablate` end to end.
coral_test(test_paper_claims coral_experiments)
target_compile_definitions(test_paper_claims PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
add_dependencies(test_paper_claims coral)
# The radar ego-velocity's stated covariance against its errors on every recorded short scenario.
coral_test(test_frontend_consistency coral_experiments)
coral_test(test_run_spec coral_experiments)  # the scenario file's `estimate:` section, beside the scenario
coral_test(test_coral_run coral_experiments nlohmann_json::nlohmann_json)
target_compile_definitions(test_coral_run PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
add_dependencies(test_coral_run coral)
# Sweeps: seeds, scenario keys, claims over seeds, error attribution (experiments/sweep_*), and the Slurm
# executor on a one-node cluster started by the test (skipped outside CI where it cannot start).
coral_test(test_sweep coral_experiments nlohmann_json::nlohmann_json)
target_compile_definitions(test_sweep PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
add_dependencies(test_sweep coral)
coral_test(test_slurm_executor)
target_compile_definitions(test_slurm_executor PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
add_dependencies(test_slurm_executor coral)
# ROS 1 bags (bag/): a simulated run through a bag and back, broken bags, the real TI radar recording, and
# the radar statistics. These link the ROS 1 headers, which compile as C++17 only (bag/CMakeLists.txt).
function(coral_bag_test name)
  coral_test(${name} coral_bag coral_ros1 ${ARGN})
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17)
  target_compile_definitions(${name} PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
  add_dependencies(${name} coral)
endfunction()
coral_bag_test(test_bag_round_trip)
target_compile_definitions(test_bag_round_trip PRIVATE BAG_TOPICS_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/bag_topics.py")
coral_bag_test(test_bag_broken)
coral_test(test_bag_real_recording coral_experiments)
target_compile_definitions(test_bag_real_recording PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
add_dependencies(test_bag_real_recording coral)
coral_test(test_radar_stats coral_experiments)
# The golden runs: two scenarios, two seeds, ideal sensors; every file and score against tests/data/golden/.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the run files (libssl-dev)
coral_test(test_golden coral_experiments OpenSSL::Crypto)
# The layering (docs/architecture.md): which folder may include which, checked from the sources.
add_test(NAME include_rules COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/scripts/check_include_rules.cmake)
set_tests_properties(include_rules PROPERTIES LABELS unit)
# No function over 100 lines but the tables of data in scripts/function_length_allow.txt (universal-ctags
# finds each function's first and last line); and the check itself, on a fixture it writes, fails as it should.
add_test(NAME function_length COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         "-DDIRS=apps;bag;common;estimator;eval;experiments;messages;render;sensors;sim;bench;tests"
         -DALLOW=${PROJECT_SOURCE_DIR}/scripts/function_length_allow.txt
         -P ${PROJECT_SOURCE_DIR}/scripts/check_function_length.cmake)
add_test(NAME function_length_self_test COMMAND ${CMAKE_COMMAND} -DSELF_TEST=ON
         -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/function_length_fixture
         -P ${PROJECT_SOURCE_DIR}/scripts/check_function_length.cmake)
set_tests_properties(function_length function_length_self_test PROPERTIES LABELS unit)
# The physical error mechanisms (sim/imu_mount, foot_compression, touchdown_slip, kinematic_calibration).
coral_test(test_physical_mechanisms coral_sim)
# Every unit-labelled test's executable, so scripts/sanitize.sh builds those alone.
add_custom_target(unit_tests)
add_dependencies(unit_tests ${coral_unit_tests})
# Seeded fuzzing of the scenario, dataset, TUM and bag readers through `coral` (mutators in fuzz_mutators.hpp).
coral_test(test_fuzz_readers)
target_compile_definitions(test_fuzz_readers PRIVATE CORAL_BINARY="$<TARGET_FILE:coral>")
add_dependencies(test_fuzz_readers coral)
