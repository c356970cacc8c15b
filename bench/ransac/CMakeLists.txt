# nvd-ransac: CGAL 5.5 Efficient RANSAC baseline (bench only). CGAL's Shape_detection is
# GPL-3.0-or-later, so it is linked into this executable and its test, never into an nvd_*
# library or the nvd CLI.
find_package(CGAL QUIET)
if(NOT CGAL_FOUND)
  message(STATUS "nvd-ransac: CGAL not found, the RANSAC baseline is not built")
  return()
endif()
foreach(dep nvd_io nvd_eval)
  if(NOT TARGET ${dep})
    message(STATUS "nvd-ransac: ${dep} is not configured (NVD_MODULES), the RANSAC baseline is not built")
    return()
  endif()
endforeach()
include(CGAL_Eigen3_support)  # jet normal estimation needs Eigen's SVD
if(NOT TARGET CGAL::Eigen3_support)
  message(STATUS "nvd-ransac: CGAL Eigen3 support missing, the RANSAC baseline is not built")
  return()
endif()

add_library(nvd_bench_ransac STATIC
  ransac_settings.cpp
  project_onto_shape.cpp
  detect_shapes.cpp
  write_ransac_output.cpp
)
target_link_libraries(nvd_bench_ransac PUBLIC nvd_options nvd_core nvd_io nvd_eval
  PRIVATE CGAL::CGAL CGAL::Eigen3_support nlohmann_json::nlohmann_json)
# Boost 1.74 (pulled in by CGAL) uses std::unary_function, deprecated in C++17.
target_compile_options(nvd_bench_ransac PRIVATE -Wno-deprecated-declarations)

add_executable(nvd-ransac main.cpp)
set_target_properties(nvd-ransac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(nvd-ransac PRIVATE nvd_bench_ransac CLI11::CLI11)
