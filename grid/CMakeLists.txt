# Host side of the grid stage: UDF + direction field, boundary sources, hole filling,
# connected components and the cell graph. GPU passes live in shaders/{udf,boundary,cells,ccl}_*.
add_library(nvd_grid STATIC
  gpu_util.cpp
  device_limits.cpp
  udf.cpp
  udf_reference.cpp
  point_udf_nodes.cpp
  analytic_shapes.cpp
  udf_accuracy.cpp
  boundary.cpp
  boundary_network.cpp
  hole_filling.cpp
  hole_filling_reference.cpp
  ccl.cpp
  ccl_reference.cpp
  cell_graph.cpp
  cells.cpp
  cell_graph_json.cpp
  udf_input.cpp
)
target_link_libraries(nvd_grid PUBLIC nvd_engine nvd_io nvd_normals nvd_core nvd_options TBB::tbb PRIVATE nlohmann_json::nlohmann_json)
# The NVD-Net boundary source needs the network and its Vulkan backend.
if(TARGET nvd_net AND TARGET nvd_engine_unet)
  target_link_libraries(nvd_grid PUBLIC nvd_engine_unet nvd_net)
  target_compile_definitions(nvd_grid PRIVATE NVD_GRID_HAVE_NETWORK=1)
endif()
