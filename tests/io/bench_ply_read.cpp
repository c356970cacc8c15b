// Timing of large-input reads (not a test: numbers are printed, never asserted).
//   io_bench_ply [points=10000000] [dir=/tmp]
// Writes binary little-endian PLYs (xyz, and xyz+normals) and an XYZ text file of the same
// cloud, then times readPlyPoints / readXyz / loadPointCloudCanonical and reports peak RSS.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/canonical.h"
#include "io/ply.h"
#include "io/xyz.h"

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// Process CPU time: on a shared machine wall time mostly measures the neighbours.
double cpuSeconds() { return double(std::clock()) / CLOCKS_PER_SEC; }

long peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

}  // namespace

int main(int argc, char** argv) {
  const size_t n = argc > 1 ? size_t(std::atoll(argv[1])) : size_t(10000000);
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  const std::string plain = dir + "/nvd_bench_xyz.ply", with_normals = dir + "/nvd_bench_xyzn.ply";
  const std::string text = dir + "/nvd_bench.xyz";
  {
    nvd::io::PlyPoints cloud;
    cloud.points.reserve(n);
    cloud.normals.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      const double t = double(i) * 1e-4;
      cloud.points.emplace_back(float(std::cos(t) * 40.0), float(std::sin(t) * 25.0), float(t * 0.01));
      cloud.normals.emplace_back(float(std::cos(t)), float(std::sin(t)), 0.0f);
    }
    auto t0 = std::chrono::steady_clock::now();
    nvd::io::writePlyPoints(with_normals, cloud);
    std::printf("write binary PLY xyz+normals: %.3f s\n", seconds(t0));
    nvd::PointCloud xyz;
    xyz.points = cloud.points;
    cloud.normals.clear();
    nvd::io::writePlyPoints(plain, cloud);
    t0 = std::chrono::steady_clock::now();
    nvd::io::writeXyz(text, xyz);
    std::printf("write XYZ text: %.3f s\n", seconds(t0));
  }
  std::printf("peak RSS after writing (generator arrays): %ld MiB\n", peakRssMiB());
  for (const std::string& path : {plain, with_normals}) {
    const double mib = double(std::filesystem::file_size(path)) / (1 << 20);
    auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    const nvd::io::PlyPoints read = nvd::io::readPlyPoints(path);
    const double dt = seconds(t0), cpu = cpuSeconds() - c0;
    std::printf("readPlyPoints %s: %zu points, %.0f MiB, wall %.3f s (%.0f MiB/s), cpu %.3f s\n", path.c_str(),
                read.points.size(), mib, dt, mib / dt, cpu);
  }
  {
    auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    nvd::CanonicalFrame frame;
    const nvd::PointCloud c = nvd::io::loadPointCloudCanonical(with_normals, &frame);
    std::printf("loadPointCloudCanonical (read+validate+normalise) %zu points: wall %.3f s, cpu %.3f s\n", c.size(),
                seconds(t0), cpuSeconds() - c0);
  }
  {
    const double mib = double(std::filesystem::file_size(text)) / (1 << 20);
    auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    const nvd::PointCloud c = nvd::io::readXyz(text);
    const double dt = seconds(t0);
    std::printf("readXyz %s: %zu points, %.0f MiB, wall %.3f s (%.0f MiB/s), cpu %.3f s\n", text.c_str(), c.size(),
                mib, dt, mib / dt, cpuSeconds() - c0);
  }
  std::printf("peak RSS: %ld MiB\n", peakRssMiB());
  std::filesystem::remove(plain);
  std::filesystem::remove(with_normals);
  std::filesystem::remove(text);
  return 0;
}
