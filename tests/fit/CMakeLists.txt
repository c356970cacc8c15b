# One test executable per group of fitters / stages; each is added once its source exists.
# The surface fitters and Levenberg-Marquardt link fit/primitives alone (no OpenCASCADE).
foreach(t surface_fitters levenberg_marquardt)
  nvd_add_test(test_fit_${t} SOURCES test_${t}.cpp LIBS nvd_fit_primitives)
endforeach()
# The other tests link the stage they test (fit/<stage>/, docs/architecture.md).
nvd_add_test(test_fit_fit_cell SOURCES test_fit_cell.cpp LIBS nvd_fit_cells)
foreach(t unify_faces unify_faces_per_surface shape_job_in_child points_on_faces step_round_trip solid_steps solid_occupancy)
  nvd_add_test(test_fit_${t} SOURCES test_${t}.cpp LIBS nvd_fit_brep)
endforeach()
nvd_add_test(test_fit_support_fit_error SOURCES test_support_fit_error.cpp LIBS nvd_fit)
foreach(t curve_fitters model_json)
  nvd_add_test(test_fit_${t} SOURCES test_${t}.cpp LIBS nvd_fit_output)
endforeach()
nvd_add_test(test_fit_brep_layout SOURCES test_brep_layout.cpp LIBS nvd_fit_output TKPrim TKBO)
# End to end on CAD parts: GPU UDF and cells under lavapipe, the ground-truth boundary.
nvd_add_test(test_fit_reconstruct_parts GPU SOURCES test_reconstruct_parts.cpp LIBS nvd_fit_output nvd_grid nvd_cad nvd_eval)
nvd_add_test(test_fit_build_solid SOURCES test_build_solid.cpp LIBS nvd_fit_output nvd_cad TKFillet TKBO)
