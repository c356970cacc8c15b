nvd_add_test(test_pipeline_boundary_of GPU SOURCES boundary_of_test.cpp LIBS nvd_pipeline nvd_grid)
target_compile_definitions(test_pipeline_boundary_of PRIVATE NVD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
nvd_add_test(test_pipeline_pick_boundary GPU SOURCES pick_boundary_test.cpp LIBS nvd_pipeline nvd_grid nvd_fit)
target_compile_definitions(test_pipeline_pick_boundary PRIVATE NVD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
