// SPDX-License-Identifier: MIT
#include "graph_order.h"

#include <algorithm>
#include <deque>

namespace fx {

std::vector<int> topological_order(const std::vector<std::vector<int>>& deps, const std::vector<bool>& include,
                                   std::vector<int>* cycle) {
  const int n = static_cast<int>(deps.size());
  std::vector<int> pending(n, 0);  // unsatisfied dependencies
  std::vector<std::vector<int>> dependents(n);
  int included = 0;
  for (int i = 0; i < n; ++i) {
    if (!include[i]) continue;
    ++included;
    for (int d : deps[i]) {
      if (!include[d]) continue;
      ++pending[i];
      dependents[d].push_back(i);
    }
  }
  std::deque<int> ready;
  for (int i = 0; i < n; ++i)
    if (include[i] && pending[i] == 0) ready.push_back(i);
  std::vector<int> order;
  order.reserve(included);
  while (!ready.empty()) {
    int i = ready.front();
    ready.pop_front();
    order.push_back(i);
    for (int d : dependents[i])
      if (--pending[d] == 0) ready.push_back(d);
  }
  if (cycle && static_cast<int>(order.size()) < included) {
    // Every node left has a pending dependency that is also left: walk those until one repeats.
    int start = -1;
    for (int i = 0; i < n && start < 0; ++i)
      if (include[i] && pending[i] > 0) start = i;
    std::vector<int> seen_at(n, -1);
    std::vector<int> path;
    int at = start;
    while (seen_at[at] < 0) {
      seen_at[at] = static_cast<int>(path.size());
      path.push_back(at);
      int next = -1;
      for (int d : deps[at])
        if (include[d] && pending[d] > 0) {
          next = d;
          break;
        }
      at = next;
    }
    // path[seen_at[at]..] is the cycle, walked against the links; reverse into link order.
    cycle->assign(path.begin() + seen_at[at], path.end());
    std::reverse(cycle->begin(), cycle->end());
    // Start at the lowest index so the same cycle is always reported the same way.
    std::rotate(cycle->begin(), std::min_element(cycle->begin(), cycle->end()), cycle->end());
  }
  return order;
}

}  // namespace fx
