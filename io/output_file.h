#pragma once
// Buffered writer used by every format writer: errors (cannot create, disk full) become one
// nvd::Error naming the file, and text numbers use the shortest form that reads back exactly.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace nvd::io {

class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // throws "<path>: cannot be written: ..."
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, size_t n);
  void text(std::string_view s) { write(s.data(), s.size()); }
  void number(float v);    // shortest round-trip decimal
  void number(double v);
  void number(int64_t v);
  void close();  // flushes and reports any write error; the destructor closes silently

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace nvd::io
