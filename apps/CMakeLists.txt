add_executable(coral coral_main.cpp)
target_link_libraries(coral PRIVATE coral_sensors coral_sim CLI11::CLI11)
