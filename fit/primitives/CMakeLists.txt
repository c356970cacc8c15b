# fit/primitives/: the lowest layer of the Fit half, with no OpenCASCADE: the surface and curve
# types, one fitter per file, the one Levenberg-Marquardt, and the tolerances they share. The
# rest of fit/ (nvd_fit) builds on it; nothing here includes anything from the rest of fit/.
file(GLOB NVD_FIT_PRIMITIVES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nvd_fit_primitives STATIC ${NVD_FIT_PRIMITIVES_SOURCES})
target_link_libraries(nvd_fit_primitives PUBLIC nvd_core nvd_options)
