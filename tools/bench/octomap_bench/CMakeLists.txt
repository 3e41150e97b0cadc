# augplan_octomap_bench: OctoMap insertPointCloud / incremental EDT update / snapshot cost on the
# box_room_320x240 frames. Added by tools/bench/CMakeLists.txt (before the plugin families, so
# the library target is referenced by name and resolved at generate time).
find_package(octomap QUIET)
if(NOT octomap_FOUND)
  return()
endif()
find_package(CLI11 REQUIRED)
add_executable(augplan_octomap_bench octomap_bench.cpp)
target_link_libraries(augplan_octomap_bench PRIVATE augplan_maps_octomap_lib CLI11::CLI11)
target_compile_definitions(augplan_octomap_bench PRIVATE
  AUGPLAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
