# pipeline/: the reconstruction chain that `nvd reconstruct` (cli/) and the Python module
# (python/) share: UDF, boundary, cells on the GPU, then fitting and the B-Rep solid.
include(GNUInstallDirs)
add_library(nvd_pipeline STATIC run_reconstruction.cpp shipped_weights.cpp)
# nvd_net: the weight file is read once up front (boundaryFromFlag).
target_link_libraries(nvd_pipeline PUBLIC nvd_grid nvd_fit_output nvd_options PRIVATE nvd_net)
target_compile_definitions(nvd_pipeline PRIVATE
  NVD_INSTALL_WEIGHTS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/nvd/weights"
  NVD_SOURCE_WEIGHTS_DIR="${PROJECT_SOURCE_DIR}/weights")

# The shipped weights sit next to the build tree's executable (build/weights/) and are
# installed into the data folder, where findShippedWeights() looks.
file(GLOB NVD_SHIPPED_WEIGHTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/weights/*.nvdw)
foreach(w ${NVD_SHIPPED_WEIGHTS})
  get_filename_component(name ${w} NAME)
  configure_file(${w} ${CMAKE_BINARY_DIR}/weights/${name} COPYONLY)
endforeach()
if(NVD_SHIPPED_WEIGHTS)
  install(FILES ${NVD_SHIPPED_WEIGHTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/nvd/weights)
endif()
