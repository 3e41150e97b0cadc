# One harness per format we read (fuzz_<format>.cpp, each an LLVMFuzzerTestOneInput):
#   AUGPLAN_FUZZ=ON (clang): libFuzzer executables fuzz_<format> (tools/ci/fuzz.sh runs them);
#   otherwise: fuzz_replay_<format> = the harness + replay_main.cpp, and a ctest per format that
#   replays corpus/<format>/ (seeds and every input that once failed) in the normal test run.
# A harness needs its family's library, so it is built only when that family is.
# format:library pairs; "-" = the framework alone.
set(_fuzz_table pipeline:- recording:- layout:augplan_sim_lib mesh:augplan_sim_lib apmap:augplan_maps_lib
  dataset_text:augplan_datasets_lib image:augplan_datasets_lib model_card:augplan_complete_lib sweep:augplan_sweep)
set(_fuzz_formats "")
foreach(_entry IN LISTS _fuzz_table)
  string(REPLACE ":" ";" _pair ${_entry})
  list(GET _pair 0 _format)
  list(GET _pair 1 _lib)
  if(_lib STREQUAL "-")
    set(_fuzz_libs_${_format} "")
  elseif(TARGET ${_lib})
    set(_fuzz_libs_${_format} ${_lib})
  else()
    continue()
  endif()
  list(APPEND _fuzz_formats ${_format})
endforeach()

foreach(_format IN LISTS _fuzz_formats)
  if(AUGPLAN_FUZZ)
    set(_target fuzz_${_format})
    add_executable(${_target} fuzz_${_format}.cpp)
    target_link_options(${_target} PRIVATE -fsanitize=fuzzer)
  else()
    set(_target fuzz_replay_${_format})
    add_executable(${_target} fuzz_${_format}.cpp replay_main.cpp)
    add_test(NAME fuzz_corpus_${_format} COMMAND ${_target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${_format})
    set_tests_properties(fuzz_corpus_${_format} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_link_libraries(${_target} PRIVATE augplan ${_fuzz_libs_${_format}})
endforeach()
set(AUGPLAN_FUZZ_FORMATS ${_fuzz_formats} PARENT_SCOPE)
