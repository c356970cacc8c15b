#include "train/epoch_sampler.h"

#include <map>
#include <sstream>

#include "core/error.h"

namespace nvd::train {

namespace {
constexpr const char* kSamplerMagic = "nvd-epoch-sampler-1";
}

EpochSampler::EpochSampler(uint64_t seed) : rng_(seed) {}

uint64_t EpochSampler::below(uint64_t bound) {
  // Multiply-shift: our own mapping, so the draws do not depend on the standard library's
  // distributions (which differ between implementations); the bias is below 2^-40 here.
  return uint64_t((unsigned __int128)rng_() * bound >> 64);
}

void EpochSampler::startEpoch(PatchFolder& folder) {
  folder.rescan();
  const std::vector<PatchRef> all = folder.allPatches();
  if (all.empty()) throw Error("patch folder " + folder.folder() + " holds no training patch (*.nvdp)");
  file_names_.clear();
  folder_index_.clear();
  order_.clear();
  std::map<int, int> name_slot;
  for (const PatchRef& ref : all) {
    auto [slot, added] = name_slot.emplace(ref.file, int(file_names_.size()));
    if (added) {
      file_names_.push_back(folder.fileName(ref.file));
      folder_index_.push_back(ref.file);
    }
    order_.emplace_back(slot->second, ref.patch);
  }
  for (size_t i = order_.size() - 1; i > 0; --i) std::swap(order_[i], order_[size_t(below(i + 1))]);  // Fisher-Yates
  cursor_ = 0;
  ++epoch_;
}

Sample EpochSampler::next(PatchFolder& folder) {
  if (cursor_ >= order_.size()) startEpoch(folder);
  if (folder_index_.size() != file_names_.size()) {  // restored from text: find the files
    folder_index_.clear();
    for (const std::string& name : file_names_) {
      int index = folder.fileIndex(name);
      if (index < 0) folder.rescan(), index = folder.fileIndex(name);
      if (index < 0)
        throw Error("patch folder " + folder.folder() + " no longer has " + name + ", which the resumed epoch uses");
      folder_index_.push_back(index);
    }
  }
  const auto [name_slot, patch] = order_[cursor_++];
  const int file = folder_index_[size_t(name_slot)];
  if (patch >= folder.patchCount(file))
    throw Error("patch folder " + folder.folder() + ": " + file_names_[size_t(name_slot)] +
                " has fewer patches than the resumed epoch uses");
  Sample sample;
  sample.patch = {file, patch};
  sample.symmetry = int(below(CubeSymmetry::kCount));
  return sample;
}

std::string EpochSampler::serialize() const {
  std::ostringstream out;
  out << kSamplerMagic << '\n' << epoch_ << ' ' << cursor_ << '\n' << rng_ << '\n' << file_names_.size() << '\n';
  for (const std::string& name : file_names_) out << name << '\n';
  out << order_.size() << '\n';
  for (const auto& [file, patch] : order_) out << file << ' ' << patch << '\n';
  return out.str();
}

EpochSampler EpochSampler::deserialize(const std::string& text, const std::string& context) {
  std::istringstream in(text);
  auto fail = [&](const std::string& what) -> EpochSampler {
    throw Error(context + ": corrupt data-order state (" + what + ")");
  };
  std::string magic;
  std::getline(in, magic);
  if (magic != kSamplerMagic) return fail("unknown version");
  EpochSampler sampler(0);
  size_t files = 0, entries = 0;
  if (!(in >> sampler.epoch_ >> sampler.cursor_ >> sampler.rng_ >> files)) return fail("header");
  in.ignore(1);  // the newline before the names
  sampler.file_names_.resize(files);
  for (std::string& name : sampler.file_names_)
    if (!std::getline(in, name) || name.empty()) return fail("file names");
  if (!(in >> entries)) return fail("order size");
  sampler.order_.resize(entries);
  for (auto& [file, patch] : sampler.order_)
    if (!(in >> file >> patch) || file < 0 || size_t(file) >= files || patch < 0) return fail("order");
  if (sampler.cursor_ > entries) return fail("position");
  return sampler;
}

}  // namespace nvd::train
