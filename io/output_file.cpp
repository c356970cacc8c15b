#include "io/output_file.h"

#include <cerrno>
#include <charconv>
#include <cstring>

#include "core/error.h"

namespace nvd::io {

OutputFile::OutputFile(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw Error(path + ": cannot be written: " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, size_t(1) << 20);
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

void OutputFile::write(const void* data, size_t n) {
  if (n == 0) return;
  if (std::fwrite(data, 1, n, file_) != n)
    throw Error(path_ + ": write failed: " + std::strerror(errno));
}

void OutputFile::number(float v) {
  char digits[32];
  const auto r = std::to_chars(digits, digits + sizeof digits, v);
  write(digits, size_t(r.ptr - digits));
}

void OutputFile::number(double v) {
  char digits[32];
  const auto r = std::to_chars(digits, digits + sizeof digits, v);
  write(digits, size_t(r.ptr - digits));
}

void OutputFile::number(int64_t v) {
  char digits[32];
  const auto r = std::to_chars(digits, digits + sizeof digits, v);
  write(digits, size_t(r.ptr - digits));
}

void OutputFile::close() {
  if (!file_) return;
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_);
  const int err = errno;
  std::fclose(file_);
  file_ = nullptr;
  if (failed) throw Error(path_ + ": write failed: " + std::strerror(err));
}

}  // namespace nvd::io
