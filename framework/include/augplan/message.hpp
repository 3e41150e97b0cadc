// augplan — the base of every packet that travels along a graph edge.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace augplan {

/// Base class of all messages. A message is immutable once emitted: stages receive
/// std::shared_ptr<const T> and must not cast constness away. Ownership is shared by every
/// stage holding the pointer; the runtime keeps a packet alive while any input slot refers to it.
///
/// Types are matched by name (T::kTypeName), not by RTTI, so that plugins loaded with
/// RTLD_LOCAL agree on them. Two namespaces of names:
///  * the core messages of <augplan/messages.hpp> have bare names ("Pose", "DepthImage"),
///    declared with AUGPLAN_MESSAGE(Name), which accepts only those names;
///  * a plugin's message has a namespaced name "family.Name" (the family of the plugin that
///    owns its header), declared with AUGPLAN_MESSAGE_NAMED(Name, "family.Name").
/// The runtime also records each port's layout fingerprint (message_layout<T>()) and refuses
/// one name declared with two layouts by two loaded libraries.
struct Message {
  virtual ~Message();
  /// Simulated time in seconds at which the data was observed/created.
  double stamp = 0.0;
  virtual std::string_view type_name() const = 0;
};

/// The type names of the core messages (augplan/messages.hpp), the only bare names.
inline constexpr std::string_view kCoreMessageNames[] = {
    "RgbImage", "DepthImage", "LabelImage", "CameraInfo", "Pose",    "VehicleState", "PointCloud",
    "Path",     "Trajectory", "Goal",       "Metrics",    "MapHandle", "WorldHandle"};

constexpr bool is_core_message_name(std::string_view name) {
  for (std::string_view core : kCoreMessageNames)
    if (core == name) return true;
  return false;
}

/// "family.Name": a non-empty namespace (lower case, digits, '_', dots between parts), a dot,
/// then `struct_name`.
constexpr bool is_namespaced_message_name(std::string_view name, std::string_view struct_name) {
  if (name.size() <= struct_name.size() + 1) return false;
  const std::size_t dot = name.size() - struct_name.size() - 1;
  if (name[dot] != '.' || name.substr(dot + 1) != struct_name) return false;
  for (std::size_t i = 0; i < dot; ++i) {
    const char c = name[i];
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || (c == '.' && i > 0 && i + 1 < dot);
    if (!ok) return false;
  }
  return name[0] >= 'a' && name[0] <= 'z';
}

}  // namespace augplan

/// Declares the type name of a core message (<augplan/messages.hpp>). Not for plugins: their
/// messages use AUGPLAN_MESSAGE_NAMED.
#define AUGPLAN_MESSAGE(Name)                                                                      \
  static_assert(::augplan::is_core_message_name(#Name),                                            \
                "AUGPLAN_MESSAGE(" #Name "): only the core messages of <augplan/messages.hpp> have " \
                "bare names; declare a plugin's message with AUGPLAN_MESSAGE_NAMED(" #Name           \
                ", \"family." #Name "\")");                                                        \
  static constexpr std::string_view kTypeName = #Name;                                             \
  static constexpr std::uint32_t kLayoutVersion = 0;                                               \
  std::string_view type_name() const override { return kTypeName; }

/// Declares a plugin-defined message: its struct name and its namespaced type name
/// "family.Name" (the family of the plugin whose header defines it; the part after the last
/// dot is the struct name). An optional third argument is an explicit layout version: raise it
/// when the fields change without changing the size and alignment (a double for two floats),
/// so that old and new libraries are refused together (message_layout()).
///   struct CircleLap : augplan::Message {
///     AUGPLAN_MESSAGE_NAMED(CircleLap, "circle.CircleLap")     // or (..., "circle.CircleLap", 2)
///     ...
///   };
#define AUGPLAN_MESSAGE_NAMED(Name, TypeName, ...)                                                 \
  static_assert(::augplan::is_namespaced_message_name(TypeName, #Name),                            \
                "AUGPLAN_MESSAGE_NAMED(" #Name ", ...): the type name must be \"family." #Name     \
                "\" (a lower-case namespace, a dot, the struct name)");                            \
  static constexpr std::string_view kTypeName = TypeName;                                          \
  static constexpr std::uint32_t kLayoutVersion = 0 __VA_OPT__(+(__VA_ARGS__));                    \
  std::string_view type_name() const override { return kTypeName; }

namespace augplan {

/// Port type that accepts any message type (recorders, printers).
inline constexpr std::string_view kAnyType = "*";

template <typename T>
constexpr std::string_view message_type_name() {
  return T::kTypeName;
}

/// The layout fingerprint of message type T as this library was compiled: size, alignment and
/// the declared layout version, e.g. "size 48, align 8" or "size 48, align 8, version 2".
/// Recorded in every typed port's spec; the plugin registry refuses a type name whose ports
/// disagree on it across the loaded libraries (two definitions of one message).
template <typename T>
std::string message_layout() {
  std::string s = "size " + std::to_string(sizeof(T)) + ", align " + std::to_string(alignof(T));
  if constexpr (requires { T::kLayoutVersion; })
    if (T::kLayoutVersion != 0) s += ", version " + std::to_string(T::kLayoutVersion);
  return s;
}

/// A type-checked view of a generic packet: nullptr when `msg` is null or of another type.
template <typename T>
std::shared_ptr<const T> message_cast(const std::shared_ptr<const Message>& msg) {
  if (!msg || msg->type_name() != T::kTypeName) return nullptr;
  return std::static_pointer_cast<const T>(msg);
}

}  // namespace augplan
