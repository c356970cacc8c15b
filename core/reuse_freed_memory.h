#pragma once
// For executables, not the library: a library must not change its host's allocator.
//
// glibc maps every block above its mmap threshold (32 MB at most) fresh on each allocation and
// unmaps it on free, so each 256^3 grid a stage allocates (67 MB per channel) pays the first
// write of every page again: 3.4 ms per MB on the CI-class VM, about 230 ms per grid, paid in
// every growth round of the fitting and in lavapipe's device memory. keepFreedMemoryForReuse
// serves blocks up to 1 GB from the heap and never trims it, so a freed grid's written pages
// serve the next one. Peak memory stays what the process needed at its peak. A benchmark's
// libtorch baseline, which allocates its tensors per call, needs the same to be timed fairly.
namespace nvd {

// Returns false where the C library has no such setting (not glibc), or refused it.
bool keepFreedMemoryForReuse();

}  // namespace nvd
