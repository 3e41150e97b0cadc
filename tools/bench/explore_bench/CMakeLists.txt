# explore_bench: one plan.local_explorer re-plan on a partial four_rooms map (docs/online-planning.md).
if(NOT TARGET augplan_explore_lib OR NOT TARGET augplan_sim_lib OR NOT TARGET augplan_maps_lib)
  return()
endif()
find_package(CLI11 REQUIRED)
add_executable(explore_bench explore_bench.cpp)
target_link_libraries(explore_bench PRIVATE augplan_explore_lib augplan_maps_lib augplan_sim_lib CLI11::CLI11)
target_compile_options(explore_bench PRIVATE -O3)
