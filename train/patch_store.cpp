#include "train/patch_store.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"

namespace nvd::train {

namespace fs = std::filesystem;

PatchFolder::PatchFolder(std::string folder) : folder_(std::move(folder)) {
  std::error_code error;
  if (!fs::is_directory(folder_, error)) throw Error("patch folder " + folder_ + " does not exist");
}

int PatchFolder::rescan() {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(folder_, error), end; !error && it != end; it.increment(error)) {
    const fs::path& path = it->path();
    if (path.extension() == ".nvdp" && it->is_regular_file(error) && !index_by_name_.count(path.filename().string()))
      names.push_back(path.filename().string());
  }
  if (error) throw Error("patch folder " + folder_ + ": cannot list it (" + error.message() + ")");
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    PatchFile file = readPatchFile((fs::path(folder_) / name).string());
    File stored{name, {}};
    stored.patches.reserve(file.patches.size());
    for (TrainingPatch& p : file.patches) {
      StoredPatch s;
      s.features.resize(p.features.size());
      // The values came from fp16 in the file, so converting back is exact.
      std::transform(p.features.begin(), p.features.end(), s.features.begin(), floatToHalf);
      s.boundary = std::move(p.boundary);
      s.analytic = std::move(p.analytic);
      s.band = file.band;
      stored.patches.push_back(std::move(s));
    }
    index_by_name_[name] = int(files_.size());
    files_.push_back(std::move(stored));
  }
  return int(names.size());
}

int PatchFolder::fileIndex(const std::string& name) const {
  auto found = index_by_name_.find(name);
  return found == index_by_name_.end() ? -1 : found->second;
}

int64_t PatchFolder::totalPatches() const {
  int64_t total = 0;
  for (const File& f : files_) total += int64_t(f.patches.size());
  return total;
}

std::vector<PatchRef> PatchFolder::allPatches() const {
  std::vector<PatchRef> refs;
  for (const auto& [name, file] : index_by_name_)  // std::map: name order
    for (int p = 0; p < patchCount(file); ++p) refs.push_back({file, p});
  return refs;
}

void PatchFolder::decodeFeatures(PatchRef ref, float* out) const {
  const std::vector<uint16_t>& half = patch(ref).features;
  std::transform(half.begin(), half.end(), out, halfToFloat);
}

void bandMask(const float* features, float band, float* mask) {
  for (int v = 0; v < kPatchVoxelCount; ++v) mask[v] = features[v] <= band ? 1.f : 0.f;
}

}  // namespace nvd::train
