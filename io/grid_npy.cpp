#include "io/grid_npy.h"

#include <cmath>

#include "core/error.h"
#include "io/npy.h"

namespace nvd::io {

namespace {

std::string shapeText(const std::vector<size_t>& shape) {
  std::string s = "(";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + (shape.size() == 1 ? ",)" : ")");
}

// Returns R after checking the array is a cube grid with one of the allowed channel counts.
int cubeResolution(const NpyArray& array, const std::vector<int>& allowed_channels, const char* what) {
  const auto& s = array.shape;
  const bool cube = (s.size() == 3 || s.size() == 4) && s[0] == s[1] && s[1] == s[2] && s[0] >= 2 &&
                    s[0] <= 4096;
  int channels = s.size() == 4 ? int(s[3]) : 1;
  bool channels_ok = false;
  for (int c : allowed_channels) channels_ok |= (c == channels);
  if (!cube || !channels_ok) {
    std::string expected;
    for (int c : allowed_channels) {
      if (!expected.empty()) expected += " or ";
      expected += c == 1 ? "(R,R,R)" : "(R,R,R," + std::to_string(c) + ")";
    }
    throw Error(array.path + ": " + what + " has shape " + shapeText(s) + ", expected " + expected +
                " with R >= 2");
  }
  return int(s[0]);
}

template <class T>
std::vector<size_t> gridShape(const Grid3<T>& grid) {
  const size_t r = size_t(grid.resolution);
  if (grid.channels == 1) return {r, r, r};
  return {r, r, r, size_t(grid.channels)};
}

template <class T>
void checkGrid(const std::string& path, const Grid3<T>& grid) {
  if (grid.resolution < 2 || grid.channels < 1 || grid.data.size() != grid.nodeCount() * size_t(grid.channels))
    throw Error(path + ": cannot write grid: resolution " + std::to_string(grid.resolution) + ", " +
                std::to_string(grid.channels) + " channels and " + std::to_string(grid.data.size()) +
                " values do not agree");
}

}  // namespace

UdfGrid readUdfNpy(const std::string& path) {
  const NpyArray array = readNpy(path);
  if (array.dtype != "<f4")
    throw Error(path + ": distance field dtype is " + array.dtype + ", expected float32 (<f4)");
  UdfGrid grid;
  grid.resolution = cubeResolution(array, {1, 4}, "distance field");
  grid.channels = array.shape.size() == 4 ? 4 : 1;
  grid.data = array.asFloat();
  for (size_t i = 0; i < grid.data.size(); ++i) {
    const float v = grid.data[i];
    const size_t node = i / size_t(grid.channels);
    const size_t r = size_t(grid.resolution);
    const std::string where = "node (" + std::to_string(node / (r * r)) + "," +
                              std::to_string(node / r % r) + "," + std::to_string(node % r) + ")";
    if (!std::isfinite(v)) throw Error(path + ": distance field has a NaN/Inf value at " + where);
    if (i % size_t(grid.channels) == 0 && v < 0.0f)
      throw Error(path + ": distance field has a negative distance " + std::to_string(v) + " at " +
                  where + " (an unsigned distance field must be >= 0)");
  }
  return grid;
}

BoundaryMask readBoundaryMaskNpy(const std::string& path) {
  const NpyArray array = readNpy(path);
  if (array.dtype != "|u1") throw Error(path + ": boundary mask dtype is " + array.dtype + ", expected uint8 (|u1)");
  BoundaryMask grid;
  grid.resolution = cubeResolution(array, {1}, "boundary mask");
  grid.data = array.asUint8();
  return grid;
}

LabelGrid readLabelGridNpy(const std::string& path) {
  const NpyArray array = readNpy(path);
  if (array.dtype != "<i4") throw Error(path + ": label grid dtype is " + array.dtype + ", expected int32 (<i4)");
  LabelGrid grid;
  grid.resolution = cubeResolution(array, {1}, "label grid");
  grid.data = array.asInt32();
  return grid;
}

void writeGridNpy(const std::string& path, const UdfGrid& grid) {
  checkGrid(path, grid);
  writeNpy(path, gridShape(grid), grid.data.data());
}
void writeGridNpy(const std::string& path, const BoundaryMask& grid) {
  checkGrid(path, grid);
  writeNpy(path, gridShape(grid), grid.data.data());
}
void writeGridNpy(const std::string& path, const LabelGrid& grid) {
  checkGrid(path, grid);
  writeNpy(path, gridShape(grid), grid.data.data());
}

}  // namespace nvd::io
