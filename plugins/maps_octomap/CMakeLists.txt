# Plugin family "maps_octomap": an OctoMap occupancy octree (Hornung et al., Autonomous Robots
# 2013) with an incremental, chunked distance field (Lau et al.'s dynamic brushfire, RAS 2013),
# answering augplan::MapQuery. Debian: liboctomap-dev (CMake config in /usr/share/octomap).
find_package(octomap QUIET)
if(NOT octomap_FOUND)
  message(STATUS "maps_octomap: octomap not found, family skipped")
  return()
endif()

add_library(augplan_maps_octomap_lib STATIC
  src/depth_cloud.cpp
  src/octomap_io.cpp
  src/octomap_snapshot.cpp
  src/distance_field.cpp
  src/incremental_edt.cpp
  src/ray_update.cpp
  src/octomap_mapper.cpp)
target_include_directories(augplan_maps_octomap_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(augplan_maps_octomap_lib SYSTEM PRIVATE
  ${OCTOMAP_INCLUDE_DIRS})
# octomap is PUBLIC so that tests and tools can inspect the trees directly.
target_link_libraries(augplan_maps_octomap_lib
  PUBLIC augplan::sdk ${OCTOMAP_LIBRARIES})

augplan_add_plugin(maps_octomap plugin.cpp src/map_octomap_stage.cpp src/map_octomap_load_stage.cpp)
target_link_libraries(augplan_maps_octomap PRIVATE augplan_maps_octomap_lib)
