# messages: the message types (messages.hpp, header-only) and the dataset on disk (the seam between the
# simulator and the estimators). Includes nothing else of the project.
add_library(coral_messages
  csv.cpp
  dataset.cpp
  tum_writer.cpp
)
target_include_directories(coral_messages PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coral_messages PUBLIC Eigen3::Eigen yaml-cpp)
