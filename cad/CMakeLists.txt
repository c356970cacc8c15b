# Ground truth from B-Rep files (OpenCASCADE): typed primitives, evaluation layout,
# simulated input scans and Voronoi labels.
add_library(nvd_cad STATIC
  read_shape.cpp
  sew_faces.cpp
  canonical_shape.cpp
  extract_ground_truth.cpp
  same_geometry.cpp
  merge_same_surfaces.cpp
  sample_surface.cpp
  sample_curve.cpp
  poisson_points.cpp
  add_gaussian_noise.cpp
  ground_truth_json.cpp
  write_evaluation_layout.cpp
  triangulate_shape.cpp
  feature_mesh.cpp
  nearest_primitive_mesh.cpp
  triangle_bvh.cpp
  voronoi_labels.cpp
  nearest_primitive_exact.cpp
)
target_include_directories(nvd_cad SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(nvd_cad PUBLIC nvd_core nvd_options
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKShHealing
  TKFillet TKMesh TKXSBase TKSTEPBase TKSTEP TKIGES
  PRIVATE nvd_io TBB::tbb nlohmann_json::nlohmann_json)
