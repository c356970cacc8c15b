#version 450
#extension GL_GOOGLE_include_directive : require
// Conv3d with the weights in a storage buffer, for layers whose weights exceed 64 KiB per
// output group (see unet_conv3d.glsl).
#include "unet_conv3d.glsl"
