# fit/brep/: the model's solid with OpenCASCADE: occupancy, the arrangement of bounded
# surfaces, min-cut labelling, shells, checks and repairs, faces of one surface merged, the
# share of input points on the faces.
file(GLOB NVD_FIT_BREP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit_brep STATIC ${NVD_FIT_BREP_SOURCES})
target_link_libraries(nvd_fit_brep PUBLIC nvd_fit_topology nvd_fit_model nvd_fit_primitives nvd_core nvd_io
  nvd_options TBB::tbb ${NVD_FIT_OCC_KITS})
