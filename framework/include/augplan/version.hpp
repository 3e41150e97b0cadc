// augplan — framework and plugin ABI versions.
#pragma once

#include <cstdint>

namespace augplan {

/// Semantic version of libaugplan (the runtime and SDK).
inline constexpr const char* kFrameworkVersion = "0.1.0";

/// Plugin ABI version. A plugin built against another ABI version is refused at load time.
/// Bump whenever a public SDK type changes layout or a virtual interface changes.
inline constexpr std::uint32_t kPluginAbiVersion = 2;  // 2: MapQuery::observed_state

}  // namespace augplan
