# render/: pictures. A MuJoCo model built from a scene (and corridor), overlays drawn as user geoms each frame from a
# read-only snapshot, an OSMesa offscreen context, PNG and MP4 writers. Depends on planner/ (read-only); planner and
# control never include anything from here.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
add_library(stride_render offscreen_context.cpp png_io.cpp scene_model.cpp view.cpp video_encoder.cpp lip_snapshot.cpp trace_animation.cpp
            digit_snapshot.cpp run_video.cpp lip_video.cpp)
target_link_libraries(stride_render PUBLIC stride_mpc stride_control mujoco::mujoco PRIVATE PkgConfig::OSMESA PkgConfig::LIBPNG PkgConfig::FFMPEG)
