// augplan sweep — the grid: sweep arguments in Hydra's multirun grammar or a sweep YAML,
// expanded to indexed cells.
//
// Expansion order (stable, so cell indices never change for the same sweep): the cartesian
// product of the swept keys in the order they were given, the LAST key varying fastest, and the
// trials innermost:  index = ((i_0 * n_1 + i_1) * n_2 + i_2 ...) * trials + trial.
// Seeds: cell seed = base seed + trial. Every cell with the same trial index gets the same seed,
// so sensors/planners/parameters are compared on the same random trials.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace augplan::sweep {

/// A bad sweep argument or sweep file; what() names the argument (or file:line).
class GridError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One swept key: `key` is the override's left-hand side as written (with a leading + or ++ if
/// any), `values` the right-hand sides as YAML flow text.
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

struct Grid {
  std::filesystem::path pipeline;       // absolute
  std::vector<std::string> fixed;       // overrides applied to every cell, before the axes
  std::vector<Axis> axes;               // at least two values each
  int trials = 1;
  std::int64_t seed = 0;                // base seed
  bool seed_given = false;              // false: the base seed is the pipeline's own seed
};

struct Cell {
  int index = 0;
  int trial = 0;
  std::int64_t seed = 0;
  std::vector<std::string> values;      // one per axis, in axis order
  /// The overrides that make this cell: fixed ones, then `key=value` per axis, then `++seed=S`.
  std::vector<std::string> overrides(const Grid& grid) const;
};

/// Splits `text` at commas that are outside [...], {...}, (...) and quotes. Throws
/// std::invalid_argument (unbalanced brackets, unterminated quote, empty element).
std::vector<std::string> split_top_level(const std::string& text);

/// Parses command-line overrides (`arg_offset` = 1-based position of the first one, for
/// messages). With `multirun`, a value with top-level commas becomes an axis; without it, such
/// a value is an error that suggests -m. Single values are fixed overrides.
void add_cli_arguments(Grid& grid, const std::vector<std::string>& args, bool multirun, int arg_offset = 1);

/// Reads a sweep YAML:
///   pipeline: path        (relative to the sweep file)
///   grid: {key: [v1, v2, ...], ...}   (a scalar value = one fixed value)
///   trials: N             (default 1)
///   seed: S               (default: the pipeline's seed)
///   overrides: [k=v, ...] (fixed)
/// Unknown keys and bad values are GridError "file:line:col: ...".
Grid load_sweep_file(const std::filesystem::path& file);

/// The base seed when none was given: the pipeline's `seed` after the fixed overrides.
/// Throws GridError when `seed` is set by an axis or fixed override (use --seed/--trials).
void resolve_seed(Grid& grid);

/// Cells a sweep may have without an explicit --max-cells (a typo in a range() should not
/// create a million folders or jobs).
constexpr long long kDefaultMaxCells = 100'000;

/// Number of cells (grid points x trials) without building them; GridError past 10^7.
long long cell_count(const Grid& grid);

/// All cells in expansion order. Throws GridError when there are none, more than `max_cells`
/// (saying how to allow them) or more than 10^7.
std::vector<Cell> expand(const Grid& grid, long long max_cells = kDefaultMaxCells);

}  // namespace augplan::sweep
