nvd_add_test(test_vkunet_ops GPU SOURCES ops_test.cpp LIBS nvd_engine_unet nvd_net)
nvd_add_test(test_vkunet_network GPU SOURCES network_test.cpp LIBS nvd_engine_unet nvd_net)
nvd_add_test(test_vkunet_winograd GPU SOURCES winograd_test.cpp LIBS nvd_engine_unet nvd_net)
