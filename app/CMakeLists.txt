add_executable(stride main.cpp cmd_corridor.cpp cmd_gen_maps.cpp cmd_bench_corridor.cpp cmd_plan.cpp cmd_bench_mpc.cpp cmd_render.cpp cmd_run.cpp cmd_bench_render.cpp cmd_bench_qp.cpp fig4_chart.cpp
               cmd_walk.cpp run_digit.cpp cmd_bench_merge.cpp run_charts.cpp cmd_bench_push.cpp cmd_bench_digit.cpp cmd_gui.cpp
               gui/edit_history.cpp gui/scene_edits.cpp gui/document.cpp gui/corridor_stepper.cpp gui/lip_player.cpp
               gui/view_camera.cpp gui/script.cpp gui/gui_app.cpp gui/gui_mouse.cpp gui/gui_panels.cpp gui/script_runner.cpp gui/recent_files.cpp
               gui/polygon_draft.cpp gui/polygon_tool.cpp gui/run_plots.cpp gui/digit_player.cpp gui/digit_run.cpp gui/run_edit.cpp
               gui/file_dialog.cpp gui/file_controller.cpp)
target_link_libraries(stride PRIVATE stride_bench stride_bench_corridor stride_loop stride_corridor stride_mpc stride_exact stride_mapgen stride_render stride_qp CLI11::CLI11)
# PLplot (Debian libplplot-dev) for the Fig. 4 bar chart of `stride bench corridor --png`.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
target_link_libraries(stride PRIVATE PkgConfig::PLPLOT)
# The GUI (app/gui/): GLFW 3 (Debian libglfw3-dev) and Dear ImGui 1.86 with its GLFW and OpenGL3 backends (Debian
# libimgui-dev: libimgui.a, which needs stb_truetype / stb_rect_pack from libstb). No OpenGL library is linked:
# GLFW and ImGui's OpenGL3 backend load libGL at run time, and MuJoCo uses its own loader.
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_include_directories(stride PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(stride PRIVATE glfw PkgConfig::IMGUI ${CMAKE_DL_LIBS})
