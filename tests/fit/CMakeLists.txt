# One test executable per group of fitters / stages; each is added once its source exists.
# The surface fitters and Levenberg-Marquardt link fit/primitives alone (no OpenCASCADE).
foreach(t surface_fitters levenberg_marquardt)
  nvd_add_test(test_fit_${t} SOURCES test_${t}.cpp LIBS nvd_fit_primitives)
endforeach()
foreach(t curve_fitters fit_cell unify_faces unify_faces_per_surface shape_job_in_child
    points_on_faces step_round_trip support_fit_error solid_steps model_json)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.cpp)
    nvd_add_test(test_fit_${t} SOURCES test_${t}.cpp LIBS nvd_fit)
  endif()
endforeach()
# End to end on CAD parts: GPU UDF and cells under lavapipe, the ground-truth boundary.
nvd_add_test(test_fit_reconstruct_parts GPU SOURCES test_reconstruct_parts.cpp LIBS nvd_fit nvd_grid nvd_cad nvd_eval)
nvd_add_test(test_fit_build_solid SOURCES test_build_solid.cpp LIBS nvd_fit nvd_cad TKFillet TKBO)
