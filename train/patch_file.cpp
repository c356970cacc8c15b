#include "train/patch_file.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "net/weights.h"

namespace nvd::train {

namespace {

constexpr char kMagic[8] = {'N', 'V', 'D', 'P', 'A', 'T', 'C', 'H'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderBytes = 64;
constexpr size_t kBitBytes = kPatchVoxelCount / 8;
constexpr size_t kPatchBytes = 12 + size_t(kFeatureChannels) * kPatchVoxelCount * 2 + 2 * kBitBytes;

template <class T>
void put(std::vector<uint8_t>& out, size_t at, T value) {
  std::memcpy(out.data() + at, &value, sizeof(T));
}
template <class T>
T get(const std::vector<uint8_t>& in, size_t at) {
  T value;
  std::memcpy(&value, in.data() + at, sizeof(T));
  return value;
}

void packBits(const std::vector<uint8_t>& flags, uint8_t* out) {
  std::memset(out, 0, kBitBytes);
  for (size_t v = 0; v < flags.size(); ++v)
    if (flags[v]) out[v / 8] |= uint8_t(1u << (v % 8));
}
std::vector<uint8_t> unpackBits(const uint8_t* in) {
  std::vector<uint8_t> flags(kPatchVoxelCount);
  for (size_t v = 0; v < flags.size(); ++v) flags[v] = (in[v / 8] >> (v % 8)) & 1u;
  return flags;
}

}  // namespace

uint16_t floatToHalf(float value) {
  uint32_t x;
  std::memcpy(&x, &value, 4);
  const uint16_t sign = uint16_t((x >> 16) & 0x8000u);
  const uint32_t magnitude = x & 0x7fffffffu;
  if (magnitude >= 0x7f800000u) return uint16_t(sign | 0x7c00u | (magnitude > 0x7f800000u ? 0x200u : 0u));
  if (magnitude >= 0x477ff000u) return uint16_t(sign | 0x7c00u);  // rounds past 65504
  if (magnitude < 0x38800000u) {  // below the smallest normal half: subnormal or zero
    if (magnitude < 0x33000000u) return sign;
    const uint32_t mantissa = (magnitude & 0x7fffffu) | 0x800000u;
    const int shift = 126 - int(magnitude >> 23);  // 14..24
    uint32_t half = mantissa >> shift;
    const uint32_t rest = mantissa & ((1u << shift) - 1u), halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (half & 1u))) ++half;
    return uint16_t(sign | half);
  }
  uint32_t half = ((magnitude >> 23) - 112u) << 10 | ((magnitude >> 13) & 0x3ffu);
  const uint32_t rest = magnitude & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;  // may carry into the exponent: correct
  return uint16_t(sign | half);
}

float halfToFloat(uint16_t half) {
  const uint32_t sign = uint32_t(half & 0x8000u) << 16;
  const uint32_t exponent = (half >> 10) & 0x1fu, mantissa = half & 0x3ffu;
  uint32_t x;
  if (exponent == 0x1fu) {
    x = sign | 0x7f800000u | (mantissa << 13);
  } else if (exponent != 0) {
    x = sign | ((exponent + 112u) << 23) | (mantissa << 13);
  } else if (mantissa == 0) {
    x = sign;
  } else {  // subnormal half: normalise
    int e = -1;
    uint32_t m = mantissa;
    do {
      ++e;
      m <<= 1;
    } while (!(m & 0x400u));
    x = sign | (uint32_t(112 - e) << 23) | ((m & 0x3ffu) << 13);
  }
  float value;
  std::memcpy(&value, &x, 4);
  return value;
}

void writePatchFile(const std::string& path, const PatchFile& file) {
  std::vector<uint8_t> bytes(kHeaderBytes + file.patches.size() * kPatchBytes, 0);
  std::memcpy(bytes.data(), kMagic, 8);
  put<uint32_t>(bytes, 8, kVersion);
  put<uint32_t>(bytes, 12, uint32_t(kPatchEdge));
  put<uint32_t>(bytes, 16, uint32_t(file.patches.size()));
  put<uint32_t>(bytes, 20, uint32_t(file.resolution));
  put<uint64_t>(bytes, 24, file.seed);
  put<float>(bytes, 32, file.noise);
  put<float>(bytes, 36, file.band);
  size_t at = kHeaderBytes;
  for (const TrainingPatch& p : file.patches) {
    if (p.features.size() != size_t(kFeatureChannels) * kPatchVoxelCount || p.boundary.size() != kPatchVoxelCount ||
        p.analytic.size() != kPatchVoxelCount)
      throw Error(path + ": a training patch has the wrong number of values");
    for (int a = 0; a < 3; ++a) put<int32_t>(bytes, at + 4 * a, p.origin[size_t(a)]);
    at += 12;
    for (float f : p.features) {
      put<uint16_t>(bytes, at, floatToHalf(f));
      at += 2;
    }
    packBits(p.boundary, bytes.data() + at);
    packBits(p.analytic, bytes.data() + at + kBitBytes);
    at += 2 * kBitBytes;
  }
  put<uint64_t>(bytes, 40, net::fnv1a64(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes));
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) throw Error(path + ": write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw Error(path + ": cannot rename the finished file into place: " + ec.message());
}

PatchFile readPatchFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open training patch file");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes)
    throw Error(path + ": truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the 64-byte header");
  if (std::memcmp(bytes.data(), kMagic, 8) != 0) throw Error(path + ": bad magic, not an nvd training patch file");
  if (get<uint32_t>(bytes, 8) != kVersion)
    throw Error(path + ": unsupported patch format version " + std::to_string(get<uint32_t>(bytes, 8)));
  if (get<uint32_t>(bytes, 12) != uint32_t(kPatchEdge))
    throw Error(path + ": patch edge " + std::to_string(get<uint32_t>(bytes, 12)) + ", this build reads 32");
  const uint32_t count = get<uint32_t>(bytes, 16);
  const size_t expected = kHeaderBytes + size_t(count) * kPatchBytes;
  if (bytes.size() != expected)
    throw Error(path + ": size mismatch: " + std::to_string(bytes.size()) + " bytes, " + std::to_string(count) +
                " patches need " + std::to_string(expected));
  if (net::fnv1a64(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes) != get<uint64_t>(bytes, 40))
    throw Error(path + ": checksum mismatch (corrupt or partly written file)");
  PatchFile file;
  file.resolution = int(get<uint32_t>(bytes, 20));
  file.seed = get<uint64_t>(bytes, 24);
  file.noise = get<float>(bytes, 32);
  file.band = get<float>(bytes, 36);
  if (file.resolution < kPatchEdge || file.resolution > 1024)
    throw Error(path + ": grid resolution " + std::to_string(file.resolution) + " is outside 32..1024");
  size_t at = kHeaderBytes;
  file.patches.resize(count);
  for (TrainingPatch& p : file.patches) {
    for (int a = 0; a < 3; ++a) {
      p.origin[size_t(a)] = get<int32_t>(bytes, at + 4 * a);
      if (p.origin[size_t(a)] < 0 || p.origin[size_t(a)] + kPatchEdge > file.resolution)
        throw Error(path + ": a patch origin lies outside the R^3 grid");
    }
    at += 12;
    p.features.resize(size_t(kFeatureChannels) * kPatchVoxelCount);
    for (float& f : p.features) {
      f = halfToFloat(get<uint16_t>(bytes, at));
      at += 2;
      if (!std::isfinite(f)) throw Error(path + ": non-finite feature value");
    }
    p.boundary = unpackBits(bytes.data() + at);
    p.analytic = unpackBits(bytes.data() + at + kBitBytes);
    at += 2 * kBitBytes;
  }
  return file;
}

}  // namespace nvd::train
