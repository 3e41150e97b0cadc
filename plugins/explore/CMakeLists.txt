# Plugin family "explore": plan.local_explorer, the online receding-horizon planner for unknown
# space (docs/online-planning.md). Needs the loco trajectories of plugins/trajectory; reads maps
# only through MapQuery (observed_state() tells seen from hallucinated space on any backend).
# augplan_trajectory_lib is configured after this folder (alphabetical order); CMake resolves
# target names at generate time, so linking it by name works.
add_library(augplan_explore_lib STATIC
  src/goal_selection.cpp
  src/local_explorer.cpp
  src/cautious_map.cpp
  src/cost_to_go.cpp)
target_include_directories(augplan_explore_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(augplan_explore_lib PUBLIC augplan::sdk augplan_trajectory_lib)
# Goal selection casts thousands of map rays per re-plan: optimise it in RelWithDebInfo too.
target_compile_options(augplan_explore_lib PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

augplan_add_plugin(explore plugin.cpp src/local_explorer_stage.cpp)
target_link_libraries(augplan_explore PRIVATE augplan_explore_lib)
