augplan_add_test(test_eval_depth LABEL eval_depth
  SOURCES test_metrics.cpp test_stage.cpp
  LIBS augplan_eval_depth_lib)
add_dependencies(test_eval_depth augplan_eval_depth)
# One real stage of the family through augplan::testing::StageRunner (the installed harness).
augplan_add_test(test_eval_depth_harness LABEL eval_depth SOURCES test_harness.cpp LIBS augplan_testing)
# calib.ece / ratio_max / interval_ece on hand-made frames, through the metrics and the stage.
augplan_add_test(test_eval_depth_ece LABEL eval_depth SOURCES test_ece.cpp LIBS augplan_testing augplan_eval_depth_lib)
add_dependencies(test_eval_depth_ece augplan_eval_depth)
add_dependencies(test_eval_depth_harness augplan_eval_depth)
