#include "augplan/runtime/diagnostics.hpp"

#include <algorithm>

namespace augplan {

std::string Location::str() const {
  if (file == "<command line>") return "<command line> (argument " + std::to_string(column) + ")";
  std::string s = file.empty() ? "<unknown>" : file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

namespace {

// Any value a message echoes in full (a stage's own message may quote a 1 MiB parameter): words
// longer than this are cut to kShownChars characters and "...". Paths stay whole.
constexpr std::size_t kLongWord = 256;
constexpr std::size_t kShownChars = 80;

std::string cut(const std::string& word) {
  std::size_t n = kShownChars - 3;
  while (n > 0 && (static_cast<unsigned char>(word[n]) & 0xC0) == 0x80) --n;  // not inside UTF-8
  return word.substr(0, n) + "...";
}

std::string shorten_long_words(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t space = text.find_first_of(" \n", i);
    const std::size_t end = space == std::string::npos ? text.size() : space;
    out += end - i > kLongWord ? cut(text.substr(i, end - i)) : text.substr(i, end - i);
    if (end < text.size()) out += text[end];
    i = end + 1;
  }
  return out;
}

}  // namespace

std::string Diagnostic::str() const {
  std::string s = where.str() + ": ";
  if (!stage.empty()) s += "stage '" + stage + "': ";
  if (!key.empty()) s += "key '" + key + "': ";
  return shorten_long_words(s + message);
}

namespace {
std::string join(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += (s.empty() ? "" : "\n") + d.str();
  return s;
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps of
// neighbouring characters (the commonest typo) each cost 1.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}
}  // namespace

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

// Edit distance costs |word| x |candidate|: a 5 MB value took seconds per candidate. Names
// longer than this are no typo of a known name.
constexpr std::size_t kMaxSuggestedWord = 64;

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  if (word.size() > kMaxSuggestedWord) return {};
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    if (c.size() > kMaxSuggestedWord) continue;
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // A typo: at most a third of the word wrong (and at least one edit allowed).
  const std::size_t limit = std::max<std::size_t>(1, std::max(word.size(), best.size()) / 3);
  return best_d <= limit && best_d < word.size() ? best : std::string();
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string m = closest_match(word, candidates);
  return m.empty() ? std::string() : " (did you mean '" + m + "'?)";
}

}  // namespace augplan
