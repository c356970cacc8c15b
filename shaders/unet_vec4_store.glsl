// Vec4Store: the element type of a write-only vec4 storage buffer, and toStored() to fill it.
// With NVD_WIDE_STORES 1 (devices with shaderInt64) a vec4 is stored as two 64-bit words,
// the same 16 bytes: llvmpipe writes every component of every lane as its own scalar store
// in a per-lane loop, so this halves them (`nvd-bench unet-conv --in 32 --out 32 --edge 32
// --winograd`: the GEMM stage 40 -> 34 ms, 23 ms of it without stores).
#if NVD_WIDE_STORES
#define Vec4Store u64vec2
Vec4Store toStored(vec4 v) {
  return u64vec2(packUint2x32(floatBitsToUint(v.xy)), packUint2x32(floatBitsToUint(v.zw)));
}
#else
#define Vec4Store vec4
Vec4Store toStored(vec4 v) { return v; }
#endif
