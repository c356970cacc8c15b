#include "train/patch_pack.h"

#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "grid/point_udf_nodes.h"
#include "net/weights.h"
#include "train/patch_features.h"

namespace nvd::train {

namespace {

constexpr char kMagic[8] = {'N', 'V', 'D', 'P', 'A', 'C', 'K', '1'};
constexpr uint32_t kVersion = 1;
constexpr size_t kHeaderBytes = 16;
constexpr uint32_t kRecordMagic = 0x5244564eu;  // "NVDR"
constexpr size_t kRecordHeaderBytes = 20;
constexpr size_t kPartHeaderBytes = 40;
constexpr size_t kBitBytes = kPatchVoxelCount / 8;

template <class T>
void append(std::vector<uint8_t>& out, T value) {
  const size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));
}

// Reads sequentially from a decoded record; every read is bounds-checked.
class Reader {
 public:
  Reader(const std::vector<uint8_t>& bytes, const std::string& context) : bytes_(bytes), context_(context) {}
  template <class T>
  T next() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  const uint8_t* take(size_t size) {
    if (size > bytes_.size() - at_) throw Error(context_ + ": truncated pack record");
    const uint8_t* data = bytes_.data() + at_;
    at_ += size;
    return data;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  const std::vector<uint8_t>& bytes_;
  const std::string& context_;
  size_t at_ = 0;
};

std::vector<uint8_t> rawRecord(const PackedPart& part) {
  std::vector<uint8_t> raw;
  raw.reserve(kPartHeaderBytes + part.points.size() * 12 + part.origins.size() * (12 + kBitBytes));
  append<uint64_t>(raw, part.seed);
  append<uint32_t>(raw, part.validation ? 1u : 0u);
  append<uint32_t>(raw, uint32_t(part.resolution));
  append<float>(raw, part.noise);
  append<float>(raw, part.band);
  append<uint32_t>(raw, uint32_t(part.points.size()));
  append<uint32_t>(raw, uint32_t(part.origins.size()));
  append<uint64_t>(raw, part.feature_checksum);
  const size_t values = part.points.size() * 3, planes_at = raw.size();
  raw.resize(planes_at + values * 4);
  for (size_t v = 0; v < values; ++v) {
    uint8_t bytes[4];
    std::memcpy(bytes, &part.points[v / 3][int(v % 3)], 4);
    for (size_t b = 0; b < 4; ++b) raw[planes_at + b * values + v] = bytes[b];
  }
  for (size_t p = 0; p < part.origins.size(); ++p) {
    for (int a = 0; a < 3; ++a) append<int32_t>(raw, part.origins[p][size_t(a)]);
    const size_t at = raw.size();
    raw.resize(at + kBitBytes, 0);
    for (size_t v = 0; v < size_t(kPatchVoxelCount); ++v)
      if (part.boundary[p][v]) raw[at + v / 8] |= uint8_t(1u << (v % 8));
  }
  return raw;
}

PackedPart partOfRaw(const std::vector<uint8_t>& raw, const std::string& context) {
  Reader in(raw, context);
  PackedPart part;
  part.seed = in.next<uint64_t>();
  const uint32_t split = in.next<uint32_t>();
  if (split > 1) throw Error(context + ": unknown split " + std::to_string(split));
  part.validation = split == 1;
  part.resolution = int(in.next<uint32_t>());
  part.noise = in.next<float>();
  part.band = in.next<float>();
  const uint32_t points = in.next<uint32_t>(), patches = in.next<uint32_t>();
  part.feature_checksum = in.next<uint64_t>();
  if (part.resolution < kPatchEdge || part.resolution > 1024 || points == 0 || patches == 0 || !(part.band > 0.f))
    throw Error(context + ": implausible part header (seed " + std::to_string(part.seed) + ")");
  const size_t values = size_t(points) * 3;
  const uint8_t* planes = in.take(values * 4);
  part.points.resize(points);
  for (size_t v = 0; v < values; ++v) {
    const uint8_t bytes[4] = {planes[v], planes[values + v], planes[2 * values + v], planes[3 * values + v]};
    std::memcpy(&part.points[v / 3][int(v % 3)], bytes, 4);
  }
  for (uint32_t p = 0; p < patches; ++p) {
    std::array<int32_t, 3> origin{};
    for (int32_t& o : origin) o = in.next<int32_t>();
    const uint8_t* bits = in.take(kBitBytes);
    std::vector<uint8_t> flags(kPatchVoxelCount);
    for (size_t v = 0; v < flags.size(); ++v) flags[v] = (bits[v / 8] >> (v % 8)) & 1u;
    part.origins.push_back(origin);
    part.boundary.push_back(std::move(flags));
  }
  if (!in.done()) throw Error(context + ": pack record has trailing bytes");
  return part;
}

std::vector<uint8_t> readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open pack file");
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void checkHeader(const std::vector<uint8_t>& bytes, const std::string& path) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw Error(path + ": not an nvd training pack (bad magic)");
  uint32_t version;
  std::memcpy(&version, bytes.data() + 8, 4);
  if (version != kVersion) throw Error(path + ": unsupported pack version " + std::to_string(version));
}

struct RecordScan {
  std::vector<std::vector<uint8_t>> records;
  size_t complete_bytes = kHeaderBytes;  // header and complete records
  std::string problem;                   // why the scan stopped before the end; empty: it did not
};

RecordScan scanRecords(const std::vector<uint8_t>& bytes) {
  RecordScan scan;
  size_t at = kHeaderBytes;
  while (at < bytes.size()) {
    if (bytes.size() - at < kRecordHeaderBytes) {
      scan.problem = "torn record header at byte " + std::to_string(at);
      break;
    }
    uint32_t magic, size;
    uint64_t checksum;
    std::memcpy(&magic, bytes.data() + at, 4);
    std::memcpy(&size, bytes.data() + at + 4, 4);
    std::memcpy(&checksum, bytes.data() + at + 12, 8);
    if (magic != kRecordMagic || size > bytes.size() - at - kRecordHeaderBytes) {
      scan.problem = "torn or corrupt record at byte " + std::to_string(at);
      break;
    }
    const uint8_t* data = bytes.data() + at + kRecordHeaderBytes;
    if (net::fnv1a64(data, size) != checksum) {
      scan.problem = "checksum mismatch in the record at byte " + std::to_string(at);
      break;
    }
    scan.records.emplace_back(bytes.data() + at, data + size);
    at += kRecordHeaderBytes + size;
    scan.complete_bytes = at;
  }
  return scan;
}

}  // namespace

uint64_t featureChecksum(const PatchFile& file) {
  std::vector<uint16_t> half;
  half.reserve(file.patches.size() * size_t(kFeatureChannels) * kPatchVoxelCount);
  for (const TrainingPatch& patch : file.patches)
    for (float f : patch.features) half.push_back(floatToHalf(f));
  return net::fnv1a64(half.data(), half.size() * sizeof(uint16_t));
}

PackedPart packedPartOf(const PatchFile& file, const std::vector<Vec3f>& points, bool validation) {
  PackedPart part;
  part.seed = file.seed;
  part.validation = validation;
  part.resolution = file.resolution;
  part.noise = file.noise;
  part.band = file.band;
  part.points = points;
  for (const TrainingPatch& patch : file.patches) {
    part.origins.push_back(patch.origin);
    part.boundary.push_back(patch.boundary);
  }
  part.feature_checksum = featureChecksum(file);
  return part;
}

PatchFile unpackPart(const PackedPart& part) {
  if (part.boundary.size() != part.origins.size())
    throw Error("packed part " + std::to_string(part.seed) + ": origins and flags disagree");
  PointCloud cloud;
  cloud.points = part.points;
  const grid::PointUdfNodes udf(cloud, part.resolution, trainingUdfOptions());
  PatchFile file;
  file.resolution = part.resolution;
  file.seed = part.seed;
  file.noise = part.noise;
  file.band = part.band;
  for (size_t p = 0; p < part.origins.size(); ++p) {
    const std::array<int, 3> origin{part.origins[p][0], part.origins[p][1], part.origins[p][2]};
    file.patches.push_back(assembleTrainingPatch(origin, udf.box(patchBox(origin)), part.boundary[p], part.band));
  }
  return file;
}

std::vector<uint8_t> PackWriter::encode(const PackedPart& part) {
  const std::vector<uint8_t> raw = rawRecord(part);
  uLongf size = compressBound(uLong(raw.size()));
  std::vector<uint8_t> record(kRecordHeaderBytes + size);
  if (compress2(record.data() + kRecordHeaderBytes, &size, raw.data(), uLong(raw.size()), 9) != Z_OK)
    throw Error("pack record of seed " + std::to_string(part.seed) + ": zlib failed");
  record.resize(kRecordHeaderBytes + size);
  const uint32_t magic = kRecordMagic, compressed = uint32_t(size), raw_size = uint32_t(raw.size());
  const uint64_t checksum = net::fnv1a64(record.data() + kRecordHeaderBytes, size);
  std::memcpy(record.data(), &magic, 4);
  std::memcpy(record.data() + 4, &compressed, 4);
  std::memcpy(record.data() + 8, &raw_size, 4);
  std::memcpy(record.data() + 12, &checksum, 8);
  return record;
}

PackWriter::PackWriter(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(path_, error)) {
    std::ofstream out(path_, std::ios::binary);
    std::vector<uint8_t> header(kHeaderBytes, 0);
    std::memcpy(header.data(), kMagic, 8);
    std::memcpy(header.data() + 8, &kVersion, 4);
    out.write(reinterpret_cast<const char*>(header.data()), std::streamsize(header.size()));
    if (!out) throw Error(path_ + ": cannot create pack file");
    bytes_ = kHeaderBytes;
    return;
  }
  const std::vector<uint8_t> bytes = readWholeFile(path_);
  checkHeader(bytes, path_);
  const RecordScan scan = scanRecords(bytes);
  for (const std::vector<uint8_t>& record : scan.records) {
    const PackedPart part = decodePackRecord(record, path_);
    (part.validation ? val_seeds_ : train_seeds_).push_back(part.seed);
  }
  if (scan.complete_bytes != bytes.size()) {
    fs::resize_file(path_, scan.complete_bytes, error);  // the torn tail of a stopped writer
    if (error) throw Error(path_ + ": cannot cut its torn tail (" + error.message() + ")");
  }
  bytes_ = scan.complete_bytes;
}

void PackWriter::append(const std::vector<uint8_t>& record, const PackedPart& part) {
  std::ofstream out(path_, std::ios::binary | std::ios::app);
  out.write(reinterpret_cast<const char*>(record.data()), std::streamsize(record.size()));
  out.flush();
  if (!out) throw Error(path_ + ": write failed (disk full?)");
  bytes_ += record.size();
  (part.validation ? val_seeds_ : train_seeds_).push_back(part.seed);
}

std::vector<std::vector<uint8_t>> readPackRecords(const std::string& path) {
  const std::vector<uint8_t> bytes = readWholeFile(path);
  checkHeader(bytes, path);
  RecordScan scan = scanRecords(bytes);
  if (!scan.problem.empty()) throw Error(path + ": " + scan.problem);
  return std::move(scan.records);
}

PackedPart decodePackRecord(const std::vector<uint8_t>& record, const std::string& context) {
  if (record.size() < kRecordHeaderBytes) throw Error(context + ": truncated pack record");
  uint32_t compressed, raw_size;
  std::memcpy(&compressed, record.data() + 4, 4);
  std::memcpy(&raw_size, record.data() + 8, 4);
  if (compressed != record.size() - kRecordHeaderBytes) throw Error(context + ": pack record size mismatch");
  std::vector<uint8_t> raw(raw_size);
  uLongf size = raw_size;
  if (uncompress(raw.data(), &size, record.data() + kRecordHeaderBytes, compressed) != Z_OK || size != raw_size)
    throw Error(context + ": pack record does not decompress");
  return partOfRaw(raw, context);
}

}  // namespace nvd::train
