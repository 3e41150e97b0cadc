# Plugin family "trajectory": minimum-derivative polynomial trajectories (Richter, Bry & Roy 2013)
# and the loco ESDF-gradient optimiser (Oleynikova et al. 2016). See docs/trajectory.md.
find_package(NLopt REQUIRED)

add_library(augplan_trajectory_lib STATIC
  src/polynomial.cpp
  src/banded_cholesky.cpp
  src/min_derivative.cpp
  src/segment_times.cpp
  src/extrema.cpp
  src/collision_check.cpp
  src/loco.cpp
  src/local_planning.cpp
  src/global_planning.cpp)
target_include_directories(augplan_trajectory_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(augplan_trajectory_lib PUBLIC augplan::sdk PRIVATE NLopt::nlopt)
# Small dense linear algebra in the inner loops of the online planner: optimise even in
# RelWithDebInfo.
target_compile_options(augplan_trajectory_lib PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugin.cpp)
  augplan_add_plugin(trajectory plugin.cpp src/stage_options.cpp src/richter_stage.cpp src/loco_stage.cpp)
  target_link_libraries(augplan_trajectory PRIVATE augplan_trajectory_lib)
endif()
