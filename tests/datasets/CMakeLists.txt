find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

augplan_add_test(test_datasets LABEL datasets
  SOURCES test_pinhole.cpp test_readers.cpp test_tum_folder.cpp test_errors.cpp test_pipeline.cpp
  LIBS augplan_datasets_lib ${OpenCV_LIBS})
target_include_directories(test_datasets PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The pipeline test loads the built plugins.
add_dependencies(test_datasets augplan_datasets)
# One real stage of the family through augplan::testing::StageRunner (the installed harness).
augplan_add_test(test_datasets_harness LABEL datasets SOURCES test_harness.cpp LIBS augplan_testing)
add_dependencies(test_datasets_harness augplan_datasets)
# Registered / unregistered colour told by the frame ids of the readers' rgb and depth.
augplan_add_test(test_datasets_frame_ids LABEL datasets SOURCES test_frame_ids.cpp LIBS augplan_testing)
add_dependencies(test_datasets_frame_ids augplan_datasets)
