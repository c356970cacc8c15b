# fit/model/: the Reconstruction (surfaces with their band nodes, curves, vertices, their
# incidences, the stage report) that every later Fit stage reads; types only, no OpenCASCADE.
file(GLOB NVD_FIT_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit_model STATIC ${NVD_FIT_MODEL_SOURCES})
target_link_libraries(nvd_fit_model PUBLIC nvd_fit_primitives nvd_core nvd_options)
