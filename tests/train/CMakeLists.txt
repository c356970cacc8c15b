nvd_add_test(test_train_patch_file SOURCES test_patch_file.cpp LIBS nvd_train_data)
if(TARGET nvd_train_pack)
  nvd_add_test(test_train_patch_pack SOURCES test_patch_pack.cpp LIBS nvd_train_pack)
endif()

# ---- patch builder tests ----
if(TARGET nvd_train_dataset)
  nvd_add_test(test_train_build_patches SOURCES test_build_patches.cpp
               LIBS nvd_train_dataset nvd_synth nvd_cad nvd_grid)
  # The CPU training features against the GPU UDF inference uses (lavapipe, R = 128).
  nvd_add_test(test_train_patch_udf_gpu GPU SOURCES test_patch_udf_gpu.cpp
               LIBS nvd_train_dataset nvd_synth nvd_cad nvd_grid)
endif()

# ---- trainer tests (only when libtorch was found) ----
if(TARGET nvd_train_torch)
  nvd_add_test(test_train_torch
    SOURCES test_augmentation.cpp test_focal_loss.cpp test_fit.cpp
    LIBS nvd_train_torch nvd_io)
  # nvd-train as a user runs it: usage errors, missing data, a tiny fit stopped by SIGINT and
  # resumed, export and evaluate.
  add_test(NAME cli_train COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/train_cli_test.sh $<TARGET_FILE:nvd-train>
                                  ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_train PROPERTIES TIMEOUT 300)
  # train/gpu/ end to end on the CPU: configure the trainer-only project, pack, unpack, train,
  # export, evaluate, time and resume (about a minute on two cores).
  if(TARGET nvd-pack AND TARGET nvd-unpack AND TARGET nvd-parity)
    add_test(NAME train_gpu_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gpu_run_test.sh ${CMAKE_BINARY_DIR}
                                        ${CMAKE_SOURCE_DIR})
    set_tests_properties(train_gpu_run PROPERTIES TIMEOUT 240)
  endif()
elseif(NVD_WITH_TORCH)
  # The trainer was asked for and libtorch is missing: its 18 tests and cli_train would vanish
  # from the count without a word, so one failing test says why instead.
  add_test(NAME train_tests_not_built
           COMMAND sh -c "echo 'FAILED: libtorch not found, the trainer tests were not built (scripts/setup.sh base installs libtorch-dev; -DNVD_WITH_TORCH=OFF leaves them out on purpose)'; exit 1")
endif()
