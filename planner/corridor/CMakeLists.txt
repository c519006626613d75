add_library(stride_corridor obstacle_set.cpp box_tree.cpp obstacle_index.cpp seed_path.cpp free_grid.cpp grid_seed_path.cpp seed_clearance.cpp iris.cpp poly_fs_gen.cpp rewire.cpp trace.cpp trace_io.cpp corridor_io.cpp pipeline.cpp liu_corridor.cpp)
target_link_libraries(stride_corridor PUBLIC stride_scene PRIVATE ${OMPL_LIBRARIES})
target_include_directories(stride_corridor SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
