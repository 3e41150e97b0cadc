# Plugin family "maps": block-hashed TSDF with incremental ESDF (voxblox-style), map files.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)

add_library(augplan_maps_lib STATIC
  src/tsdf_integration.cpp
  src/incidence.cpp
  src/esdf_update.cpp
  src/mapper.cpp
  src/map_snapshot.cpp
  src/map_io.cpp
  src/mesh.cpp
  src/slice.cpp
  src/tsdf_stage.cpp)
target_include_directories(augplan_maps_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(augplan_maps_lib PUBLIC augplan::sdk PRIVATE ${OpenCV_LIBS})
# The integration and ESDF loops are the hot path of every mapping pipeline: optimise them
# even in RelWithDebInfo builds (no -ffast-math: NaN depth must stay detectable).
target_compile_options(augplan_maps_lib PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

augplan_add_plugin(maps plugin.cpp)
target_link_libraries(augplan_maps PRIVATE augplan_maps_lib)

