nvd_add_test(test_grid_udf GPU SOURCES udf_test.cpp LIBS nvd_grid)
nvd_add_test(test_grid_ccl GPU SOURCES ccl_test.cpp LIBS nvd_grid)
nvd_add_test(test_grid_cells GPU SOURCES cells_test.cpp LIBS nvd_grid)
