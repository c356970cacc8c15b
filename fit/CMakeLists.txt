# fit/: primitive fitting, topology and B-Rep assembly of a reconstruction. The surface and
# curve types and their fitters are fit/primitives/ (no OpenCASCADE); OpenCASCADE is used here
# for intersections and the B-Rep.
add_subdirectory(primitives)
file(GLOB NVD_FIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit STATIC ${NVD_FIT_SOURCES})
target_include_directories(nvd_fit SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(nvd_fit PUBLIC nvd_fit_primitives nvd_core nvd_normals nvd_io nvd_eval nvd_cad nvd_options TBB::tbb nlohmann_json::nlohmann_json
  TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKShHealing
  TKMesh TKXSBase TKSTEPBase TKSTEP)
