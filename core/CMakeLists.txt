add_library(nvd_core STATIC
  frame.cpp
  kd_tree.cpp
  closest_point_on_triangle.cpp
  reuse_freed_memory.cpp
)
target_link_libraries(nvd_core PUBLIC nvd_options)
