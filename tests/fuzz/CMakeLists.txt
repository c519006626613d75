# libFuzzer targets (configure with -DSTRIDE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; docs/RELIABILITY.md).
foreach(target fuzz_scene fuzz_corridor_file fuzz_pipeline fuzz_qp)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE stride_scene)
target_link_libraries(fuzz_corridor_file PRIVATE stride_corridor)
target_link_libraries(fuzz_pipeline PRIVATE stride_corridor stride_exact CGAL::CGAL)
target_link_libraries(fuzz_qp PRIVATE stride_qp)
