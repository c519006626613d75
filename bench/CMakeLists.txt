# bench/: what the benches share beyond the CLI, for the CLI (app/) and the Python module (python/).
# stride_bench: the per-item result store (--items DIR, --shard K/N; items.h), generic over the benches' JSON
# results; uses planner/core only.
add_library(stride_bench items.cpp)
target_link_libraries(stride_bench PUBLIC stride_core nlohmann_json::nlohmann_json)
# stride_bench_corridor: one map of `stride bench corridor` (corridor_row.h): the seed path, Algorithm 1 and Liu et
# al., timed and checked exactly (CGAL, planner/exact).
add_library(stride_bench_corridor corridor_row.cpp)
target_link_libraries(stride_bench_corridor PUBLIC stride_corridor stride_exact nlohmann_json::nlohmann_json)
