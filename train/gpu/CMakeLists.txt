# The trainer-only build for a machine with PyTorch and a GPU but none of Vulkan, OpenCASCADE
# and TBB (train/gpu/build.sh configures it; docs/training.md, "On a CUDA machine"): nvd-train,
# nvd-unpack and nvd-torch-unet-bench from the sources of train/ and the few of core/, net/,
# io/ and grid/ they need, by path. Eigen, CLI11 and zlib come from the system when found, else
# from NVD_GPU_DEPS (the folder train/gpu/pack_data.sh packs from this machine's headers).
cmake_minimum_required(VERSION 3.18)
project(nvd_train_gpu LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

get_filename_component(NVD_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(NVD_GPU_DEPS "" CACHE PATH "folder with eigen3/, CLI11/ and zlib/ for what the system lacks")

find_package(Torch REQUIRED)
# A pip PyTorch may be built with the old libstdc++ ABI (TORCH_CXX_FLAGS sets
# _GLIBCXX_USE_CXX11_ABI). Our libraries pass std::string and std::vector to the ones that link
# libtorch, so every source of this build gets the same flags, not only torch's consumers.
string(APPEND CMAKE_CXX_FLAGS " ${TORCH_CXX_FLAGS}")
find_package(Threads REQUIRED)

add_library(nvd_gpu_deps INTERFACE)
target_include_directories(nvd_gpu_deps INTERFACE ${NVD_ROOT})
target_link_libraries(nvd_gpu_deps INTERFACE Threads::Threads)

find_package(Eigen3 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen)
  target_link_libraries(nvd_gpu_deps INTERFACE Eigen3::Eigen)
elseif(EXISTS ${NVD_GPU_DEPS}/eigen3/Eigen/Core)
  target_include_directories(nvd_gpu_deps SYSTEM INTERFACE ${NVD_GPU_DEPS}/eigen3)
else()
  message(FATAL_ERROR "Eigen not found: install it or give -DNVD_GPU_DEPS=DIR holding eigen3/Eigen (train/gpu/pack_data.sh)")
endif()
find_package(CLI11 QUIET)
if(TARGET CLI11::CLI11)
  target_link_libraries(nvd_gpu_deps INTERFACE CLI11::CLI11)
elseif(EXISTS ${NVD_GPU_DEPS}/CLI11/CLI/CLI.hpp)
  target_include_directories(nvd_gpu_deps SYSTEM INTERFACE ${NVD_GPU_DEPS}/CLI11)
else()
  message(FATAL_ERROR "CLI11 not found: install it or give -DNVD_GPU_DEPS=DIR holding CLI11/CLI/CLI.hpp")
endif()
find_package(ZLIB QUIET)
if(TARGET ZLIB::ZLIB)
  set(nvd_zlib ZLIB::ZLIB)
elseif(EXISTS ${NVD_GPU_DEPS}/zlib/zlib.h AND EXISTS ${NVD_GPU_DEPS}/zlib/libz.a)
  add_library(nvd_zlib STATIC IMPORTED)
  set_target_properties(nvd_zlib PROPERTIES IMPORTED_LOCATION ${NVD_GPU_DEPS}/zlib/libz.a
                                            INTERFACE_INCLUDE_DIRECTORIES ${NVD_GPU_DEPS}/zlib)
  set(nvd_zlib nvd_zlib)
else()
  message(FATAL_ERROR "zlib not found: install it or give -DNVD_GPU_DEPS=DIR holding zlib/zlib.h and zlib/libz.a")
endif()
find_package(TBB QUIET)
set(nvd_tbb "")
if(TARGET TBB::tbb)
  set(nvd_tbb TBB::tbb)
  message(STATUS "nvd train/gpu: libtorch ${Torch_VERSION}, TBB found")
else()
  message(STATUS "nvd train/gpu: libtorch ${Torch_VERSION}, no TBB: train/gpu/serial_tbb's tbb::parallel_for")
endif()

# core, net and io: what the trainer, the weight format and the parity files need.
add_library(nvd_gpu_base STATIC
  ${NVD_ROOT}/core/frame.cpp
  ${NVD_ROOT}/core/kd_tree.cpp
  ${NVD_ROOT}/core/closest_point_on_triangle.cpp
  ${NVD_ROOT}/net/architecture.cpp
  ${NVD_ROOT}/net/weights.cpp
  ${NVD_ROOT}/io/npy.cpp
  ${NVD_ROOT}/io/grid_npy.cpp
  ${NVD_ROOT}/io/input_file.cpp
  ${NVD_ROOT}/io/output_file.cpp
  ${NVD_ROOT}/train/patch_file.cpp
)
target_link_libraries(nvd_gpu_base PUBLIC nvd_gpu_deps)

# nvd-unpack: the point UDF and the analytic rule of grid/, and the pack reader.
# boundary_network.cpp is there for the symbol boundary.cpp's source switch names: built
# without NVD_GRID_HAVE_NETWORK, it only reports that the network source is missing.
add_library(nvd_gpu_pack STATIC
  ${NVD_ROOT}/grid/point_udf_nodes.cpp
  ${NVD_ROOT}/grid/udf_reference.cpp
  ${NVD_ROOT}/grid/boundary.cpp
  ${NVD_ROOT}/grid/boundary_network.cpp
  ${NVD_ROOT}/train/patch_features.cpp
  ${NVD_ROOT}/train/patch_pack.cpp
)
target_link_libraries(nvd_gpu_pack PUBLIC nvd_gpu_base PRIVATE ${nvd_zlib} ${nvd_tbb})
if(NOT nvd_tbb)
  target_include_directories(nvd_gpu_pack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/serial_tbb)
endif()

include(${NVD_ROOT}/train/torch_sources.cmake)
list(TRANSFORM NVD_TRAIN_TORCH_SOURCES PREPEND ${NVD_ROOT}/train/)
add_library(nvd_gpu_torch STATIC ${NVD_TRAIN_TORCH_SOURCES})
target_link_libraries(nvd_gpu_torch PUBLIC nvd_gpu_base ${TORCH_LIBRARIES})

add_executable(nvd-train ${NVD_ROOT}/train/nvd_train.cpp)
target_link_libraries(nvd-train PRIVATE nvd_gpu_torch)
add_executable(nvd-torch-unet-bench ${NVD_ROOT}/train/torch_unet_bench.cpp)
target_link_libraries(nvd-torch-unet-bench PRIVATE nvd_gpu_torch)
add_executable(nvd-unpack ${NVD_ROOT}/train/nvd_unpack.cpp)
target_link_libraries(nvd-unpack PRIVATE nvd_gpu_pack)
