# augplan_complete: depth completion (nearest fill, IP-Basic of Ku et al., ONNX models via OpenCV DNN).
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)

add_library(augplan_complete_lib STATIC
  src/nearest_fill.cpp
  src/ip_basic.cpp
  src/model_card.cpp
  src/scale_calibration.cpp
  src/network_completer.cpp
  src/complete_stages.cpp)
target_include_directories(augplan_complete_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(augplan_complete_lib PUBLIC augplan::sdk PRIVATE ${OpenCV_LIBS})

augplan_add_plugin(complete plugin.cpp)
target_link_libraries(augplan_complete PRIVATE augplan_complete_lib)
