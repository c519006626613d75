# render/: pictures. A MuJoCo model built from a scene (and corridor), overlays drawn as user geoms each frame from a
# read-only snapshot, an offscreen context (OSMesa, or EGL loaded at run time), a pool of render threads, PNG and
# MP4 writers. Depends on planner/ (read-only); planner and
# control never include anything from here.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# EGL: only its headers (Debian libegl-dev); libEGL.so.1 is loaded with dlopen when chosen (render/gl_backend.h).
find_path(EGL_INCLUDE_DIR EGL/egl.h)
if(NOT EGL_INCLUDE_DIR)
  message(FATAL_ERROR "EGL/egl.h not found: install libegl-dev")
endif()
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(stride_render offscreen_context.cpp png_io.cpp scene_model.cpp view.cpp video_encoder.cpp lip_snapshot.cpp trace_animation.cpp
            digit_snapshot.cpp gl_backend.cpp egl_display.cpp render_pool.cpp run_video.cpp
            lip_video.cpp)
target_link_libraries(stride_render PUBLIC stride_mpc stride_control mujoco::mujoco PRIVATE PkgConfig::OSMESA PkgConfig::LIBPNG PkgConfig::FFMPEG ${CMAKE_DL_LIBS})
target_include_directories(stride_render PRIVATE ${EGL_INCLUDE_DIR})
