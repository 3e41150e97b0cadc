// augplan sweep — Hydra's sweep functions in sweep values (-m arguments and sweep files), the
// grammar users know from Hydra multirun (hydra.cc, "Extended Override syntax"):
//
//   range(start, stop[, step])   Python's range, integers or floats: range(0, 42), range(0.1, 0.5, 0.1)
//   choice(a, b, ...)            the listed values (a sweep without the commas' ambiguity)
//   glob(pattern)                the key's declared choices that match an fnmatch pattern;
//   glob([p1, p2], exclude=p)    several patterns, minus those matching `exclude` (one or a list)
//
// A key's declared choices: for vars.X, the files that a pipeline include naming ${X} in its
// file name can resolve to (e.g. ../../configs/sensors/${sensor}.yaml -> every configs/sensors/*.yaml).
// Any other value, including a quoted one, is a plain value.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace augplan::sweep {

/// The values of `value` when it is a sweep function call, nullopt when it is a plain value.
/// `pipeline` serves glob's declared choices. Throws GridError prefixed with `what` (bad
/// arguments, empty results, unknown functions of Hydra's grammar that augplan does not offer,
/// a value that starts like range(/choice(/glob( but is not a complete call, a range of more
/// than `max_values` or 10^7 values: counted before any value is built).
std::optional<std::vector<std::string>> expand_sweep_function(const std::string& key, const std::string& value,
                                                              const std::filesystem::path& pipeline,
                                                              const std::string& what,
                                                              long long max_values = 10'000'000);

/// The declared choices of `key` (see above), sorted. Throws GridError when the key has none.
std::vector<std::string> declared_choices(const std::string& key, const std::filesystem::path& pipeline);

}  // namespace augplan::sweep
