add_library(stride_mpc mpc_params.cpp moving_barrier.cpp swept_barrier.cpp path_clearance.cpp mpc_problem.cpp mpc_solver.cpp dense_qp.cpp sqp_solver.cpp escape_step.cpp
            ipopt_solver.cpp
            recovery.cpp sequential_mpc.cpp plan_io.cpp crossing_obstacles.cpp velocity_command.cpp corridor_mpc.cpp
            replanning.cpp lip_pushes.cpp path_timing.cpp)
target_link_libraries(stride_mpc PUBLIC stride_lip stride_corridor PRIVATE PkgConfig::IPOPT)
