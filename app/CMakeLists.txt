add_executable(stride main.cpp cmd_corridor.cpp cmd_gen_maps.cpp cmd_bench_corridor.cpp cmd_plan.cpp cmd_bench_mpc.cpp cmd_render.cpp cmd_run.cpp cmd_bench_render.cpp)
target_link_libraries(stride PRIVATE stride_corridor stride_mpc stride_exact stride_mapgen stride_render CLI11::CLI11)
