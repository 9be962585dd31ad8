# estimator: sees only messages/ and the robot's URDF, never sim/ or sensors/ (as on a real robot).
add_library(coral_estimator
  radar_ego_velocity.cpp
  attitude_filter.cpp
  ekf_rio.cpp
)
target_include_directories(coral_estimator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coral_estimator PUBLIC coral_messages Eigen3::Eigen)
