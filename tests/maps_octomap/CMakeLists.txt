if(NOT TARGET augplan_maps_octomap_lib)
  return()  # octomap not installed
endif()
augplan_add_test(test_octomap LABEL maps_octomap
  SOURCES test_octomap.cpp test_octomap_files.cpp test_incremental_edt.cpp
  LIBS augplan_maps_octomap_lib augplan_testing)
# Loads the built plugin libraries, so they must exist before the test runs.
augplan_add_test(test_octomap_pipeline LABEL maps_octomap
  SOURCES test_octomap_pipeline.cpp
  LIBS augplan_maps_octomap_lib augplan_testing)
add_dependencies(test_octomap_pipeline augplan_maps_octomap augplan_eval_map)
if(TARGET augplan_maps_lib)
  augplan_add_test(test_backends_agree LABEL maps_octomap
    SOURCES test_backends_agree.cpp
    LIBS augplan_maps_octomap_lib augplan_maps_lib augplan_testing)
  # The MapQuery contract, checked against every backend on the analytic box room.
  augplan_add_test(test_map_conformance LABEL maps_octomap
    SOURCES test_map_conformance.cpp
    LIBS augplan_maps_octomap_lib augplan_maps_lib augplan_testing)
endif()
# One real stage of the family through augplan::testing::StageRunner (the installed harness).
augplan_add_test(test_maps_octomap_harness LABEL maps_octomap SOURCES test_harness.cpp LIBS augplan_testing)
add_dependencies(test_maps_octomap_harness augplan_maps_octomap)
