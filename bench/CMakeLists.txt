# nvd-bench: every bench/bench_*.cpp registers one sub-command (bench/bench_registry.h).
# libtorch is optional and linked here and into nvd-train only (never into the nvd CLI):
# torch_*.cpp files are built when the trainer's nvd_train_torch library exists.
file(GLOB NVD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB NVD_BENCH_TORCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/torch_*.cpp)
list(REMOVE_ITEM NVD_BENCH_SOURCES ${NVD_BENCH_TORCH_SOURCES})

# The sub-commands are compiled once (an object library, so their static registrars stay) and
# linked into nvd-bench and into nvd-bench-kit, the copy without libtorch or OpenCASCADE that
# the GPU kit carries to a machine that has neither (bench/gpu/README.md).
add_library(nvd_bench_commands OBJECT ${NVD_BENCH_SOURCES})
target_link_libraries(nvd_bench_commands PUBLIC nvd_options CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
foreach(lib nvd_core nvd_engine nvd_engine_unet nvd_io nvd_net nvd_grid)
  if(TARGET ${lib})
    target_link_libraries(nvd_bench_commands PUBLIC ${lib})
  endif()
endforeach()
if(TARGET nvd_engine_unet)
  target_compile_definitions(nvd_bench_commands PRIVATE NVD_BENCH_HAVE_VULKAN_UNET=1)
endif()

add_executable(nvd-bench-kit)
set_target_properties(nvd-bench-kit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(nvd-bench-kit PRIVATE nvd_bench_commands)

add_executable(nvd-bench)
set_target_properties(nvd-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(nvd-bench PRIVATE nvd_bench_commands)
foreach(lib nvd_cad nvd_synth nvd_eval nvd_fit)
  if(TARGET ${lib})
    target_link_libraries(nvd-bench PRIVATE ${lib})
  endif()
endforeach()

# The torch runner uses the trainer's libtorch U-Net (train/torch_unet.h), so it is built
# whenever that library is: NVD_WITH_TORCH on and libtorch found (train/CMakeLists.txt).
if(TARGET nvd_train_torch)
  message(STATUS "nvd-bench: libtorch found, the torch comparison is built")
  target_sources(nvd-bench PRIVATE ${NVD_BENCH_TORCH_SOURCES})
  target_link_libraries(nvd-bench PRIVATE nvd_train_torch)
  target_compile_definitions(nvd-bench PRIVATE NVD_BENCH_HAVE_TORCH=1)
else()
  message(STATUS "nvd-bench: libtorch not found (or NVD_WITH_TORCH off), torch fields will be null")
endif()

# CGAL Efficient RANSAC baseline (GPL-3): its own executable, nvd-ransac.
if(NVD_WITH_CGAL)
  add_subdirectory(ransac)
endif()
