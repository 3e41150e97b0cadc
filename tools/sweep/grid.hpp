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

#include "augplan/runtime/diagnostics.hpp"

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
  /// Where each value was given (sweep file line, command-line argument), for messages; may be
  /// empty (a grid read back from sweep.json).
  std::vector<Location> where = {};
};

struct Grid {
  std::filesystem::path pipeline;       // absolute
  std::vector<std::string> fixed;       // overrides applied to every cell, before the axes
  std::vector<Location> fixed_where;    // where each fixed override was given, as Axis::where
  std::vector<Axis> axes;               // at least two values each
  int trials = 1;
  std::int64_t seed = 0;                // base seed
  bool seed_given = false;              // false: the base seed is the pipeline's own seed
  Location seed_where;                  // the sweep file's `seed:`, if any
};

struct Cell {
  int index = 0;
  int trial = 0;
  std::int64_t seed = 0;
  std::vector<std::string> values;      // one per axis, in axis order
  /// The overrides that make this cell: fixed ones, then `key=value` per axis, then `++seed=S`.
  std::vector<std::string> overrides(const Grid& grid) const;
  /// Where each of overrides() was given (Location{} when not known), so that an error the
  /// loader reports at "<command line> (argument k)" can name the sweep file's line instead.
  std::vector<Location> origins(const Grid& grid) const;
};

/// Splits `text` at commas that are outside [...], {...}, (...) and quotes. Throws
/// std::invalid_argument (unbalanced brackets, unterminated quote, empty element).
std::vector<std::string> split_top_level(const std::string& text);

/// Cells a sweep may have without an explicit --max-cells (a typo in a range() should not
/// create a million folders or jobs).
constexpr long long kDefaultMaxCells = 100'000;

/// Parses command-line overrides (`arg_offset` = 1-based position of the first one, for
/// messages). With `multirun`, a value with top-level commas becomes an axis; without it, such
/// a value is an error that suggests -m. Single values are fixed overrides. An axis of more
/// than `max_cells` values is refused before its values are checked.
void add_cli_arguments(Grid& grid, const std::vector<std::string>& args, bool multirun, int arg_offset = 1,
                       long long max_cells = kDefaultMaxCells);

/// Reads a sweep YAML:
///   pipeline: path        (relative to the sweep file)
///   grid: {key: [v1, v2, ...], ...}   (a scalar value = one fixed value)
///   trials: N             (default 1)
///   seed: S               (default: the pipeline's seed)
///   overrides: [k=v, ...] (fixed)
/// Unknown keys and bad values are GridError "file:line:col: ...".
Grid load_sweep_file(const std::filesystem::path& file, long long max_cells = kDefaultMaxCells);

/// The base seed when none was given: the pipeline's `seed` after the fixed overrides.
/// Throws GridError when `seed` is set by an axis or fixed override (use --seed/--trials).
void resolve_seed(Grid& grid);

/// Number of cells (grid points x trials) without building them; GridError past 10^7, or when
/// base seed + trials - 1 does not fit a 64-bit seed.
long long cell_count(const Grid& grid);

/// All cells in expansion order. Throws GridError when there are none, more than `max_cells`
/// (saying how to allow them) or more than 10^7.
std::vector<Cell> expand(const Grid& grid, long long max_cells = kDefaultMaxCells);

}  // namespace augplan::sweep
