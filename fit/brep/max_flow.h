#pragma once
// Maximum flow by Dinic's algorithm, and the source side of the minimum cut it leaves: the
// inside/outside labelling of the solid's arrangement cells (fit/brep/build_solid.h, step 3).
#include <algorithm>
#include <limits>
#include <queue>
#include <vector>

namespace nvd::fit {

class MaxFlow {
 public:
  explicit MaxFlow(int n) : head_(n, -1), level_(n), it_(n) {}
  void add(int a, int b, double cap_ab, double cap_ba) {
    to_.push_back(b), cap_.push_back(cap_ab), next_.push_back(head_[a]), head_[a] = int(to_.size()) - 1;
    to_.push_back(a), cap_.push_back(cap_ba), next_.push_back(head_[b]), head_[b] = int(to_.size()) - 1;
  }
  double run(int s, int t) {
    double flow = 0;
    while (bfs(s, t)) {
      it_ = head_;
      for (double f; (f = dfs(s, t, std::numeric_limits<double>::infinity())) > 0;) flow += f;
    }
    return flow;
  }
  // Nodes reachable from s in the residual graph (after run): the source side of the cut.
  std::vector<bool> sourceSide(int s) const {
    std::vector<bool> seen(head_.size(), false);
    std::vector<int> stack{s};
    seen[s] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int e = head_[v]; e >= 0; e = next_[e])
        if (cap_[e] > kEps && !seen[to_[e]]) seen[to_[e]] = true, stack.push_back(to_[e]);
    }
    return seen;
  }

 private:
  static constexpr double kEps = 1e-12;
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    std::queue<int> q;
    level_[s] = 0;
    q.push(s);
    while (!q.empty()) {
      const int v = q.front();
      q.pop();
      for (int e = head_[v]; e >= 0; e = next_[e])
        if (cap_[e] > kEps && level_[to_[e]] < 0) level_[to_[e]] = level_[v] + 1, q.push(to_[e]);
    }
    return level_[t] >= 0;
  }
  double dfs(int v, int t, double f) {
    if (v == t) return f;
    for (int& e = it_[v]; e >= 0; e = next_[e]) {
      const int w = to_[e];
      if (cap_[e] <= kEps || level_[w] != level_[v] + 1) continue;
      const double got = dfs(w, t, std::min(f, cap_[e]));
      if (got > 0) {
        cap_[e] -= got;
        cap_[e ^ 1] += got;
        return got;
      }
    }
    return 0;
  }
  std::vector<int> head_, level_, it_, to_, next_;
  std::vector<double> cap_;
};

}  // namespace nvd::fit
