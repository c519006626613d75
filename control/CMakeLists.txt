# control/: the Digit side. The dense QP solver (qp), the Digit model access (digit), the whole-body quantities
# and the OSC-QP (osc), the walking controller (gait) and the simulation loop that owns time (sim). Uses only the
# LIP types and the plane geometry of planner/ (planner/lip, planner/geometry) and MuJoCo; never loop/, render/ or
# app/.
add_subdirectory(qp)
add_subdirectory(digit)
add_library(stride_control osc/whole_body.cpp osc/osc_qp.cpp gait/swing_trajectory.cpp gait/lip_reference.cpp
            gait/walking_controller.cpp gait/support_polygon.cpp sim/digit_simulation.cpp)
target_link_libraries(stride_control PUBLIC stride_qp stride_digit stride_lip mujoco::mujoco)
