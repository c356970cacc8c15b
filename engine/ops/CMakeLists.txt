# The U-Net ops (one host file per shader family) and the Vulkan U-Net backend. A library of
# its own so that the engine core does not depend on net/.
add_library(nvd_engine_unet STATIC
  packed_tensor.cpp
  conv3d_op.cpp
  winograd_conv3d_op.cpp
  maxpool_op.cpp
  ../unet_vulkan.cpp
)
target_link_libraries(nvd_engine_unet PUBLIC nvd_engine nvd_net nvd_core nvd_options)
