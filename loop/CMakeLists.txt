# loop/: the closed loop, planner and robot in time. Digit's corridor run (the sequential MPC as the footstep source
# of the Digit simulation, outcome checks, stalls, re-plans, scene edits), its step policies beyond the paper (step
# timing, the safest step, the capture step) and the push schedules. Uses planner/ and control/; render/ and app/
# use it, never the other way.
add_library(stride_loop corridor_run.cpp run_report.cpp push_schedule.cpp step_timing.cpp safest_step.cpp)
target_link_libraries(stride_loop PUBLIC stride_control stride_mpc)
