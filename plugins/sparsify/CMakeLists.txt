# augplan_sparsify: sparsifiers that turn dense depth into the sparse input of depth completion
# (image-gradient mask of Fehr, Taubner et al.; uniform random samples; plain range cut).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

add_library(augplan_sparsify_lib STATIC
  src/gradient_sparsifier.cpp
  src/kth_largest.cpp
  src/uniform_sparsifier.cpp
  src/range_sparsifier.cpp
  src/sparsify_stages.cpp)
target_include_directories(augplan_sparsify_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(augplan_sparsify_lib PUBLIC augplan::sdk PRIVATE ${OpenCV_LIBS})

augplan_add_plugin(sparsify plugin.cpp)
target_link_libraries(augplan_sparsify PRIVATE augplan_sparsify_lib)
