nvd_add_test(test_core_kd_tree SOURCES test_kd_tree.cpp LIBS nvd_core)
