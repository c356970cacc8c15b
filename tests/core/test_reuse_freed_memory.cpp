// keepFreedMemoryForReuse: a grid-sized block comes from the heap, not a mapping of its own,
// and its pages stay with the process after free, so the next grid reuses them.
#include "core/reuse_freed_memory.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>

TEST(ReuseFreedMemory, GridSizedBlocksComeFromTheHeapAndStayAfterFree) {
  const size_t grid_bytes = size_t(256) * 256 * 256 * sizeof(float);  // one 256^3 channel
  ASSERT_TRUE(nvd::keepFreedMemoryForReuse());
  const size_t mapped_before = mallinfo2().hblkhd;
  char* first = static_cast<char*>(std::malloc(grid_bytes));
  ASSERT_NE(first, nullptr);
  std::memset(first, 1, grid_bytes);
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before) << "the block got a mapping of its own";
  std::free(first);
  // Not trimmed: the heap still holds at least the freed block, free for the next one.
  EXPECT_GE(mallinfo2().fordblks, grid_bytes);
  char* second = static_cast<char*>(std::malloc(grid_bytes));
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before);
  std::free(second);
}
#else
TEST(ReuseFreedMemory, NotGlibc) { EXPECT_FALSE(nvd::keepFreedMemoryForReuse()); }
#endif
