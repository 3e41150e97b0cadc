# End-to-end tests of the shipped pipelines (small configurations of the real thing).
augplan_add_test(test_camera_flight LABEL pipelines SOURCES test_camera_flight.cpp)
augplan_add_test(test_paper_global LABEL pipelines SOURCES test_paper_global.cpp)
add_test(NAME episodes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/episodes.sh ${CMAKE_BINARY_DIR})
set_tests_properties(episodes PROPERTIES LABELS pipelines TIMEOUT 600)
add_test(NAME paper_studies COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paper_studies.sh ${CMAKE_BINARY_DIR})
set_tests_properties(paper_studies PROPERTIES LABELS pipelines TIMEOUT 600)
add_test(NAME map_quality_real COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/map_quality_real.sh ${CMAKE_BINARY_DIR})
set_tests_properties(map_quality_real PROPERTIES LABELS pipelines SKIP_RETURN_CODE 77 TIMEOUT 120)
