add_library(stride_geometry polygon.cpp polyline.cpp ellipse_distance.cpp hpolytope.cpp inflate.cpp small_lp.cpp chebyshev.cpp mvie.cpp)
target_link_libraries(stride_geometry PUBLIC stride_core Eigen3::Eigen)
