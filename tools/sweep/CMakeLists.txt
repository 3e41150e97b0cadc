# augplan sweep: grids of runs on a local process pool or Slurm (linked into the augplan CLI),
# and augplan-collect (tables and OpenCV plots; a separate program so that the CLI stays free of
# OpenCV and starts fast).
# statistics.cpp (Wilson interval, exact McNemar test) is used by the collect layouts; it lives here,
# free of OpenCV, so that its tests build without OpenCV too.
add_library(augplan_sweep STATIC grid.cpp sweep_functions.cpp sweep_dir.cpp sweep_lock.cpp run_cell.cpp batches.cpp local_backend.cpp slurm_backend.cpp sweep_cli.cpp
  statistics.cpp)
target_include_directories(augplan_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augplan_sweep PUBLIC augplan nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE spdlog::spdlog)

find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(OpenCV_FOUND)
  add_library(augplan_collect_lib STATIC collect.cpp plots.cpp layouts.cpp layouts_online.cpp
    layouts_global.cpp layouts_map_quality.cpp trajectory_plot.cpp)
  target_link_libraries(augplan_collect_lib PUBLIC augplan_sweep PRIVATE ${OpenCV_LIBS})
  target_include_directories(augplan_collect_lib PRIVATE ${OpenCV_INCLUDE_DIRS})
  # --trajectories --map draws the ESDF slice of a map file: needs the maps family.
  if(TARGET augplan_maps_lib)
    target_link_libraries(augplan_collect_lib PRIVATE augplan_maps_lib)
    target_compile_definitions(augplan_collect_lib PRIVATE AUGPLAN_COLLECT_HAS_MAPS)
  endif()
  add_executable(augplan_collect collect_main.cpp)
  set_target_properties(augplan_collect PROPERTIES OUTPUT_NAME augplan-collect
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  target_link_libraries(augplan_collect PRIVATE augplan_collect_lib)
  install(TARGETS augplan_collect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "OpenCV not found: augplan-collect (augplan collect) is not built")
endif()
