# The malformed-input campaign (campaign.py): every group of cases against the real binary.
# A group needs the plugins its cases use, so it runs only when the whole tree is built.
if(NOT AUGPLAN_FAMILIES AND NOT AUGPLAN_CORE_ONLY)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  # A sanitizer build runs several times slower; the limits guard against hangs, not speed.
  set(_scale 1)
  if(AUGPLAN_SANITIZE)
    set(_scale 6)
  endif()
  foreach(_group pipeline sweeps worlds maps datasets)
    add_test(NAME malformed_${_group}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/campaign.py
                     --augplan $<TARGET_FILE:augplan_cli> --group ${_group} --jobs 1 --timeout-scale ${_scale})
    set_tests_properties(malformed_${_group} PROPERTIES LABELS malformed TIMEOUT 900)
  endforeach()
endif()
