# libaugplan: the SDK and the runtime (config, graph, plugin loading, scheduling).
add_library(augplan SHARED
  src/message_types.cpp
  src/params.cpp
  src/rng.cpp
  src/codec.cpp
  src/diagnostics.cpp
  src/config_node.cpp
  src/pipeline_loader.cpp
  src/pipeline_includes.cpp
  src/pipeline_variables.cpp
  src/pipeline_overrides.cpp
  src/plugin_registry.cpp
  src/graph.cpp
  src/graph_values.cpp
  src/graph_stages.cpp
  src/graph_wiring.cpp
  src/graph_nodes.cpp
  src/runner.cpp
  src/thread_pool.cpp
  src/atomic_file.cpp
  src/resource_cache.cpp
  src/input_checks.cpp
  src/yaml_reader.cpp)
add_library(augplan::augplan ALIAS augplan)
# augplan/version.hpp is generated from project(augplan VERSION ...): one version for the SDK
# header, the library's SOVERSION and the package's version file.
set(AUGPLAN_GENERATED_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include CACHE INTERNAL "generated SDK headers")
configure_file(src/version.hpp.in ${AUGPLAN_GENERATED_INCLUDE_DIR}/augplan/version.hpp @ONLY)
target_include_directories(augplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${AUGPLAN_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(augplan
  PUBLIC Eigen3::Eigen spdlog::spdlog
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
set_target_properties(augplan PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# augplan::sdk is what a plugin links: the headers and libaugplan.
add_library(sdk INTERFACE)
target_link_libraries(sdk INTERFACE augplan)
set_target_properties(sdk PROPERTIES EXPORT_NAME sdk)
add_library(augplan::sdk ALIAS sdk)

# augplan::opencv is what a plugin using augplan/opencv_bridge.hpp links: the SDK and OpenCV core.
# find_package(augplan COMPONENTS opencv) looks for OpenCV only when it is asked for.
find_package(OpenCV QUIET COMPONENTS core)
if(OpenCV_FOUND)
  add_library(augplan_opencv INTERFACE)
  target_link_libraries(augplan_opencv INTERFACE sdk opencv_core)
  set_target_properties(augplan_opencv PROPERTIES EXPORT_NAME opencv)
  add_library(augplan::opencv ALIAS augplan_opencv)
  install(TARGETS augplan_opencv EXPORT augplanTargets)
endif()

# Writes <plugin>.manifest at build time (see PluginRegistry::load_search_path).
add_executable(augplan_manifest src/manifest_main.cpp)
target_link_libraries(augplan_manifest PRIVATE augplan)
set_target_properties(augplan_manifest PROPERTIES EXPORT_NAME manifest
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS augplan sdk augplan_manifest EXPORT augplanTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# augplan/runtime/ is host-only (CLI, tools, tests in this tree): not installed, so that no
# out-of-tree plugin can come to depend on it (docs/architecture.md).
install(DIRECTORY include/augplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN runtime EXCLUDE)
install(FILES ${AUGPLAN_GENERATED_INCLUDE_DIR}/augplan/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/augplan)
add_subdirectory(testing)  # augplan::testing: the stage runner and fixtures for plugin tests
