find_package(PNG REQUIRED)
neurohex_add_test(render_tests
  SOURCES test_renderer.cpp test_png_writer.cpp test_video_writer.cpp test_snapshot.cpp
  LIBS neurohex_render PNG::PNG)
