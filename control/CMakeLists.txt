# control/: the Digit side. The dense QP solver (qp), the Digit model access (digit), the whole-body quantities
# and the OSC-QP (osc), and the walking controller (gait). Uses planner/ (LIP, plan types) and MuJoCo; never
# render/ or app/.
add_subdirectory(qp)
add_subdirectory(digit)
add_library(stride_control osc/whole_body.cpp osc/osc_qp.cpp gait/swing_trajectory.cpp gait/lip_reference.cpp
            gait/walking_controller.cpp gait/support_polygon.cpp sim/digit_simulation.cpp sim/corridor_run.cpp
            sim/push_schedule.cpp)
target_link_libraries(stride_control PUBLIC stride_qp stride_digit stride_lip stride_mpc mujoco::mujoco)
