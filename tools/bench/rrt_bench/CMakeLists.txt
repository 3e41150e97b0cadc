# rrt_bench: RRT* planning time, success and path length per iteration budget on four_rooms
# (exact ground-truth distance, and optionally a saved TSDF/ESDF map file).
if(NOT TARGET augplan_rrt_lib OR NOT TARGET augplan_sim_lib OR NOT TARGET augplan_maps_lib)
  return()
endif()
add_executable(rrt_bench rrt_bench.cpp)
target_link_libraries(rrt_bench PRIVATE augplan_rrt_lib augplan_sim_lib augplan_maps_lib)
