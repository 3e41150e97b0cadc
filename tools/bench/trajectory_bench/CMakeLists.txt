# trajectory_bench: Richter QP and loco timings (docs/trajectory.md, docs/performance.md).
if(NOT TARGET augplan_trajectory_lib)
  return()
endif()
add_executable(trajectory_bench trajectory_bench.cpp)
target_link_libraries(trajectory_bench PRIVATE augplan_trajectory_lib)
target_compile_options(trajectory_bench PRIVATE -O3)
