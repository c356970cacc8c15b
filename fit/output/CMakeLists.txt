# fit/output/: what a reconstruction writes: the layout read off the solid, model.json's schema
# (written and read back), model.step, the meshes and samples, all into one atomic folder.
file(GLOB NVD_FIT_OUTPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit_output STATIC ${NVD_FIT_OUTPUT_SOURCES})
target_link_libraries(nvd_fit_output PUBLIC nvd_fit nvd_fit_brep nvd_fit_cells nvd_fit_model nvd_core nvd_io
  nvd_normals nvd_eval nvd_cad nvd_options nlohmann_json::nlohmann_json ${NVD_FIT_OCC_KITS})
