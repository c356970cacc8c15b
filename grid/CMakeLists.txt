# Host side of the grid stage: UDF + direction field, boundary sources, hole filling,
# connected components and the cell graph. GPU passes live in shaders/{udf,boundary,cells,ccl}_*.
add_library(nvd_grid STATIC
  gpu_util.cpp
  kd_tree.cpp
  udf.cpp
  udf_reference.cpp
  analytic_shapes.cpp
  udf_accuracy.cpp
)
target_link_libraries(nvd_grid PUBLIC nvd_engine nvd_io nvd_core nvd_options TBB::tbb)
