add_executable(stride main.cpp cmd_corridor.cpp cmd_gen_maps.cpp cmd_bench_corridor.cpp cmd_plan.cpp)
target_link_libraries(stride PRIVATE stride_corridor stride_mpc stride_exact stride_mapgen CLI11::CLI11)
