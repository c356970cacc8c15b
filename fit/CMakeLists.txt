# fit/: the Fit half of Split-and-Fit, one folder and one library per stage, in data-flow
# order; each library links only the ones before it (docs/architecture.md):
#   primitives/ (nvd_fit_primitives)  surface and curve types, the fitters, Levenberg-Marquardt
#   model/      (nvd_fit_model)       the Reconstruction that flows from the cells to the files
#   cells/      (nvd_fit_cells)       the per-cell cascade, RANSAC, growth, merging, snapping
#   topology/   (nvd_fit_topology)    intersections, trims, curves, vertices (OpenCASCADE)
#   brep/       (nvd_fit_brep)        the solid: arrangement, labelling, merging, checks (OpenCASCADE)
#   fit/        (nvd_fit)             reconstruct() and the completion: the stages in order
#   output/     (nvd_fit_output)      layout, model.json, STEP, meshes, the output folder
set(NVD_FIT_OCC_KITS TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO
    TKShHealing TKMesh TKXSBase TKSTEPBase TKSTEP)
foreach(stage primitives model cells topology brep)
  add_subdirectory(${stage})
endforeach()

file(GLOB NVD_FIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit STATIC ${NVD_FIT_SOURCES})
target_link_libraries(nvd_fit PUBLIC nvd_fit_brep nvd_fit_topology nvd_fit_cells nvd_fit_model nvd_core
  nvd_normals nvd_options TBB::tbb)

add_subdirectory(output)
