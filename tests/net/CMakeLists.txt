# test_ops reads the shipped weights' libtorch parity patches (weights/nvdnet-parity/).
nvd_add_test(test_net_ops SOURCES test_ops.cpp LIBS nvd_net nvd_io)
target_compile_definitions(test_net_ops PRIVATE NVD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
nvd_add_test(test_net_weights SOURCES test_weights.cpp LIBS nvd_net)
nvd_add_test(test_net_inference SOURCES test_inference.cpp LIBS nvd_net)
nvd_add_test(test_net_fuzz_regressions SOURCES test_fuzz_regressions.cpp LIBS nvd_net)
