find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

augplan_add_test(test_complete LABEL complete
  SOURCES test_nearest.cpp test_accuracy.cpp test_network.cpp test_pipeline.cpp
  LIBS augplan_complete_lib augplan_sparsify_lib augplan_eval_depth_lib ${OpenCV_LIBS})
target_include_directories(test_complete PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/sparsify)
# The pipeline tests load the built plugins.
add_dependencies(test_complete augplan_complete augplan_sparsify augplan_eval_depth augplan_datasets)
# One real stage of the family through augplan::testing::StageRunner (the installed harness).
augplan_add_test(test_complete_harness LABEL complete SOURCES test_harness.cpp LIBS augplan_testing)
add_dependencies(test_complete_harness augplan_complete)
# The card's calibration block and complete.network's colour modes (colour_free cards, frame ids),
# through augplan::testing::StageRunner and the library.
augplan_add_test(test_complete_modes LABEL complete SOURCES test_calibration.cpp test_colour_free.cpp
  LIBS augplan_testing augplan_complete_lib)
target_include_directories(test_complete_modes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_complete_modes augplan_complete)
