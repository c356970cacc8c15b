#version 450
#extension GL_EXT_control_flow_attributes : require
#extension GL_GOOGLE_include_directive : require
// The input stage of the Winograd conv (unet_vec4_store.glsl).
#define NVD_WIDE_STORES 0
#include "unet_vec4_store.glsl"
#include "unet_winograd_input.glsl"
