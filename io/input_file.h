#pragma once
// Sequential reader over a whole file that serves both text lines and raw bytes from one
// buffer, so a format with a text header and a binary body (PLY, NPY) can switch between the
// two without re-opening or seeking, and a large body never becomes one giant string.
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace nvd::io {

class InputFile {
 public:
  static constexpr size_t kMaxLineBytes = size_t(1) << 20;

  // Throws nvd::Error "<path>: file not found" / "cannot be opened" / "is empty".
  explicit InputFile(const std::string& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::string& path() const { return path_; }
  uint64_t size() const { return size_; }
  uint64_t remaining() const { return size_ - consumed_; }
  uint64_t lineNumber() const { return line_number_; }

  // Next line without its '\n' and any trailing '\r'; false at end of file. The view stays
  // valid until the next call. A line longer than kMaxLineBytes throws (a binary file fed to a
  // text reader must not grow a buffer without bound).
  bool readLine(std::string_view& line);
  // Copies up to n bytes; returns how many were available.
  size_t read(void* destination, size_t n);
  // Throws "<path>: <what>" if fewer than n bytes remain.
  void readExact(void* destination, size_t n, const std::string& what);
  // Throws nvd::Error "<path>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  bool refill();  // moves unread bytes to the front and appends more; false if none added

  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t size_ = 0;
  uint64_t consumed_ = 0;  // bytes handed to the caller
  uint64_t line_number_ = 0;
  std::vector<char> buffer_;
  size_t begin_ = 0, end_ = 0;  // unread bytes are buffer_[begin_, end_)
  bool eof_ = false;
};

// Lower-case extension including the dot (".ply"), empty if none.
std::string fileExtension(const std::string& path);

}  // namespace nvd::io
