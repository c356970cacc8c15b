# Normals of a bare cloud (stage between reading the points and their UDF): one-sided local
# plane fits that keep sharp edges, oriented toward the outside of the cloud's own occupancy.
add_library(nvd_normals STATIC
  estimate_noise.cpp
  local_quadric.cpp
  denoise_points.cpp
  prepare_cloud.cpp
  local_planes.cpp
  estimate_normals.cpp
  orient_normals.cpp
  normal_accuracy.cpp
)
target_link_libraries(nvd_normals PUBLIC nvd_core nvd_options PRIVATE TBB::tbb)
