nvd_add_test(test_vkunet_ops GPU SOURCES ops_test.cpp LIBS nvd_engine_unet nvd_net)
nvd_add_test(test_vkunet_network GPU SOURCES network_test.cpp LIBS nvd_engine_unet nvd_net)
nvd_add_test(test_vkunet_winograd GPU SOURCES winograd_test.cpp LIBS nvd_engine_unet nvd_net)
# The shipped network (weights/nvdnet.nvdw) against its libtorch parity patches.
nvd_add_test(test_vkunet_shipped_weights GPU SOURCES shipped_weights_test.cpp LIBS nvd_engine_unet nvd_net nvd_io)
target_compile_definitions(test_vkunet_shipped_weights PRIVATE NVD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
