nvd_add_test(test_eval_metrics SOURCES test_metrics.cpp LIBS nvd_eval)
nvd_add_test(test_eval_matching SOURCES test_matching.cpp LIBS nvd_eval)
nvd_add_test(test_eval_layout SOURCES test_layout.cpp LIBS nvd_eval)
nvd_add_test(test_eval_files SOURCES test_files.cpp LIBS nvd_eval nvd_io)
