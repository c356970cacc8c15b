nvd_add_test(test_train_patch_file SOURCES test_patch_file.cpp LIBS nvd_train_data)

# ---- patch builder tests ----

# ---- trainer tests (only when libtorch was found) ----
