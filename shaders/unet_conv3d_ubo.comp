#version 450
#extension GL_GOOGLE_include_directive : require
// Conv3d with the weights in a uniform buffer (see unet_conv3d.glsl).
#define WEIGHTS_IN_UNIFORM_BUFFER 1
#include "unet_conv3d.glsl"
