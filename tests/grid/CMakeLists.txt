nvd_add_test(test_grid_udf GPU SOURCES udf_test.cpp LIBS nvd_grid)
