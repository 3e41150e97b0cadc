cmake_minimum_required(VERSION 3.22)
# Line tables only (-g1): backtraces and sanitizer reports keep file:line, while full -g made
# objects 9x larger (a 4 GB build tree; a CI run once ran out of disk) and compiles 35% slower.
# A cache default set before project() (CMake's own _INIT appends -g after ours): a fresh build
# tree gets it, -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=... still overrides it.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags for RelWithDebInfo builds")
project(augplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(AUGPLAN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(AUGPLAN_BUILD_BENCH "Build the benchmarks in tools/bench" ON)
option(AUGPLAN_CORE_ONLY "Build only the framework, the core plugins and their tests (sanitizer job)" OFF)
option(AUGPLAN_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
set(AUGPLAN_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")
set(AUGPLAN_FAMILIES "" CACHE STRING "Plugin families to build (plugins/<family>), ';'-separated; empty = all")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)
# Nothing here relies on ELF symbol interposition; without it the compiler may inline and call
# directly within a shared library (e.g. Rng::uniform into Rng::normal, per pixel of a frame).
add_compile_options(-fno-semantic-interposition)
if(AUGPLAN_SANITIZE)
  add_compile_options(-fsanitize=${AUGPLAN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${AUGPLAN_SANITIZE})
endif()

# The fuzz build instruments everything it compiles for coverage (the fuzz_* executables link
# libFuzzer itself, tools/fuzz), with AddressSanitizer and UndefinedBehaviorSanitizer.
if(AUGPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# The build tree mirrors the install layout: bin/augplan, lib/libaugplan.so,
# lib/augplan/plugins/*.so — so that plugin discovery works the same in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(AUGPLAN_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/augplan/plugins)
set(AUGPLAN_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/augplan/plugins)
set(AUGPLAN_IN_TREE ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/AugplanPlugin.cmake)

if(AUGPLAN_BUILD_TESTS)
  enable_testing()  # before tools/: tools/fuzz adds the corpus replays
endif()

add_subdirectory(framework)

# Plugin families: every plugins/<family>/CMakeLists.txt, or those AUGPLAN_FAMILIES lists plus
# what they need (augplan_family_depends, cmake/AugplanPlugin.cmake): the families whose
# libraries they link, and with tests what tests/<family> links or loads, and core. What a
# pipeline wires together at run time is no dependency. The tests, tools and benchmarks that
# need a family that is still not built (one skipped for want of a package, or the shipped
# pipelines under a family selection) are skipped with a message.
augplan_family_depends(explore trajectory TESTS sim motion maps)
augplan_family_depends(complete TESTS sparsify eval_depth datasets)
augplan_family_depends(maps_octomap TESTS eval_map)
augplan_family_depends(sensors TESTS motion)
augplan_family_depends(sim TESTS eval_planning)
augplan_family_depends(sparsify TESTS datasets)
augplan_family_depends(viz TESTS datasets)
augplan_family_depends(rosbag TESTS datasets maps sparsify complete sim sensors motion explore eval_planning)
if(AUGPLAN_CORE_ONLY)
  set(AUGPLAN_SELECTED_FAMILIES core)
else()
  augplan_select_families(AUGPLAN_SELECTED_FAMILIES ${CMAKE_CURRENT_SOURCE_DIR}/plugins "${AUGPLAN_FAMILIES}"
                          "${AUGPLAN_BUILD_TESTS}")
endif()
foreach(_family IN LISTS AUGPLAN_SELECTED_FAMILIES)
  add_subdirectory(plugins/${_family})
endforeach()

# Tools come after the plugins: some link the plugin families' libraries.
add_subdirectory(tools)

if(AUGPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()

install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/augplan/configs)
install(DIRECTORY pipelines/ DESTINATION ${CMAKE_INSTALL_DATADIR}/augplan/pipelines)

# Exported package: find_package(augplan) + target_link_libraries(x PRIVATE augplan::sdk).
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/augplanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
configure_package_config_file(cmake/augplanConfig.cmake.in ${CMAKE_BINARY_DIR}/augplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/augplan)
install(FILES ${CMAKE_BINARY_DIR}/augplanConfig.cmake ${CMAKE_BINARY_DIR}/augplanConfigVersion.cmake
  cmake/AugplanPlugin.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/augplan)
install(EXPORT augplanTargets NAMESPACE augplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/augplan)
