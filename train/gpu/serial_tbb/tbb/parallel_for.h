#pragma once
// oneTBB's tbb::parallel_for(first, last, f), for the trainer-only build (train/gpu/) on a
// machine without TBB: the calls run in order on the calling thread. Only the grid sources of
// nvd-unpack include it there (the point UDF and the analytic rule), they call only this form,
// and nvd-unpack already runs one part per core, so the loops need no threads of their own.
namespace tbb {

template <class Index, class Function>
void parallel_for(Index first, Index last, const Function& f) {
  for (Index i = first; i < last; ++i) f(i);
}

}  // namespace tbb
