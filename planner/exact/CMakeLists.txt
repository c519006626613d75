# Exact geometry with CGAL (Epeck: exact predicates and constructions). Used by the checks of tests and benchmarks,
# never inside the planner's hot loops.
add_library(stride_exact exact_checks.cpp)
target_link_libraries(stride_exact PUBLIC stride_corridor PRIVATE CGAL::CGAL)
