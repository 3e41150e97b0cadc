# End-to-end tests of the shipped pipelines (small configurations of the real thing).
augplan_add_test(test_camera_flight LABEL pipelines SOURCES test_camera_flight.cpp)
augplan_add_test(test_paper_global LABEL pipelines SOURCES test_paper_global.cpp)
