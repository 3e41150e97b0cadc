// augplan sweep — how the local backend splits the pending cells into worker batches.
#pragma once

#include <cstddef>
#include <vector>

namespace augplan::sweep {

/// Batches of consecutive pending cell indices (`todo`, ascending), one run-cell worker each, in
/// the order they are started. A batch never spans a gap in the indices (cells done earlier).
/// cells_per_process > 0: batches of that many cells. 0 (automatic): guided self-scheduling
/// (Polychronopoulos & Kuck 1987) - each batch takes 1/(2 jobs) of the cells not yet batched,
/// rounded up, at most 64, so batches shrink towards the end and the last ones are single
/// cells: no worker is left alone with a long batch while the others idle. (Equal batches of
/// a quarter of a job's share left one of two processes running alone for the last 4-6 min
/// of 20-min, 480-cell sweeps; docs/sweeps.md.)
std::vector<std::vector<int>> plan_batches(const std::vector<int>& todo, int jobs, int cells_per_process);

}  // namespace augplan::sweep
