nvd_add_test(test_io_ply SOURCES test_ply.cpp LIBS nvd_io)
nvd_add_test(test_io_npy SOURCES test_npy.cpp LIBS nvd_io)
nvd_add_test(test_io_formats SOURCES test_formats.cpp LIBS nvd_io)
nvd_add_test(test_io_validate SOURCES test_validate.cpp LIBS nvd_io)
