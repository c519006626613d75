cmake_minimum_required(VERSION 3.22)
project(stride VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

option(STRIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(STRIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (tests/fuzz, docs/RELIABILITY.md): opt-in, clang only. Instruments the whole tree for coverage
# and builds it with ASan + UBSan; build only the fuzz_* targets in such a tree.
option(STRIDE_FUZZ "Build the libFuzzer targets in tests/fuzz (requires CMAKE_CXX_COMPILER=clang++)" OFF)
if(STRIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRIDE_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian 12 package; setup.sh lists them in one place.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ompl REQUIRED)
find_package(CGAL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(GTest REQUIRED)
find_package(mujoco 2.2 REQUIRED)

# The Python module (python/, docs/python.md): on when Python 3 and pybind11 are found. Its static libraries are
# linked into a shared module, so everything is built position-independent.
option(STRIDE_PYTHON "Build the Python module stride (python/)" ON)
if(STRIDE_PYTHON AND (STRIDE_SANITIZE OR STRIDE_FUZZ))
  # python3 would have to preload the sanitizer runtimes to load an instrumented module.
  message(STATUS "Python module off in sanitizer and fuzz builds")
  set(STRIDE_PYTHON OFF)
endif()
if(STRIDE_PYTHON)
  # Debian's python3 (the one python3-numpy and python3-pytest are for), not another found first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "Python module off: Python 3 or pybind11 (pybind11-dev) not found")
    set(STRIDE_PYTHON OFF)
  endif()
endif()
if(STRIDE_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(planner)
add_subdirectory(bench)
add_subdirectory(control)
add_subdirectory(loop)
add_subdirectory(render)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
if(STRIDE_PYTHON)
  add_subdirectory(python)
endif()
