#include "net/inference.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.h"
#include "net/cpu_ops.h"

namespace nvd::net {

namespace {

constexpr int kStride = 16;
constexpr int kCentreBegin = 8, kCentreEnd = 24;  // the central 16^3 of a patch

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

struct PatchOrigin {
  int i, j, k;  // global node of the patch's local voxel (0,0,0)
};

size_t local(int d, int h, int w) { return (size_t(d) * kPatchSize + h) * kPatchSize + w; }

// Mirror one spatial axis (0 = D/x, 1 = H/y, 2 = W/z) of every channel, in place.
void flipAxis(float* volume, int channels, int axis) {
  for (int c = 0; c < channels; ++c) {
    float* v = volume + size_t(c) * kPatchVoxels;
    for (int d = 0; d < kPatchSize; ++d)
      for (int h = 0; h < kPatchSize; ++h)
        for (int w = 0; w < kPatchSize; ++w) {
          int fd = d, fh = h, fw = w;
          if (axis == 0) fd = kPatchSize - 1 - d;
          if (axis == 1) fh = kPatchSize - 1 - h;
          if (axis == 2) fw = kPatchSize - 1 - w;
          const size_t a = local(d, h, w), b = local(fd, fh, fw);
          if (a < b) std::swap(v[a], v[b]);
        }
  }
}

bool centreTouchesBand(const UdfGrid& udf, const PatchOrigin& p, float band) {
  for (int d = kCentreBegin; d < kCentreEnd; ++d)
    for (int h = kCentreBegin; h < kCentreEnd; ++h)
      for (int w = kCentreBegin; w < kCentreEnd; ++w)
        if (udf.at(p.i + d, p.j + h, p.k + w, 0) <= band) return true;
  return false;
}

void validate(const UdfGrid& udf, const UNetBackend& backend, const InferenceOptions& options) {
  const UNetArchitecture& arch = backend.architecture();
  const int r = udf.resolution;
  if (!patchesTileResolution(r))
    throw Error("boundary inference: grid resolution " + std::to_string(r) + " must be a multiple of 16 and >= 32");
  if (udf.data.size() != udf.nodeCount() * size_t(udf.channels))
    throw Error("boundary inference: UDF grid holds " + std::to_string(udf.data.size()) + " values, expected " +
                std::to_string(udf.nodeCount() * size_t(udf.channels)));
  if (udf.channels != arch.input_channels)
    throw Error("boundary inference: UDF grid has " + std::to_string(udf.channels) + " channels, network (" +
                backend.name() + ") expects " + std::to_string(arch.input_channels));
  if (options.flip_tta && udf.channels < 4)
    throw Error("boundary inference: flip TTA needs channels d, gx, gy, gz; the grid has " +
                std::to_string(udf.channels));
  if (arch.output_channels != 1)
    throw Error("boundary inference: network (" + backend.name() + ") has " + std::to_string(arch.output_channels) +
                " output channels, the boundary mask needs 1");
  if (options.batch_size < 1)
    throw Error("boundary inference: batch size " + std::to_string(options.batch_size) + " must be >= 1");
  if (!(options.threshold >= 0.f && options.threshold <= 1.f))
    throw Error("boundary inference: threshold must be in [0, 1]");
}

}  // namespace

int patchesPerAxis(int resolution) { return (resolution - kPatchSize) / kStride + 1; }

bool patchesTileResolution(int resolution) { return resolution >= kPatchSize && resolution % kStride == 0; }

InferenceResult predictBoundary(const UdfGrid& udf, UNetBackend& backend, const InferenceOptions& options) {
  const auto start = Clock::now();
  validate(udf, backend, options);
  const int r = udf.resolution, channels = udf.channels;
  const int per_axis = patchesPerAxis(r);

  InferenceResult result;
  InferenceStats& stats = result.stats;
  result.mask = BoundaryMask(r, 1, 1);  // the shell stays 1, like the reference's padding
  if (options.keep_probabilities) result.probability = Grid3<float>(r, 1, 1.f);

  std::vector<PatchOrigin> to_run;
  for (int a = 0; a < per_axis; ++a)
    for (int b = 0; b < per_axis; ++b)
      for (int c = 0; c < per_axis; ++c) {
        const PatchOrigin p{a * kStride, b * kStride, c * kStride};
        ++stats.patches_total;
        if (options.band < 0.f || centreTouchesBand(udf, p, options.band)) {
          to_run.push_back(p);
          continue;
        }
        ++stats.patches_skipped;
        for (int d = kCentreBegin; d < kCentreEnd; ++d)
          for (int h = kCentreBegin; h < kCentreEnd; ++h)
            for (int w = kCentreBegin; w < kCentreEnd; ++w) {
              result.mask.at(p.i + d, p.j + h, p.k + w) = 0;
              if (options.keep_probabilities) result.probability.at(p.i + d, p.j + h, p.k + w) = 0.f;
            }
      }

  int batch = options.batch_size;
  if (backend.maxBatch() > 0) batch = std::min(batch, backend.maxBatch());
  const int passes = options.flip_tta ? 4 : 1;
  const size_t in_floats = size_t(channels) * kPatchVoxels;
  std::vector<float> inputs, pass_inputs, logits, probability_sum;

  for (size_t first = 0; first < to_run.size(); first += size_t(batch)) {
    const int count = int(std::min(to_run.size() - first, size_t(batch)));
    inputs.assign(size_t(count) * in_floats, 0.f);
    for (int n = 0; n < count; ++n) {
      const PatchOrigin& p = to_run[first + size_t(n)];
      float* patch = inputs.data() + size_t(n) * in_floats;
      for (int d = 0; d < kPatchSize; ++d)
        for (int h = 0; h < kPatchSize; ++h)
          for (int w = 0; w < kPatchSize; ++w)
            for (int ch = 0; ch < channels; ++ch)
              patch[size_t(ch) * kPatchVoxels + local(d, h, w)] = udf.at(p.i + d, p.j + h, p.k + w, ch);
    }

    probability_sum.assign(size_t(count) * kPatchVoxels, 0.f);
    logits.resize(size_t(count) * kPatchVoxels);
    for (int pass = 0; pass < passes; ++pass) {
      // Pass 0 is the identity; pass a+1 mirrors axis a and negates g_a (channel a+1), so the
      // input is again a valid UDF of the mirrored shape.
      const int axis = pass - 1;
      pass_inputs = inputs;
      if (axis >= 0)
        for (int n = 0; n < count; ++n) {
          float* patch = pass_inputs.data() + size_t(n) * in_floats;
          flipAxis(patch, channels, axis);
          float* g = patch + size_t(axis + 1) * kPatchVoxels;
          for (int v = 0; v < kPatchVoxels; ++v) g[v] = -g[v];
        }
      const auto network_start = Clock::now();
      backend.forward(pass_inputs.data(), count, logits.data());
      stats.seconds_network += secondsSince(network_start);
      stats.network_patch_evaluations += count;
      for (int n = 0; n < count; ++n) {
        float* out = logits.data() + size_t(n) * kPatchVoxels;
        if (axis >= 0) flipAxis(out, 1, axis);
        float* sum = probability_sum.data() + size_t(n) * kPatchVoxels;
        for (int v = 0; v < kPatchVoxels; ++v) {
          if (!std::isfinite(out[v]))
            throw Error("boundary inference: network (" + backend.name() + ") produced a non-finite logit");
          sum[v] += sigmoid(out[v]);
        }
      }
    }

    for (int n = 0; n < count; ++n) {
      const PatchOrigin& p = to_run[first + size_t(n)];
      const float* sum = probability_sum.data() + size_t(n) * kPatchVoxels;
      for (int d = kCentreBegin; d < kCentreEnd; ++d)
        for (int h = kCentreBegin; h < kCentreEnd; ++h)
          for (int w = kCentreBegin; w < kCentreEnd; ++w) {
            const float probability = sum[local(d, h, w)] / float(passes);
            result.mask.at(p.i + d, p.j + h, p.k + w) = probability > options.threshold ? 1 : 0;
            if (options.keep_probabilities) result.probability.at(p.i + d, p.j + h, p.k + w) = probability;
          }
    }
  }
  stats.patches_run = int64_t(to_run.size());
  for (uint8_t v : result.mask.data) stats.boundary_voxels += v;
  stats.seconds_total = secondsSince(start);
  return result;
}

}  // namespace nvd::net
