# The libtorch trainer's sources (relative to train/), one list for the two builds that compile
# them: train/CMakeLists.txt (nvd_train_torch) and the standalone train/gpu/CMakeLists.txt.
set(NVD_TRAIN_TORCH_SOURCES
  torch_unet.cpp
  torch_device.cpp
  cube_symmetry.cpp
  patch_store.cpp
  epoch_sampler.cpp
  toy_patches.cpp
  focal_loss.cpp
  validation.cpp
  checkpoint.cpp
  trainer.cpp
)
