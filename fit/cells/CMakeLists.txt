# fit/cells/: from cells to surfaces, no OpenCASCADE: the per-cell cascade (fit_cell), RANSAC
# for cells that hold several faces and for the residue, growth over the band and merging,
# common boundaries, axis snapping, point clusters.
file(GLOB NVD_FIT_CELLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit_cells STATIC ${NVD_FIT_CELLS_SOURCES})
target_link_libraries(nvd_fit_cells PUBLIC nvd_fit_model nvd_fit_primitives nvd_core nvd_options TBB::tbb)
