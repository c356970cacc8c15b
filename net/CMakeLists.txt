# The NVD-Net U-Net: weights (file format, BN folding), the plain CPU reference of every op,
# the backend interface and the whole-grid inference driver. No libtorch here: only nvd-bench
# links it.
add_library(nvd_net STATIC
  architecture.cpp
  weights.cpp
  folded.cpp
  cpu_ops.cpp
  cpu_backend.cpp
  inference.cpp
)
target_link_libraries(nvd_net PUBLIC nvd_options nvd_core TBB::tbb)
