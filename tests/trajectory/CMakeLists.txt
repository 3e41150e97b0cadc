augplan_add_test(test_trajectory LABEL trajectory
  SOURCES test_min_derivative.cpp test_extrema.cpp test_loco.cpp test_stages.cpp
  LIBS augplan_trajectory_lib)
# The stage tests load the built plugin.
add_dependencies(test_trajectory augplan_trajectory)
