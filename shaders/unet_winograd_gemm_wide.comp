#version 450
#extension GL_EXT_control_flow_attributes : require
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// The gemm stage of the Winograd conv storing vec4 as 64-bit pairs (unet_vec4_store.glsl).
#define NVD_WIDE_STORES 1
#include "unet_vec4_store.glsl"
#include "unet_winograd_gemm.glsl"
