add_executable(stride main.cpp cmd_corridor.cpp cmd_gen_maps.cpp cmd_bench_corridor.cpp cmd_plan.cpp cmd_bench_mpc.cpp cmd_render.cpp cmd_run.cpp cmd_bench_render.cpp cmd_bench_qp.cpp fig4_chart.cpp
               cmd_walk.cpp)
target_link_libraries(stride PRIVATE stride_corridor stride_mpc stride_exact stride_mapgen stride_render stride_qp CLI11::CLI11)
# PLplot (Debian libplplot-dev) for the Fig. 4 bar chart of `stride bench corridor --png`.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
target_link_libraries(stride PRIVATE PkgConfig::PLPLOT)
