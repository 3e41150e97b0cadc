# Test plugins: built into their own folders so that they never mix with the real plugins.
set(_good ${CMAKE_BINARY_DIR}/test_plugins/good)
add_library(augplan_testkit MODULE testkit.cpp)
target_link_libraries(augplan_testkit PRIVATE augplan::sdk)
set_target_properties(augplan_testkit PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_good}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

foreach(_bad NOT_A_PLUGIN ABI_MISMATCH FRAMEWORK_MISMATCH MISSING_SYMBOL DUPLICATE LAYOUT_A LAYOUT_B BARE_NAME)
  string(TOLOWER ${_bad} _name)
  add_library(augplan_bad_${_name} MODULE bad_plugins.cpp)
  target_compile_definitions(augplan_bad_${_name} PRIVATE BAD_${_bad})
  target_link_libraries(augplan_bad_${_name} PRIVATE augplan::sdk)
  set_target_properties(augplan_bad_${_name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins/bad/${_name}
    CXX_VISIBILITY_PRESET hidden)
endforeach()
# The missing symbol must stay unresolved until dlopen (the linker allows that for shared libraries,
# unless a sanitizer build adds -z defs).
target_link_options(augplan_bad_missing_symbol PRIVATE -Wl,--unresolved-symbols=ignore-all)
