# Training NVD-Net: the patch files (nvd_train_data: core + net only, so the trainer needs
# nothing else), the per-part patch builder behind `nvd dataset` (nvd_train_dataset: synth,
# cad, grid), and the libtorch trainer `nvd-train`, built only when libtorch is found.
add_library(nvd_train_data STATIC
  patch_file.cpp
)
target_link_libraries(nvd_train_data PUBLIC nvd_options nvd_core nvd_net)
# A weight file against its parity folder on net/'s CPU reference (for files trained elsewhere).
if(TARGET nvd_io)
  add_executable(nvd-parity nvd_parity.cpp)
  set_target_properties(nvd-parity PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(nvd-parity PRIVATE nvd_net nvd_io CLI11::CLI11)
endif()

# ---- patch features and training packs (nvd_train_pack, nvd-unpack) ----
# What follows from a part's bare scan alone (features, analytic flags) and the packs that carry
# scans and labels to a machine without OpenCASCADE (train/gpu/ builds the same sources there).
if(TARGET nvd_grid)
  find_package(ZLIB REQUIRED)
  add_library(nvd_train_pack STATIC
    patch_features.cpp
    patch_pack.cpp
  )
  target_link_libraries(nvd_train_pack PUBLIC nvd_options nvd_train_data nvd_core nvd_grid PRIVATE ZLIB::ZLIB)
  add_executable(nvd-unpack nvd_unpack.cpp)
  set_target_properties(nvd-unpack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(nvd-unpack PRIVATE nvd_train_pack CLI11::CLI11)
endif()

# ---- patch builder (nvd_train_dataset, nvd-pack) ----
if(TARGET nvd_synth AND TARGET nvd_cad AND TARGET nvd_grid)
  add_library(nvd_train_dataset STATIC
    build_patches.cpp
  )
  target_link_libraries(nvd_train_dataset PUBLIC nvd_options nvd_train_data nvd_train_pack nvd_core
    PRIVATE nvd_synth nvd_cad nvd_grid)
  add_executable(nvd-pack nvd_pack.cpp)
  set_target_properties(nvd-pack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(nvd-pack PRIVATE nvd_train_dataset nvd_synth CLI11::CLI11)
endif()

# ---- libtorch trainer (nvd_train_torch, nvd-train) ----
# The libtorch U-Net (shared with nvd-bench's torch runner), the fit/export/evaluate logic and
# the nvd-train executable. Only when NVD_WITH_TORCH is on and libtorch is found; without it
# the rest of the project configures and builds as before.
if(NVD_WITH_TORCH)
  get_property(nvd_imported_before_torch DIRECTORY PROPERTY IMPORTED_TARGETS)
  find_package(Torch QUIET)
  if(Torch_FOUND AND TARGET nvd_io)
    # libtorch's imported targets (torch, torch_cpu, c10, ...) are local to this folder; the
    # consumers of nvd_train_torch elsewhere (bench/, tests/train/) must resolve them too.
    get_property(nvd_imported_with_torch DIRECTORY PROPERTY IMPORTED_TARGETS)
    foreach(target IN LISTS nvd_imported_with_torch)
      if(NOT target IN_LIST nvd_imported_before_torch)
        set_target_properties(${target} PROPERTIES IMPORTED_GLOBAL TRUE)
      endif()
    endforeach()
    message(STATUS "nvd-train: libtorch ${Torch_VERSION} found, the trainer is built")
    include(${CMAKE_CURRENT_SOURCE_DIR}/torch_sources.cmake)
    add_library(nvd_train_torch STATIC ${NVD_TRAIN_TORCH_SOURCES})
    # nvd_io for the parity folder's .npy writer only (nvd_io needs nothing beyond core).
    target_link_libraries(nvd_train_torch PUBLIC nvd_options nvd_net nvd_train_data ${TORCH_LIBRARIES}
                                          PRIVATE nvd_io)
    add_executable(nvd-train nvd_train.cpp)
    set_target_properties(nvd-train PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    target_link_libraries(nvd-train PRIVATE nvd_train_torch CLI11::CLI11)
    # Forward-pass timing of a weight file per numeric mode (train/gpu/ runs it on a GPU).
    add_executable(nvd-torch-unet-bench torch_unet_bench.cpp)
    set_target_properties(nvd-torch-unet-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
    target_link_libraries(nvd-torch-unet-bench PRIVATE nvd_train_torch CLI11::CLI11)
  else()
    message(STATUS "nvd-train: libtorch (or io/, for the parity files) not found, the trainer is not built")
  endif()
endif()
