# augplan sweep: grammar and expansion in-process; the CLI (local backend, resume, crashes,
# timeouts, collect) as separate processes; the Slurm path end to end (skipped without Slurm
# outside CI).
augplan_add_test(test_sweep_grid LABEL sweep SOURCES test_sweep_grid.cpp LIBS augplan_sweep)
# The online layout's statistics (Wilson interval, exact McNemar test) against hand-computed values.
augplan_add_test(test_statistics LABEL sweep SOURCES test_statistics.cpp LIBS augplan_sweep)
if(TARGET augplan_collect)
  find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
  augplan_add_test(test_sweep_layouts LABEL sweep SOURCES test_sweep_layouts.cpp LIBS augplan_collect_lib ${OpenCV_LIBS})
  target_include_directories(test_sweep_layouts PRIVATE ${OpenCV_INCLUDE_DIRS})
  if(TARGET augplan_maps_lib)
    target_link_libraries(test_sweep_layouts PRIVATE augplan_maps_lib)
    target_compile_definitions(test_sweep_layouts PRIVATE AUGPLAN_COLLECT_HAS_MAPS)
  endif()
  augplan_add_test(test_sweep_cli LABEL sweep SOURCES test_sweep_cli.cpp)
  add_dependencies(test_sweep_cli augplan_cli augplan_collect augplan_testkit augplan_core)
  add_test(NAME sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(sweep_slurm PROPERTIES LABELS sweep SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# tools/sweep/pair_runs.py (a candidate's trials against a baseline from other sweep folders):
# pairing, filters, merging and the exact McNemar p against hand-computed values.
add_test(NAME sweep_pair_runs COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_pair_runs.py)
set_tests_properties(sweep_pair_runs PROPERTIES LABELS sweep TIMEOUT 60)
