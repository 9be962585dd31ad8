# sim: world building from a scenario, terrain, actors, the gait controller, ground truth, the step loop.
add_library(coral_sim
  scenario.cpp
  error_mechanisms.cpp
  route.cpp
  actors.cpp
  world.cpp
  terrain_probe.cpp
  foothold_spot.cpp
  shank_clearance.cpp
  shank_contact_log.cpp
  gait_controller.cpp
  route_follower.cpp
  foot_contacts.cpp
  imu_mount.cpp
  foot_compression.cpp
  touchdown_slip.cpp
  kinematic_calibration.cpp
  ground_truth.cpp
  scene_log.cpp
  fault_schedule.cpp
  simulation.cpp
  mujoco_messages.cpp
)
# coral_messages: the run folder's files (ground truth, actors) are written through messages/run_folder, and the
# fault schedule hands the dataset its fault windows.
target_link_libraries(coral_sim PUBLIC coral_common coral_yaml coral_messages mujoco::mujoco Eigen3::Eigen yaml-cpp)
target_link_libraries(coral_sim PRIVATE nlohmann_json::nlohmann_json)  # summary.json
