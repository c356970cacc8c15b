# nvd-bench: every bench/bench_*.cpp registers one sub-command (bench/bench_registry.h).
# libtorch is optional and linked here and into nvd-train only (never into the nvd CLI):
# torch_*.cpp files are built when the trainer's nvd_train_torch library exists.
file(GLOB NVD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB NVD_BENCH_TORCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/torch_*.cpp)
list(REMOVE_ITEM NVD_BENCH_SOURCES ${NVD_BENCH_TORCH_SOURCES})

add_executable(nvd-bench ${NVD_BENCH_SOURCES})
set_target_properties(nvd-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(nvd-bench PRIVATE nvd_options CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb)
foreach(lib nvd_core nvd_engine nvd_engine_unet nvd_io nvd_net nvd_grid nvd_cad nvd_synth nvd_eval nvd_fit)
  if(TARGET ${lib})
    target_link_libraries(nvd-bench PRIVATE ${lib})
  endif()
endforeach()
if(TARGET nvd_engine_unet)
  target_compile_definitions(nvd-bench PRIVATE NVD_BENCH_HAVE_VULKAN_UNET=1)
endif()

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
