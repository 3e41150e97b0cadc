add_subdirectory(plugins)

augplan_add_test(test_config LABEL core SOURCES test_config.cpp)
augplan_add_test(test_bad_pipelines LABEL core SOURCES test_bad_pipelines.cpp)
add_dependencies(test_bad_pipelines augplan_testkit augplan_core)
augplan_add_test(test_loader LABEL core SOURCES test_loader.cpp)
add_dependencies(test_config augplan_testkit augplan_core)
add_dependencies(test_loader augplan_testkit augplan_core augplan_bad_not_a_plugin augplan_bad_abi_mismatch
  augplan_bad_framework_mismatch augplan_bad_missing_symbol augplan_bad_duplicate augplan_bad_layout_a
  augplan_bad_layout_b augplan_bad_bare_name)
augplan_add_test(test_message_contract LABEL core SOURCES test_message_contract.cpp)
add_dependencies(test_message_contract augplan_bad_layout_a augplan_bad_layout_b augplan_bad_bare_name)
target_compile_definitions(test_message_contract PRIVATE AUGPLAN_PROJECT_VERSION="${PROJECT_VERSION}")
# AUGPLAN_MESSAGE takes only the core names: a plugin message declared with it does not compile.
add_test(NAME framework_bare_plugin_message_does_not_compile
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/framework/include
                 ${CMAKE_CURRENT_SOURCE_DIR}/bare_plugin_message.cpp)
set_tests_properties(framework_bare_plugin_message_does_not_compile PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "only the core messages of <augplan/messages.hpp> have bare names")
augplan_add_test(test_scheduler LABEL core SOURCES test_scheduler.cpp)
add_dependencies(test_scheduler augplan_testkit augplan_core)
augplan_add_test(test_codec LABEL core SOURCES test_codec.cpp)
augplan_add_test(test_resource_cache LABEL core SOURCES test_resource_cache.cpp)
augplan_add_test(test_input_checks LABEL core SOURCES test_input_checks.cpp)
augplan_add_test(test_yaml_reader LABEL core SOURCES test_yaml_reader.cpp)
augplan_add_test(test_param_set LABEL core SOURCES test_param_set.cpp)
augplan_add_test(test_stage_runner LABEL core SOURCES test_stage_runner.cpp LIBS augplan_testing)
add_dependencies(test_stage_runner augplan_testkit augplan_core)
augplan_add_test(test_core_harness LABEL core SOURCES test_core_harness.cpp LIBS augplan_testing)
add_dependencies(test_core_harness augplan_core)
add_dependencies(test_param_set augplan_testkit augplan_core)
augplan_add_test(test_core_plugins LABEL core SOURCES test_core_plugins.cpp)
add_dependencies(test_core_plugins augplan_testkit augplan_core)
if(NOT AUGPLAN_SANITIZE)
  add_test(NAME out_of_tree_plugin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(out_of_tree_plugin PROPERTIES LABELS "core;install" TIMEOUT 600)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/sdk_headers.cmake)  # every installed header compiles on its own
augplan_add_test(test_cli LABEL core SOURCES test_cli.cpp)
add_dependencies(test_cli augplan_testkit augplan_core augplan_cli)
