// The device memory budget (ContextOptions::memory_budget, NVD_DEVICE_MEMORY_BUDGET): arenas
// count every block against it, an allocation over it throws one nvd::Error line naming the
// budget, allocations under it still work, and freed memory is given back.
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "engine/context.h"
#include "engine/memory.h"
#include "tests/support/gpu_test.h"

using namespace nvd;
using namespace nvd::gpu;

namespace {

class MemoryBudget : public nvd::testing::GpuTest {};

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const nvd::Error& e) {
    return e.what();
  }
  return "";
}

// Restores the shared context's budget however the test ends.
struct BudgetGuard {
  Context& ctx;
  VkDeviceSize saved;
  explicit BudgetGuard(Context& c) : ctx(c), saved(c.memoryBudget()) {}
  ~BudgetGuard() { ctx.setMemoryBudget(saved); }
};

}  // namespace

TEST(MemorySize, ParsesBytesAndSuffixes) {
  EXPECT_EQ(parseMemorySize("4096", "X"), 4096u);
  EXPECT_EQ(parseMemorySize("64K", "X"), 64u << 10);
  EXPECT_EQ(parseMemorySize("64M", "X"), 64u << 20);
  EXPECT_EQ(parseMemorySize("256MiB", "X"), 256u << 20);
  EXPECT_EQ(parseMemorySize("2g", "X"), 2ull << 30);
  EXPECT_EQ(parseMemorySize("1.5G", "X"), 3ull << 29);
  EXPECT_EQ(parseMemorySize("1T", "X"), 1ull << 40);
  for (const char* bad : {"", "M", "-5M", "0", "12Q", "1e400", "abc", "5 M x"}) {
    const std::string m = messageOf([&] { parseMemorySize(bad, "NVD_DEVICE_MEMORY_BUDGET"); });
    EXPECT_NE(m.find("NVD_DEVICE_MEMORY_BUDGET='" + std::string(bad) + "' is not a memory size"), std::string::npos)
        << bad << ": " << m;
  }
  EXPECT_EQ(formatBytes(512), "512 bytes");
  EXPECT_EQ(formatBytes(64ull << 20), "64 MiB");
  EXPECT_EQ(formatBytes(2ull << 30), "2.0 GiB");
}

TEST_F(MemoryBudget, AllocationOverTheBudgetThrowsOneLineNamingIt) {
  BudgetGuard guard(context());
  const VkDeviceSize base = context().deviceMemoryInUse();
  context().setMemoryBudget(base + (8ull << 20));  // 8 MiB more than what is in use now
  Arena arena(context(), MemoryClass::Activations);

  // Under the budget: small buffers share one block (shrunk to fit the budget) and work.
  const Buffer& a = arena.allocate(1 << 20);
  const Buffer& b = arena.allocate(2 << 20);
  std::vector<uint32_t> data(256, 7u), back(256, 0u);
  upload(context(), b, data.data(), data.size() * 4);
  download(context(), b, back.data(), back.size() * 4);
  EXPECT_EQ(back, data);
  EXPECT_NE(a.handle, b.handle);
  EXPECT_LE(context().deviceMemoryInUse(), base + (8ull << 20));

  // Over it: one line naming the allocation, its size and the budget.
  const std::string m = messageOf([&] { arena.allocate(16ull << 20, "the 256^3 test grid"); });
  EXPECT_NE(m.find("device memory: the 256^3 test grid needs 16 MiB"), std::string::npos) << m;
  EXPECT_NE(m.find("budget (NVD_DEVICE_MEMORY_BUDGET)"), std::string::npos) << m;
  EXPECT_NE(m.find("use a lower --resolution"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;

  // The failed allocation took nothing: the arena still serves what fits, and a reset gives
  // the memory back.
  EXPECT_NO_THROW(arena.allocate(1 << 20));
  arena.reset();
  EXPECT_EQ(context().deviceMemoryInUse(), base);
  EXPECT_NO_THROW(arena.allocate(6 << 20));
  EXPECT_GT(context().deviceMemoryInUse(), base);
}

TEST_F(MemoryBudget, BudgetCountsEveryArena) {
  BudgetGuard guard(context());
  const VkDeviceSize base = context().deviceMemoryInUse();
  context().setMemoryBudget(base + (12ull << 20));
  Arena first(context(), MemoryClass::Activations);
  Arena second(context(), MemoryClass::Weights);
  EXPECT_NO_THROW(first.allocate(8 << 20));
  const std::string m = messageOf([&] { second.allocate(8 << 20); });
  EXPECT_NE(m.find("device memory: a GPU buffer needs"), std::string::npos) << m;
  EXPECT_NE(m.find("already allocated"), std::string::npos) << m;
  EXPECT_NE(m.find("over the 12 MiB budget"), std::string::npos) << m;
  first.reset();
  EXPECT_NO_THROW(second.allocate(8 << 20));
}

// The peak holds the most allocated at once until it is reset, then starts from what is held.
TEST_F(MemoryBudget, PeakRemembersTheMostHeldAtOnce) {
  context().releaseKeptMemory();
  context().resetDeviceMemoryPeak();
  const VkDeviceSize base = context().deviceMemoryPeak();
  {
    Arena arena(context(), MemoryClass::Activations);
    arena.allocate(8 << 20);
    EXPECT_GE(context().deviceMemoryPeak(), base + (8ull << 20));
  }
  context().releaseKeptMemory();
  const VkDeviceSize after_release = context().deviceMemoryPeak();
  EXPECT_GE(after_release, base + (8ull << 20)) << "the peak outlives the arena";
  context().resetDeviceMemoryPeak();
  EXPECT_LT(context().deviceMemoryPeak(), after_release);
  EXPECT_EQ(context().deviceMemoryPeak(), base);
}

TEST_F(MemoryBudget, BufferOverTheLargestAllocationNamesTheLimit) {
  const VkDeviceSize max = context().info().max_buffer_size;
  if (max == 0 || max > (1ull << 62)) GTEST_SKIP() << "the device reports no maxMemoryAllocationSize";
  Arena arena(context(), MemoryClass::Activations);
  const std::string m = messageOf([&] { arena.allocate(max + 1, "the huge grid"); });
  EXPECT_NE(m.find("device memory: the huge grid needs"), std::string::npos) << m;
  EXPECT_NE(m.find("maxMemoryAllocationSize"), std::string::npos) << m;
}

TEST_F(MemoryBudget, HeapOrHostMemoryIsRespectedWithoutABudget) {
  BudgetGuard guard(context());
  context().setMemoryBudget(0);
  const auto& mem = context().memoryProperties();
  ASSERT_GT(mem.memoryHeapCount, 0u);
  if (context().info().type == "cpu") {
    // lavapipe: device memory is host memory, limited by what the host has (here imposed).
    ::setenv("NVD_HOST_MEMORY_LIMIT", "64M", 1);
    EXPECT_EQ(hostMemoryAvailable(), 64ull << 20);
    const std::string m = messageOf([&] { context().reserveDeviceMemory(128ull << 20, 0, "the test grid"); });
    EXPECT_NO_THROW(context().reserveDeviceMemory(32ull << 20, 0, "the test grid"));
    context().releaseDeviceMemory(32ull << 20, 0);
    Arena arena(context(), MemoryClass::Activations);
    const std::string a = messageOf([&] { arena.allocate(100ull << 20, "the 300^3 UDF"); });
    ::unsetenv("NVD_HOST_MEMORY_LIMIT");
    EXPECT_NE(m.find("device memory: the test grid needs 128 MiB, over the 64 MiB of host memory available "
                     "(NVD_HOST_MEMORY_LIMIT) to " + context().info().name + ", a CPU device"),
              std::string::npos)
        << m;
    EXPECT_NE(a.find("device memory: the 300^3 UDF needs 100 MiB"), std::string::npos) << a;
    EXPECT_GT(hostMemoryAvailable(), 64ull << 20);  // MemAvailable of this machine
  } else {
    const VkDeviceSize heap = mem.memoryHeaps[0].size;
    const std::string m = messageOf([&] { context().reserveDeviceMemory(heap + 1, 0, "the test grid"); });
    EXPECT_NE(m.find("device memory: the test grid needs"), std::string::npos) << m;
    EXPECT_NE(m.find("memory heap of " + context().info().name), std::string::npos) << m;
  }
  EXPECT_EQ(context().deviceMemoryInUse(), 0u);
}

TEST(MemoryBudgetContext, OptionAndEnvironmentSetTheBudget) {
  {
    ContextOptions o;
    o.memory_budget = 32ull << 20;
    auto ctx = Context::create(o);
    EXPECT_EQ(ctx->memoryBudget(), 32ull << 20);
    Arena arena(*ctx, MemoryClass::Activations);
    EXPECT_NO_THROW(arena.allocate(16 << 20));
    const std::string m = messageOf([&] { arena.allocate(32 << 20, "the 128^3 UDF"); });
    EXPECT_NE(m.find("device memory: the 128^3 UDF needs 32 MiB (32 MiB already allocated), over the 32 MiB budget "
                     "(NVD_DEVICE_MEMORY_BUDGET); use a lower --resolution"),
              std::string::npos)
        << m;
  }
  ::setenv("NVD_DEVICE_MEMORY_BUDGET", "48M", 1);
  {
    auto ctx = Context::create();
    EXPECT_EQ(ctx->memoryBudget(), 48ull << 20);
  }
  ::setenv("NVD_DEVICE_MEMORY_BUDGET", "lots", 1);
  const std::string m = messageOf([] { Context::create(); });
  ::unsetenv("NVD_DEVICE_MEMORY_BUDGET");
  EXPECT_NE(m.find("NVD_DEVICE_MEMORY_BUDGET='lots' is not a memory size"), std::string::npos) << m;
}

// Blocks an arena gives back are kept for the next arena (their pages already touched), give
// way to an allocation the budget would otherwise refuse, and go when released.
TEST_F(MemoryBudget, FreedBlocksAreKeptForTheNextArenaAndGiveWay) {
  BudgetGuard guard(context());
  context().setMemoryBudget(0);
  context().releaseKeptMemory();
  const VkDeviceSize base = context().deviceMemoryInUse();
  {
    Arena first(context(), MemoryClass::Activations, 8ull << 20);
    const Buffer& a = first.allocate(6ull << 20);
    std::vector<uint32_t> data(1024, 0xabcdu);
    upload(context(), a, data.data(), data.size() * 4);
  }
  EXPECT_EQ(context().deviceMemoryInUse(), base);
  EXPECT_EQ(context().keptMemoryBytes(), 8ull << 20);
  {
    Arena second(context(), MemoryClass::Activations, 8ull << 20);
    const Buffer& b = second.allocate(4ull << 20);
    EXPECT_EQ(context().keptMemoryBytes(), 0u) << "the kept block serves the next arena";
    std::vector<uint32_t> data(1024, 7u), back(1024, 0u);
    upload(context(), b, data.data(), data.size() * 4);
    download(context(), b, back.data(), back.size() * 4);
    EXPECT_EQ(back, data);
    // A buffer larger than the kept block gets a new one.
    second.allocate(12ull << 20);
  }
  EXPECT_EQ(context().keptMemoryBytes(), 20ull << 20);

  // With a budget that the kept blocks plus a new one would exceed, they are freed first.
  context().setMemoryBudget(base + (24ull << 20));
  {
    Arena third(context(), MemoryClass::Activations, 16ull << 20);
    EXPECT_NO_THROW(third.allocate(10ull << 20));  // a new 16 MiB block: 20 kept + 16 > 24
    EXPECT_EQ(context().keptMemoryBytes(), 0u);
    const std::string m = messageOf([&] { third.allocate(10ull << 20, "the test grid"); });
    EXPECT_NE(m.find("over the 24 MiB budget"), std::string::npos) << m;  // 16 + 10 > 24: still refused
  }
  EXPECT_EQ(context().keptMemoryBytes(), 16ull << 20);
  context().releaseKeptMemory();
  EXPECT_EQ(context().keptMemoryBytes(), 0u);
  EXPECT_EQ(context().deviceMemoryInUse(), base);
}
