# bench/: the benches' per-item result store (--items DIR, --shard K/N), generic over the benches' JSON results.
# Uses planner/core only; app/ (the benches, `stride bench merge`) and python/ (stride.read_bench_items) use it.
add_library(stride_bench items.cpp)
target_link_libraries(stride_bench PUBLIC stride_core nlohmann_json::nlohmann_json)
