# stride_qp: a dense strictly convex QP solver (Goldfarb-Idnani dual active set) for the OSC-QP of the Digit
# controller, plus the random OSC-sized problem generator used by its tests and `stride bench qp`. Eigen only.
add_library(stride_qp active_set_qp.cpp qp_kkt.cpp random_qp.cpp)
target_include_directories(stride_qp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stride_qp PUBLIC Eigen3::Eigen)
