# The GPU kit (bench/gpu/README.md). `nvd-gpu-kit` builds its binaries and collects them into
# out/gpu-kit (bench/gpu/prepare.sh); GpuKit.LocalRun collects them into the build folder and
# runs the whole check on this machine's Vulkan driver (run.sh --local), failing when a step
# fails or is missing from the results (bench/gpu/results.py check).
set(nvd_gpu_kit_targets nvd-bench-kit nvd test_engine_core test_engine_memory_budget test_grid_udf test_grid_ccl
    test_grid_cells test_vkunet_ops test_vkunet_winograd test_vkunet_network test_vkunet_shipped_weights)
foreach(t ${nvd_gpu_kit_targets})
  if(NOT TARGET ${t})
    message(STATUS "GPU kit: ${t} is not configured, so neither is the kit")
    return()
  endif()
endforeach()
add_custom_target(nvd-gpu-kit
  COMMAND bash ${CMAKE_SOURCE_DIR}/bench/gpu/prepare.sh ${CMAKE_BINARY_DIR}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} USES_TERMINAL
  COMMENT "Collecting the GPU kit into out/gpu-kit")
add_dependencies(nvd-gpu-kit ${nvd_gpu_kit_targets})
add_test(NAME GpuKit.LocalRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/local_run.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(GpuKit.LocalRun PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=2")
