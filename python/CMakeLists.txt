# python/: the Python module `stride` (pybind11, Debian pybind11-dev; docs/python.md). The package goes to
# build/python/stride: python/stride/__init__.py beside the compiled _stride module, so that
# `PYTHONPATH=build/python python3 -c "import stride"` works from the build tree; `cmake --install` puts it in
# Debian's dist-packages of the install prefix (/usr/local/lib/python3.11/dist-packages by default, on the path of
# Debian's python3).
pybind11_add_module(_stride module.cpp errors.cpp work_hook.cpp options.cpp scene.cpp corridor.cpp plan.cpp run.cpp
                    render.cpp bench_items.cpp
                    bench_corridor.cpp)
target_include_directories(_stride PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(_stride PRIVATE stride_bench stride_bench_corridor stride_loop stride_render stride_corridor stride_exact stride_mpc stride_mapgen)
set(STRIDE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/stride)
set_target_properties(_stride PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${STRIDE_PYTHON_DIR})
configure_file(stride/__init__.py ${STRIDE_PYTHON_DIR}/__init__.py COPYONLY)

set(STRIDE_PYTHON_INSTALL_DIR
    lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/stride CACHE STRING
    "where `cmake --install` puts the package, relative to the prefix (Debian's python3 path)")
install(TARGETS _stride LIBRARY DESTINATION ${STRIDE_PYTHON_INSTALL_DIR})
install(FILES stride/__init__.py DESTINATION ${STRIDE_PYTHON_INSTALL_DIR})

# The pytest suite (Debian python3-pytest) compares the module with the CLI (build/app/stride) and runs the
# examples; ctest runs it with the module on PYTHONPATH.
add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/tests
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python PROPERTIES
                     ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STRIDE_CLI=$<TARGET_FILE:stride>")
