# Every installed SDK header compiles on its own with only the target it documents: one
# generated .cpp per header (included twice, so the include guard is checked too), compiled in
# an object library that links nothing but that target. augplan/runtime/ is host-only and not
# installed, so it is not checked here.
#
# The libraries are not part of `all`; the ctest entry builds them, and fails naming the header.
set(_sdk_include_dir ${PROJECT_SOURCE_DIR}/framework/include)
file(GLOB_RECURSE _sdk_headers RELATIVE ${_sdk_include_dir} CONFIGURE_DEPENDS ${_sdk_include_dir}/augplan/*.hpp)
list(FILTER _sdk_headers EXCLUDE REGEX "^augplan/runtime/")
list(APPEND _sdk_headers augplan/version.hpp)  # generated (framework/src/version.hpp.in), installed too

set(_sdk_header_targets)
foreach(_header IN LISTS _sdk_headers)
  # The target a header documents: the OpenCV bridge needs augplan::opencv, the test harness
  # augplan::testing, everything else augplan::sdk.
  set(_needs augplan::sdk)
  if(_header STREQUAL "augplan/opencv_bridge.hpp")
    set(_needs augplan::opencv)
  elseif(_header MATCHES "^augplan/testing/")
    set(_needs augplan::testing)
  endif()
  if(NOT TARGET ${_needs})
    message(STATUS "sdk headers check: ${_header} skipped (${_needs} is not built)")
    continue()
  endif()
  string(MAKE_C_IDENTIFIER "${_header}" _id)
  set(_cpp ${CMAKE_CURRENT_BINARY_DIR}/sdk_headers/${_id}.cpp)
  file(CONFIGURE OUTPUT ${_cpp} CONTENT "#include <${_header}>\n#include <${_header}>\n" @ONLY)
  set(_target sdk_header_${_id})
  add_library(${_target} OBJECT EXCLUDE_FROM_ALL ${_cpp})
  target_link_libraries(${_target} PRIVATE ${_needs})
  list(APPEND _sdk_header_targets ${_target})
endforeach()

add_custom_target(sdk_headers_self_contained DEPENDS ${_sdk_header_targets})
add_test(NAME framework_sdk_headers_compile_alone
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target sdk_headers_self_contained)
# RUN_SERIAL: the build may relink libraries that tests running beside it load.
set_tests_properties(framework_sdk_headers_compile_alone PROPERTIES LABELS core TIMEOUT 900 RUN_SERIAL TRUE)

add_test(NAME framework_sdk_boundary
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sdk_boundary.cmake)
set_tests_properties(framework_sdk_boundary PROPERTIES LABELS core)
