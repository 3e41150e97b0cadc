# Plugin family "rrt": RRT* global planning on a map (OMPL 1.5 from Debian's libompl-dev).
# OMPL's CMake config also lists boost and ODE libraries the planner does not need; only libompl
# is linked (its shared library carries its own dependencies).
find_package(ompl QUIET)
if(NOT OMPL_FOUND OR NOT OMPL_INCLUDE_DIR)
  message(WARNING "OMPL not found (apt install libompl-dev): plugin family 'rrt' skipped")
  return()
endif()
find_library(AUGPLAN_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)

add_library(augplan_rrt_lib STATIC
  src/map_validity.cpp
  src/ompl_adaptors.cpp
  src/rrt_star_planner.cpp)
target_include_directories(augplan_rrt_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(augplan_rrt_lib SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(augplan_rrt_lib PUBLIC augplan::sdk PRIVATE ${AUGPLAN_OMPL_LIBRARY})

augplan_add_plugin(rrt plugin.cpp src/rrt_star_stage.cpp)
target_link_libraries(augplan_rrt PRIVATE augplan_rrt_lib)
