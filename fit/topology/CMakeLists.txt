# fit/topology/: where the surfaces meet: OCC intersections (occ_geometry converts our types),
# curves trimmed along common boundaries, vertices where curves meet.
file(GLOB NVD_FIT_TOPOLOGY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit_topology STATIC ${NVD_FIT_TOPOLOGY_SOURCES})
target_include_directories(nvd_fit_topology SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(nvd_fit_topology PUBLIC nvd_fit_cells nvd_fit_model nvd_fit_primitives nvd_core nvd_options
  ${NVD_FIT_OCC_KITS})
