# Catch2 (v2, Debian 12) test suite. Each tests/<module>/CMakeLists.txt adds its executables
# with augplan_add_test(); ctest runs them. Labels: "core" = framework + core plugins (the
# sanitizer job runs only these), otherwise the plugin family.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(augplan_test_main STATIC test_main.cpp)
target_link_libraries(augplan_test_main PUBLIC Catch2::Catch2)

# augplan_add_test(<name> LABEL <label> SOURCES <files>... [LIBS <targets>...])
function(augplan_add_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE augplan_test_main augplan ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    AUGPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AUGPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    AUGPLAN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${T_LABEL}")
endfunction()

if(AUGPLAN_CORE_ONLY)
  set(_test_dirs framework)
else()
  file(GLOB _test_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT _test_dirs)
endif()
foreach(_dir IN LISTS _test_dirs)
  # Tests of a plugin family live in tests/<family>/ and follow AUGPLAN_FAMILIES; the others
  # (framework, pipelines) are always built.
  set(_is_family FALSE)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/${_dir})
    set(_is_family TRUE)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt AND
     (NOT _is_family OR NOT AUGPLAN_FAMILIES OR _dir IN_LIST AUGPLAN_FAMILIES))
    add_subdirectory(${_dir})
  endif()
endforeach()

# Every Catch2 test case must reach ctest under its own name (see the script).
add_test(NAME test_case_names COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/check_test_names.sh ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_case_names PROPERTIES LABELS core)
