# plan.local_explorer: goal selection and the re-planning loop on analytic maps, and the closed
# loop world -> camera -> map -> planner -> MAV through the built plugins.
augplan_add_test(test_explore LABEL explore
  SOURCES test_goal_selection.cpp test_local_explorer.cpp test_evasive_stop.cpp test_escape.cpp test_cautious_map.cpp
  LIBS augplan_explore_lib)
augplan_add_test(test_explore_closed_loop LABEL explore SOURCES test_closed_loop.cpp)
add_dependencies(test_explore_closed_loop augplan_explore augplan_sim augplan_motion augplan_maps)
if(TARGET augplan_maps_octomap)
  # The same loop flies with the OctoMap backend swapped in.
  add_dependencies(test_explore_closed_loop augplan_maps_octomap)
  target_compile_definitions(test_explore_closed_loop PRIVATE AUGPLAN_TEST_OCTOMAP=1)
endif()
# One real stage of the family through augplan::testing::StageRunner (the installed harness).
augplan_add_test(test_explore_harness LABEL explore SOURCES test_harness.cpp LIBS augplan_testing)
add_dependencies(test_explore_harness augplan_explore)
