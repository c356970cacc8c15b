# Metrics of the reference evaluation (eval/README.md). Needs nvd_io for the PLY layout.
add_library(nvd_eval STATIC
  hungarian.cpp
  chamfer.cpp
  evaluation_layout.cpp
  primitive_matching.cpp
  metrics.cpp
  report.cpp
  evaluate_directories.cpp
)
target_link_libraries(nvd_eval PUBLIC nvd_options nvd_core nvd_io TBB::tbb PRIVATE nlohmann_json::nlohmann_json)
