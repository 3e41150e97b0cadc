# augplan_complete: depth completion (nearest fill, IP-Basic of Ku et al., ONNX models via OpenCV DNN).
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)

add_library(augplan_complete_lib STATIC
  src/nearest_fill.cpp
  src/ip_basic.cpp
  src/model_card.cpp
  src/scale_calibration.cpp
  src/network_completer.cpp
  src/complete_stages.cpp)
# GCC's -O2 vectorises only loops that need no scalar remainder; the nearest fill's first pass
# (branch-free, any width) needs one, and runs about 10x faster vectorised. Integer and compare
# operations only: the result is the same bits either way.
set_source_files_properties(src/nearest_fill.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
target_include_directories(augplan_complete_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(augplan_complete_lib PUBLIC augplan::sdk PRIVATE ${OpenCV_LIBS})

augplan_add_plugin(complete plugin.cpp)
target_link_libraries(augplan_complete PRIVATE augplan_complete_lib)
