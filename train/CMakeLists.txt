# Training NVD-Net: the patch files (nvd_train_data: core + net only, so the trainer needs
# nothing else), the per-part patch builder behind `nvd dataset` (nvd_train_dataset: synth,
# cad, grid), and the libtorch trainer `nvd-train`, built only when libtorch is found.
add_library(nvd_train_data STATIC
  patch_file.cpp
)
target_link_libraries(nvd_train_data PUBLIC nvd_options nvd_core nvd_net)

# ---- patch builder (nvd_train_dataset) ----
if(TARGET nvd_synth AND TARGET nvd_cad AND TARGET nvd_grid)
  add_library(nvd_train_dataset STATIC
    build_patches.cpp
  )
  target_link_libraries(nvd_train_dataset PUBLIC nvd_options nvd_train_data nvd_core
    PRIVATE nvd_synth nvd_cad nvd_grid)
endif()

# ---- libtorch trainer (nvd_train_torch, nvd-train) ----
