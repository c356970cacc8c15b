nvd_add_test(test_train_patch_file SOURCES test_patch_file.cpp LIBS nvd_train_data)

# ---- patch builder tests ----
if(TARGET nvd_train_dataset)
  nvd_add_test(test_train_build_patches SOURCES test_build_patches.cpp
               LIBS nvd_train_dataset nvd_synth nvd_cad nvd_grid)
  # The CPU training features against the GPU UDF inference uses (lavapipe, R = 128).
  nvd_add_test(test_train_patch_udf_gpu GPU SOURCES test_patch_udf_gpu.cpp
               LIBS nvd_train_dataset nvd_synth nvd_cad nvd_grid)
endif()

# ---- trainer tests (only when libtorch was found) ----
