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
  view_culling.cpp
  path_strips.cpp
  run_video.cpp
  video_writer.cpp
  trajectory_plots.cpp
)
# coral_sim: the geom groups (sim/geom_groups.hpp) that say what each view shows; coral_estimator: the radar
# points' ego-velocity status. OSMesa only inside offscreen_context.cpp, OpenGL calls of our own only in path_strips.cpp.
target_link_libraries(coral_render PUBLIC coral_common coral_messages coral_sim coral_estimator mujoco::mujoco Eigen3::Eigen
                      PRIVATE PkgConfig::OSMESA)
