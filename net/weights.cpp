#include "net/weights.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/splitmix64.h"

namespace nvd::net {

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the weight file reader assumes a little-endian host"
#endif

namespace {

constexpr char kMagic[8] = {'N', 'V', 'D', 'N', 'E', 'T', 'W', 'T'};
constexpr uint32_t kFormatVersion = 1;
constexpr uint32_t kDtypeFloat32 = 0;
constexpr size_t kHeaderSize = 64;
constexpr size_t kDataAlignment = 64;

void addConv(std::vector<TensorSpec>& specs, const std::string& prefix, int in, int out, int kernel) {
  specs.push_back({prefix + ".weight", {out, in, kernel, kernel, kernel}});
  specs.push_back({prefix + ".bias", {out}});
}
void addBatchNorm(std::vector<TensorSpec>& specs, const std::string& prefix, int channels) {
  for (const char* field : {"weight", "bias", "running_mean", "running_var"})
    specs.push_back({prefix + "." + field, {channels}});
}
void addBlock(std::vector<TensorSpec>& specs, const std::string& prefix, int in, int out) {
  addConv(specs, prefix + ".conv1.0", in, out, 3);
  addBatchNorm(specs, prefix + ".conv1.1", out);
  addConv(specs, prefix + ".conv2.0", out, out, 3);
  addBatchNorm(specs, prefix + ".conv2.1", out);
}

// A tensor name read from a file, fit for a one-line message: bytes outside printable ASCII
// are written as \xNN.
std::string printableName(const std::string& name) {
  static const char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    }
  }
  return out;
}

std::string shapeText(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + std::to_string(shape[i]);
  return s + "]";
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Little-endian byte writer/reader for the header and table.
struct ByteWriter {
  std::vector<char> bytes;
  template <class T>
  void put(T value) {
    const char* p = reinterpret_cast<const char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void putBytes(const void* data, size_t n) {
    const char* p = static_cast<const char*>(data);
    bytes.insert(bytes.end(), p, p + n);
  }
};

struct ByteReader {
  const std::vector<char>& bytes;
  size_t pos;
  const std::string& context;
  template <class T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes.data() + pos, sizeof(T));
    pos += sizeof(T);
    return value;
  }
  std::string getString(size_t n) {
    need(n);
    std::string s(bytes.data() + pos, n);
    pos += n;
    return s;
  }
  void need(size_t n) const {
    if (n > bytes.size() || pos > bytes.size() - n)
      throw Error(context + ": truncated: tensor table runs past the end of the file");
  }
};

}  // namespace

int64_t Tensor::elementCount() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::vector<TensorSpec> expectedTensors(const UNetArchitecture& arch) {
  // Module registration order of U_Net_3D: conv (encoder blocks), up, up_conv, conv1 (stem),
  // Conv_1x1 (head); this is the order of its state_dict.
  std::vector<TensorSpec> specs;
  const int b = arch.base_width;
  for (int i = 0; i < arch.depth; ++i)
    addBlock(specs, "conv." + std::to_string(i), b << i, b << (i + 1));
  for (int i = 0; i < arch.depth; ++i)
    addConv(specs, "up." + std::to_string(i) + ".up.1", b << (i + 1), b << i, 3);
  for (int i = 0; i < arch.depth; ++i)
    addBlock(specs, "up_conv." + std::to_string(i), b << (i + 1), b << i);
  addConv(specs, "conv1.0", arch.input_channels, b, 1);
  addBatchNorm(specs, "conv1.1", b);
  addConv(specs, "Conv_1x1", b, arch.output_channels, 1);
  return specs;
}

int64_t trainableParameterCount(const UNetArchitecture& arch) {
  int64_t n = 0;
  for (const TensorSpec& spec : expectedTensors(arch)) {
    if (endsWith(spec.name, "running_mean") || endsWith(spec.name, "running_var")) continue;
    int64_t count = 1;
    for (int64_t d : spec.shape) count *= d;
    n += count;
  }
  return n;
}

const Tensor& UNetWeights::get(const std::string& name) const {
  for (const Tensor& t : tensors)
    if (t.name == name) return t;
  throw Error("network weights: no tensor named '" + name + "'");
}
Tensor& UNetWeights::get(const std::string& name) {
  return const_cast<Tensor&>(static_cast<const UNetWeights&>(*this).get(name));
}

UNetWeights randomUNetWeights(const UNetArchitecture& arch, uint64_t seed) {
  arch.validate("random network weights");
  SplitMix64 rng{seed};
  UNetWeights weights;
  weights.architecture = arch;
  for (const TensorSpec& spec : expectedTensors(arch)) {
    Tensor t{spec.name, spec.shape, {}};
    t.values.resize(size_t(t.elementCount()));
    const bool is_conv_weight = spec.shape.size() == 5;
    double lo = -0.1, hi = 0.1;  // conv bias, BN beta, BN running mean
    if (is_conv_weight) {
      const double fan_in = double(spec.shape[1] * spec.shape[2] * spec.shape[3] * spec.shape[4]);
      hi = std::sqrt(6.0 / fan_in);
      lo = -hi;
    } else if (endsWith(spec.name, "running_var")) {
      lo = 0.5, hi = 1.5;
    } else if (endsWith(spec.name, ".1.weight")) {  // BN gamma
      lo = 0.8, hi = 1.2;
    }
    for (float& v : t.values) v = float(rng.uniform(lo, hi));
    weights.tensors.push_back(std::move(t));
  }
  return weights;
}

uint64_t fnv1a64(const void* data, size_t size) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  uint64_t hash = 0xcbf29ce484222325ull;
  for (size_t i = 0; i < size; ++i) {
    hash ^= p[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

void writeUNetWeights(const std::string& path, const UNetWeights& weights) {
  const std::string context = "weights '" + path + "'";
  weights.architecture.validate(context);

  ByteWriter table;
  std::vector<char> data;
  for (const Tensor& t : weights.tensors) {
    if (int64_t(t.values.size()) != t.elementCount())
      throw Error(context + ": tensor " + t.name + " holds " + std::to_string(t.values.size()) +
                  " values but its shape " + shapeText(t.shape) + " needs " + std::to_string(t.elementCount()));
    table.put<uint32_t>(uint32_t(t.name.size()));
    table.putBytes(t.name.data(), t.name.size());
    table.put<uint32_t>(kDtypeFloat32);
    table.put<uint32_t>(uint32_t(t.shape.size()));
    for (int64_t d : t.shape) table.put<int64_t>(d);
    table.put<uint64_t>(uint64_t(data.size()));
    table.put<uint64_t>(uint64_t(t.values.size() * sizeof(float)));
    const char* p = reinterpret_cast<const char*>(t.values.data());
    data.insert(data.end(), p, p + t.values.size() * sizeof(float));
  }
  const size_t table_end = kHeaderSize + table.bytes.size();
  const size_t data_offset = (table_end + kDataAlignment - 1) / kDataAlignment * kDataAlignment;

  ByteWriter header;
  header.putBytes(kMagic, sizeof(kMagic));
  header.put<uint32_t>(kFormatVersion);
  header.put<uint32_t>(uint32_t(weights.architecture.input_channels));
  header.put<uint32_t>(uint32_t(weights.architecture.base_width));
  header.put<uint32_t>(uint32_t(weights.architecture.depth));
  header.put<uint32_t>(uint32_t(weights.architecture.output_channels));
  header.put<uint32_t>(uint32_t(weights.tensors.size()));
  header.put<uint64_t>(kHeaderSize);
  header.put<uint64_t>(data_offset);
  header.put<uint64_t>(data.size());
  header.put<uint64_t>(fnv1a64(data.data(), data.size()));

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(context + ": cannot open for writing");
  out.write(header.bytes.data(), std::streamsize(header.bytes.size()));
  out.write(table.bytes.data(), std::streamsize(table.bytes.size()));
  const std::vector<char> padding(data_offset - table_end, 0);
  out.write(padding.data(), std::streamsize(padding.size()));
  out.write(data.data(), std::streamsize(data.size()));
  if (!out) throw Error(context + ": write failed");
}

UNetWeights readUNetWeights(const std::string& path) {
  const std::string context = "weights '" + path + "'";
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(context + ": cannot open file");
  std::vector<char> bytes(size_t(in.tellg()));
  in.seekg(0);
  if (!in.read(bytes.data(), std::streamsize(bytes.size()))) throw Error(context + ": read failed");

  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error(context + ": bad magic, not an nvd network weight file");
  if (bytes.size() < kHeaderSize)
    throw Error(context + ": truncated: file is " + std::to_string(bytes.size()) + " bytes, shorter than the " +
                std::to_string(kHeaderSize) + "-byte header");
  ByteReader header{bytes, sizeof(kMagic), context};
  const uint32_t version = header.get<uint32_t>();
  if (version != kFormatVersion)
    throw Error(context + ": unsupported format version " + std::to_string(version) + " (this build reads " +
                std::to_string(kFormatVersion) + ")");
  UNetWeights weights;
  UNetArchitecture& arch = weights.architecture;
  arch.input_channels = int(header.get<uint32_t>());
  arch.base_width = int(header.get<uint32_t>());
  arch.depth = int(header.get<uint32_t>());
  arch.output_channels = int(header.get<uint32_t>());
  arch.validate(context);
  const uint32_t tensor_count = header.get<uint32_t>();
  const uint64_t table_offset = header.get<uint64_t>();
  const uint64_t data_offset = header.get<uint64_t>();
  const uint64_t data_size = header.get<uint64_t>();
  const uint64_t checksum = header.get<uint64_t>();

  if (data_offset > UINT64_MAX - data_size || data_offset + data_size != bytes.size())
    throw Error(context + ": size mismatch: file is " + std::to_string(bytes.size()) + " bytes, header declares " +
                std::to_string(data_offset) + " + " + std::to_string(data_size));
  if (table_offset < kHeaderSize || table_offset > data_offset)
    throw Error(context + ": corrupt header: tensor table offset " + std::to_string(table_offset) +
                " is outside the header/data gap");

  // The table must list exactly the tensors this architecture needs (PyTorch strict=True).
  std::map<std::string, std::vector<int64_t>> needed;
  for (const TensorSpec& spec : expectedTensors(arch)) needed[spec.name] = spec.shape;
  if (tensor_count != needed.size())
    throw Error(context + ": tensor table has " + std::to_string(tensor_count) + " tensors, architecture " +
                arch.describe() + " needs " + std::to_string(needed.size()));

  struct Entry {
    Tensor tensor;
    uint64_t offset, byte_size;
  };
  std::vector<Entry> entries;
  ByteReader table{bytes, size_t(table_offset), context};
  for (uint32_t n = 0; n < tensor_count; ++n) {
    Entry e;
    const uint32_t name_length = table.get<uint32_t>();
    if (name_length > 256) throw Error(context + ": corrupt tensor table: name length " + std::to_string(name_length));
    e.tensor.name = table.getString(name_length);
    const uint32_t dtype = table.get<uint32_t>();
    const uint32_t rank = table.get<uint32_t>();
    if (rank > 8) throw Error(context + ": corrupt tensor table: rank " + std::to_string(rank) + " for " + printableName(e.tensor.name));
    for (uint32_t r = 0; r < rank; ++r) e.tensor.shape.push_back(table.get<int64_t>());
    e.offset = table.get<uint64_t>();
    e.byte_size = table.get<uint64_t>();
    auto it = needed.find(e.tensor.name);
    if (it == needed.end())
      throw Error(context + ": unexpected tensor '" + printableName(e.tensor.name) + "' for architecture " +
                  arch.describe());
    if (e.tensor.shape != it->second)
      throw Error(context + ": tensor " + e.tensor.name + " has shape " + shapeText(e.tensor.shape) +
                  ", architecture " + arch.describe() + " needs " + shapeText(it->second));
    if (dtype != kDtypeFloat32)
      throw Error(context + ": tensor " + e.tensor.name + " has dtype code " + std::to_string(dtype) +
                  ", only 0 (float32) is supported");
    if (e.byte_size != uint64_t(e.tensor.elementCount()) * sizeof(float) || e.offset % sizeof(float) != 0 ||
        e.offset > data_size || e.byte_size > data_size - e.offset)
      throw Error(context + ": tensor " + e.tensor.name + " data range [" + std::to_string(e.offset) + ", +" +
                  std::to_string(e.byte_size) + ") does not fit the " + std::to_string(data_size) + "-byte data block");
    needed.erase(it);
    entries.push_back(std::move(e));
  }
  if (!needed.empty()) throw Error(context + ": duplicate tensors, '" + needed.begin()->first + "' is missing");
  if (table.pos > data_offset) throw Error(context + ": corrupt header: tensor table overlaps the data block");

  const char* data = bytes.data() + data_offset;
  const uint64_t actual = fnv1a64(data, data_size);
  if (actual != checksum) {
    std::ostringstream msg;
    msg << context << ": checksum mismatch: data FNV-1a 64 is 0x" << std::hex << actual << ", header says 0x" << checksum;
    throw Error(msg.str());
  }

  // Store in canonical (state_dict) order whatever order the file used.
  std::map<std::string, Entry*> by_name;
  for (Entry& e : entries) by_name[e.tensor.name] = &e;
  for (const TensorSpec& spec : expectedTensors(arch)) {
    Entry& e = *by_name.at(spec.name);
    e.tensor.values.resize(size_t(e.tensor.elementCount()));
    std::memcpy(e.tensor.values.data(), data + e.offset, e.byte_size);
    for (size_t i = 0; i < e.tensor.values.size(); ++i)
      if (!std::isfinite(e.tensor.values[i]))
        throw Error(context + ": non-finite value in tensor " + e.tensor.name + " at element " + std::to_string(i));
    weights.tensors.push_back(std::move(e.tensor));
  }
  return weights;
}

UNetWeights readUNetWeights(const std::string& path, const UNetArchitecture& expected) {
  UNetWeights weights = readUNetWeights(path);
  if (weights.architecture != expected)
    throw Error("weights '" + path + "': architecture mismatch: file has " + weights.architecture.describe() +
                ", expected " + expected.describe());
  return weights;
}

}  // namespace nvd::net
