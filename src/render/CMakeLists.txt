# render/: offscreen images of a MuJoCo scene (EGL surfaceless), PNG snapshots (libpng) and
# MP4 videos (an ffmpeg child process). Depends only on MuJoCo, EGL/OpenGL and core/.
find_package(PNG REQUIRED)

add_library(neurohex_render
  egl_context.cpp
  camera.cpp
  renderer.cpp
  png_writer.cpp
  video_writer.cpp
  snapshot.cpp)
target_link_libraries(neurohex_render
  PUBLIC neurohex_core mujoco::mujoco
  PRIVATE OpenGL::EGL OpenGL::OpenGL PNG::PNG)
