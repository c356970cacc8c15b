#include "train/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "train/focal_loss.h"

namespace nvd::train {

double BoundaryCounts::precision() const {
  const int64_t flagged = true_positives + false_positives;
  return flagged ? double(true_positives) / double(flagged) : 0.0;
}

double BoundaryCounts::recall() const {
  const int64_t boundary = true_positives + false_negatives;
  return boundary ? double(true_positives) / double(boundary) : 0.0;
}

double BoundaryCounts::f1() const {
  const int64_t denominator = 2 * true_positives + false_positives + false_negatives;
  return denominator ? 2.0 * double(true_positives) / double(denominator) : 0.0;
}

double ValidationReport::allBoundaryF1() const {
  BoundaryCounts all;
  all.true_positives = band_boundary;
  all.false_positives = band_voxels - band_boundary;
  return all.f1();
}

namespace {

void count(BoundaryCounts& counts, bool flagged, bool boundary) {
  counts.true_positives += flagged && boundary;
  counts.false_positives += flagged && !boundary;
  counts.false_negatives += !flagged && boundary;
}

}  // namespace

ValidationReport validate(UNet3D& model, const PatchFolder& folder, int batch, float distance_scale) {
  if (batch < 1) throw Error("validation batch must be at least 1");
  if (!(distance_scale > 0.f) || !std::isfinite(distance_scale))
    throw Error("validation distance scale must be a positive number");
  // The model's device: the batch goes there, the probabilities come back to be counted.
  const torch::Device device = model->parameters().front().device();
  const bool was_training = model->is_training();
  model->eval();
  torch::NoGradGuard no_grad;
  const std::vector<PatchRef> refs = folder.allPatches();
  ValidationReport report;
  report.patches = int64_t(refs.size());
  const int64_t s = kPatchEdge;
  double loss_sum = 0.0;
  for (size_t first = 0; first < refs.size(); first += size_t(batch)) {
    const int64_t count_in_batch = int64_t(std::min(refs.size() - first, size_t(batch)));
    torch::Tensor features = torch::empty({count_in_batch, kFeatureChannels, s, s, s}, torch::kFloat32);
    torch::Tensor targets = torch::empty({count_in_batch, 1, s, s, s}, torch::kFloat32);
    torch::Tensor band = torch::empty({count_in_batch, 1, s, s, s}, torch::kFloat32);
    for (int64_t n = 0; n < count_in_batch; ++n) {
      const PatchRef ref = refs[first + size_t(n)];
      const StoredPatch& patch = folder.patch(ref);
      float* f = features.data_ptr<float>() + n * kFeatureChannels * kPatchVoxelCount;
      folder.decodeFeatures(ref, f);
      std::copy(patch.boundary.begin(), patch.boundary.end(), targets.data_ptr<float>() + n * kPatchVoxelCount);
      bandMask(f, patch.band, band.data_ptr<float>() + n * kPatchVoxelCount);
      for (int v = 0; v < kPatchVoxelCount; ++v) f[v] *= distance_scale;  // channel 0 is d
    }
    const torch::Tensor logits = model->forward(features.to(device));
    loss_sum += (focalLossPerVoxel(logits, targets.to(device)) * band.to(device)).sum().item<double>();
    const torch::Tensor probabilities = torch::sigmoid(logits).to(torch::kCPU).contiguous();
    const float* p = probabilities.data_ptr<float>();
    const float* in_band = band.data_ptr<float>();
    for (int64_t n = 0; n < count_in_batch; ++n) {
      const StoredPatch& patch = folder.patch(refs[first + size_t(n)]);
      for (int v = 0; v < kPatchVoxelCount; ++v) {
        const int64_t at = n * kPatchVoxelCount + v;
        if (in_band[at] == 0.f) continue;
        const bool boundary = patch.boundary[size_t(v)] != 0;
        ++report.band_voxels;
        report.band_boundary += boundary;
        count(report.network, p[at] > kBoundaryThreshold, boundary);
        count(report.analytic, patch.analytic[size_t(v)] != 0, boundary);
      }
    }
  }
  report.loss = report.band_voxels ? loss_sum / double(report.band_voxels) : 0.0;
  model->train(was_training);
  return report;
}

std::string describeValidation(const ValidationReport& r) {
  char line[512];
  std::snprintf(line, sizeof line,
                "val loss %.5f | net P %.4f R %.4f F1 %.4f | analytic P %.4f R %.4f F1 %.4f | all-boundary F1 %.4f | "
                "%lld band voxels in %lld patches",
                r.loss, r.network.precision(), r.network.recall(), r.network.f1(), r.analytic.precision(),
                r.analytic.recall(), r.analytic.f1(), r.allBoundaryF1(), (long long)r.band_voxels,
                (long long)r.patches);
  return line;
}

std::string validationCsvHeader() {
  return "step,patches,band_voxels,band_boundary,loss,precision,recall,f1,analytic_precision,analytic_recall,"
         "analytic_f1,all_boundary_f1";
}

std::string validationCsvRow(int64_t step, const ValidationReport& r) {
  char line[512];
  std::snprintf(line, sizeof line, "%lld,%lld,%lld,%lld,%.7g,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", (long long)step,
                (long long)r.patches, (long long)r.band_voxels, (long long)r.band_boundary, r.loss,
                r.network.precision(), r.network.recall(), r.network.f1(), r.analytic.precision(), r.analytic.recall(),
                r.analytic.f1(), r.allBoundaryF1());
  return line;
}

}  // namespace nvd::train
