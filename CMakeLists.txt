cmake_minimum_required(VERSION 3.20)
project(nvd LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(NVD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(NVD_WITH_TORCH "Build nvd-train (the libtorch trainer) and nvd-bench's libtorch comparison when libtorch is installed" ON)
option(NVD_WITH_CGAL "Build the CGAL Efficient RANSAC baseline (GPL-3, bench only)" ON)

find_package(Vulkan REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

# Shared warnings/includes for every nvd library.
add_library(nvd_options INTERFACE)
# Sources include "core/grid.h" etc. relative to the source root; installed headers keep that
# layout under <prefix>/include/nvd (cmake/nvdInstall.cmake).
target_include_directories(nvd_options INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:include/nvd>)
target_link_libraries(nvd_options INTERFACE Eigen3::Eigen Threads::Threads)

# Stage libraries, in data-flow order. Each folder owns its CMakeLists.txt.
# NVD_MODULES lets a developer configure a subset while other folders are mid-change.
set(NVD_MODULES "core;shaders;engine;io;normals;net;grid;cad;synth;eval;fit;pipeline;render;train" CACHE STRING "stage folders to build")
option(NVD_BUILD_CLI "Build the nvd CLI" ON)
# OpenCASCADE only where a folder that uses it is configured (the CLI links them all), so the
# GPU stages alone (NVD_MODULES "core;shaders;engine;io;normals;net;grid", NVD_BUILD_CLI off)
# configure on a machine without it (bench/gpu/README.md).
set(nvd_needs_occ ${NVD_BUILD_CLI})
foreach(dir cad synth fit pipeline render)
  if(dir IN_LIST NVD_MODULES)
    set(nvd_needs_occ ON)
  endif()
endforeach()
if(nvd_needs_occ)
  find_package(OpenCASCADE REQUIRED)
endif()
foreach(dir ${NVD_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(NVD_BUILD_CLI)
  add_subdirectory(cli)
endif()
# The Python module (python/): built when Debian's pybind11 is found, optional otherwise.
option(NVD_BUILD_PYTHON "Build the nvd Python module when pybind11 is found" ON)
if(NVD_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
# Install rules and the CMake package (bench/ is never installed).
include(cmake/nvdInstall.cmake)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(NVD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
