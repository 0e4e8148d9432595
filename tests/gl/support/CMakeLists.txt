# Shared by the GL tests: a headless EGL context fixture and golden-image
# comparison against tests/golden/.
add_library(te_gl_test_support STATIC GlTest.cpp Golden.cpp)
target_include_directories(te_gl_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(te_gl_test_support PUBLIC thirdeye::platform thirdeye::render
  te_test_support GTest::gtest opencv_imgcodecs opencv_imgproc)
target_compile_definitions(te_gl_test_support PRIVATE
  THIRDEYE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" THIRDEYE_BINARY_DIR="${PROJECT_BINARY_DIR}")
te_set_warnings(te_gl_test_support)
