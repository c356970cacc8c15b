add_library(nvd_engine STATIC
  vk_check.cpp
  context.cpp
  memory.cpp
  pipeline.cpp
  recorder.cpp
)
target_link_libraries(nvd_engine PUBLIC nvd_core nvd_options Vulkan::Vulkan PRIVATE nvd_shaders)
if("net" IN_LIST NVD_MODULES)
  add_subdirectory(ops)
endif()
