#include "batches.hpp"

#include <algorithm>

namespace augplan::sweep {

std::vector<std::vector<int>> plan_batches(const std::vector<int>& todo, int jobs, int cells_per_process) {
  const std::size_t share = 2 * static_cast<std::size_t>(std::max(1, jobs));
  std::vector<std::vector<int>> batches;
  std::size_t size = 0, remaining = todo.size();
  for (const int index : todo) {
    if (batches.empty() || batches.back().size() >= size || batches.back().back() + 1 != index) {
      size = cells_per_process > 0 ? static_cast<std::size_t>(cells_per_process)
                                   : std::clamp<std::size_t>((remaining + share - 1) / share, 1, 64);
      batches.emplace_back();
    }
    batches.back().push_back(index);
    --remaining;
  }
  return batches;
}

}  // namespace augplan::sweep
