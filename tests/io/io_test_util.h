#pragma once
// Shared helpers for the io tests: a scratch directory per test, raw byte files, and a
// check that a reader fails with an nvd::Error naming the file and the specific problem.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace nvd::io::test {

class ScratchDir {
 public:
  ScratchDir() {
    char name[] = "/tmp/nvd-io-test-XXXXXX";
    if (!mkdtemp(name)) std::abort();
    path_ = name;
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), f), bytes.size());
  std::fclose(f);
}

inline std::string readBytes(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  std::string s;
  char buffer[65536];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) s.append(buffer, n);
  std::fclose(f);
  return s;
}

template <class T>
void appendBigEndian(std::string& out, T value) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(char(b[sizeof(T) - 1 - i]));
}

template <class T>
void appendLittleEndian(std::string& out, T value) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  for (size_t i = 0; i < sizeof(T); ++i) out.push_back(char(b[i]));
}

// Runs `read`, expecting an nvd::Error whose one-line message names `path` and contains `phrase`.
inline void expectError(const std::function<void()>& read, const std::string& path,
                        const std::string& phrase) {
  try {
    read();
    ADD_FAILURE() << "no error for " << path << " (expected '" << phrase << "')";
  } catch (const nvd::Error& e) {
    const std::string message = e.what();
    const std::string name = std::filesystem::path(path).filename().string();
    EXPECT_NE(message.find(name), std::string::npos) << "message lacks file name: " << message;
    EXPECT_NE(message.find(phrase), std::string::npos) << "message lacks '" << phrase << "': " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
  }
}

}  // namespace nvd::io::test
