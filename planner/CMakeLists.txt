# planner/: geometry, scene model and I/O, corridor algorithms (later: LIP and MPC).
# Libraries, one-way: stride_core <- stride_geometry <- stride_scene <- stride_corridor; stride_exact (CGAL) is
# used only by checks, tests and benchmarks.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(scene)
add_subdirectory(corridor)
add_subdirectory(exact)
add_subdirectory(lip)
add_subdirectory(mpc)
