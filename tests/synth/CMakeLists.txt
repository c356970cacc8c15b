nvd_add_test(test_synth_basics SOURCES basics_test.cpp LIBS nvd_synth)
nvd_add_test(test_synth_features SOURCES features_test.cpp LIBS nvd_synth)
nvd_add_test(test_synth_corpus SOURCES corpus_test.cpp LIBS nvd_synth)
