add_library(stride_scene scene.cpp trajectory_pieces.cpp scene_io.cpp json_reader.cpp)
target_link_libraries(stride_scene PUBLIC stride_geometry nlohmann_json::nlohmann_json)
add_library(stride_mapgen map_generator.cpp room.cpp crossing_scenes.cpp traffic_scenes.cpp)
target_link_libraries(stride_mapgen PUBLIC stride_scene)
