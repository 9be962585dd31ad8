# render: off-screen rendering of recorded runs (OSMesa + MuJoCo), video encoding (ffmpeg), plots (gnuplot).
# Never link libEGL here: MuJoCo's GL loader tries eglGetProcAddress before OSMesaGetProcAddress.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(coral_render
  pipe_process.cpp
  offscreen_context.cpp
  run_recording.cpp
  trajectory_alignment.cpp
  method_style.cpp
  radar_point_status.cpp
  run_renderer.cpp
  run_video.cpp
  video_writer.cpp
  trajectory_plots.cpp
)
target_include_directories(coral_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coral_render PUBLIC coral_messages coral_estimator mujoco::mujoco Eigen3::Eigen PkgConfig::OSMESA)
