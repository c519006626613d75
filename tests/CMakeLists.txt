include(GoogleTest)
set(STRIDE_SAMPLE_MAPS "${PROJECT_SOURCE_DIR}/tests/data/maps-sample")
add_executable(stride_tests test_geometry.cpp test_corridor.cpp test_mvie.cpp test_small_lp.cpp reference/ipopt_mvie.cpp reference/ipopt_qp.cpp test_scene_io.cpp test_render.cpp
               test_lip.cpp test_mpc.cpp test_replanning.cpp test_trace_animation.cpp test_liu_corridor.cpp
               test_bounds.cpp test_atomic_write.cpp test_regressions.cpp test_plan_io.cpp test_trace_io.cpp test_safest_step.cpp
               test_qp.cpp test_osc_qp.cpp test_support_polygon.cpp test_cli.cpp test_bench_merge.cpp test_digit_model.cpp test_control.cpp test_gui.cpp test_path_safety.cpp test_swept_safety.cpp
               test_step_timing.cpp test_scene_sets.cpp test_escape.cpp test_grid_seed_path.cpp test_obstacle_index.cpp
               test_cli_seed_path.cpp test_input_scale.cpp test_seed_clearance.cpp
               test_render_pool.cpp test_cli_render.cpp test_path_timing.cpp)
target_link_libraries(stride_tests PRIVATE stride_mpc stride_corridor stride_exact stride_mapgen GTest::gtest_main)
target_link_libraries(stride_tests PRIVATE PkgConfig::IPOPT CGAL::CGAL stride_render)
target_link_libraries(stride_tests PRIVATE stride_qp stride_digit stride_control stride_loop)
target_compile_definitions(stride_tests PRIVATE STRIDE_SAMPLE_MAPS="${STRIDE_SAMPLE_MAPS}"
                           STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           STRIDE_EXE="$<TARGET_FILE:stride>")
add_dependencies(stride_tests stride)
gtest_discover_tests(stride_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp")

if(STRIDE_FUZZ)
  add_subdirectory(fuzz)
endif()
