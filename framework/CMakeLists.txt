# libaugplan: the SDK and the runtime (config, graph, plugin loading, scheduling).
add_library(augplan SHARED
  src/message_types.cpp
  src/params.cpp
  src/rng.cpp
  src/codec.cpp
  src/diagnostics.cpp
  src/config_node.cpp
  src/pipeline_loader.cpp
  src/plugin_registry.cpp
  src/graph.cpp
  src/runner.cpp
  src/thread_pool.cpp
  src/atomic_file.cpp
  src/resource_cache.cpp
  src/input_checks.cpp)
add_library(augplan::augplan ALIAS augplan)
target_include_directories(augplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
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

# Writes <plugin>.manifest at build time (see PluginRegistry::load_search_path).
add_executable(augplan_manifest src/manifest_main.cpp)
target_link_libraries(augplan_manifest PRIVATE augplan)
set_target_properties(augplan_manifest PROPERTIES EXPORT_NAME manifest
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS augplan sdk augplan_manifest EXPORT augplanTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/augplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
