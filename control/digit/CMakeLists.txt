# stride_digit: the project's Digit MuJoCo model (assets/digit/digit.xml) loaded and indexed by name.
add_library(stride_digit digit_model.cpp digit_index.cpp mujoco_xml.cpp)
target_include_directories(stride_digit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(stride_digit PUBLIC mujoco::mujoco stride_core)
# Default asset folder; the STRIDE_ASSETS environment variable overrides it at run time.
target_compile_definitions(stride_digit PRIVATE STRIDE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
