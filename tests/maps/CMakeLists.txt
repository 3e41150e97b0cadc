find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
augplan_add_test(test_maps LABEL maps
  SOURCES test_tsdf_esdf.cpp test_incidence.cpp test_files.cpp test_real_data.cpp test_pipeline.cpp
  LIBS augplan_maps_lib ${OpenCV_LIBS})
# The pipeline test loads the built plugin library.
add_dependencies(test_maps augplan_maps)
# One real stage of the family through augplan::testing::StageRunner (the installed harness).
augplan_add_test(test_maps_harness LABEL maps SOURCES test_harness.cpp LIBS augplan_testing)
add_dependencies(test_maps_harness augplan_maps)
