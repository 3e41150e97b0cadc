// augplan SDK — typed port handles: a port's name and message type written once, used in the
// StageSpec and in process().
//
//   constexpr augplan::Input<augplan::RgbImage> kRgb{"rgb"};
//   constexpr augplan::Output<augplan::DepthImage> kDepthOut{"depth"};
//   spec.inputs.push_back(kRgb.declare("colour image"));   // or kRgb.optional(...) / .latched(...)
//   spec.outputs.push_back(kDepthOut.declare("sparse depth"));
//   ...
//   void process(Io& io) override {
//     auto rgb = kRgb(io);                                   // std::shared_ptr<const RgbImage>
//     kDepthOut.emit(io, std::move(depth));                  // any shared_ptr<T> or <const T>
//   }
//
// A handle is a name and a type, nothing more: it is constexpr, costs nothing to copy, and the
// same handle declared and used cannot disagree on either. `AnyInput` / `AnyOutput` carry the
// name only, for ports whose type the graph decides (kAnyType).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "augplan/message.hpp"
#include "augplan/stage.hpp"

namespace augplan {

/// An input port of message type T.
template <typename T>
class Input {
 public:
  constexpr explicit Input(std::string_view name) : name_(name) {}
  constexpr std::string_view name() const { return name_; }

  /// Spec entries: required (the stage runs only when a packet is there), optional, latched
  /// (sample-and-hold across ticks; required unless `required` is false).
  InputSpec declare(std::string doc) const { return {std::string(name_), std::string(T::kTypeName), true, false, std::move(doc), message_layout<T>()}; }
  InputSpec optional(std::string doc) const { return {std::string(name_), std::string(T::kTypeName), false, false, std::move(doc), message_layout<T>()}; }
  InputSpec latched(std::string doc, bool required = true) const {
    return {std::string(name_), std::string(T::kTypeName), required, true, std::move(doc), message_layout<T>()};
  }

  /// This call's packet, or nullptr.
  std::shared_ptr<const T> operator()(const Io& io) const { return io.input<T>(name_); }
  /// True when the packet was produced in this tick.
  bool fresh(const Io& io) const { return io.fresh(name_); }

 private:
  std::string_view name_;
};

/// An output port of message type T.
template <typename T>
class Output {
 public:
  constexpr explicit Output(std::string_view name) : name_(name) {}
  constexpr std::string_view name() const { return name_; }

  OutputSpec declare(std::string doc) const {
    return {std::string(name_), std::string(T::kTypeName), std::move(doc), message_layout<T>()};
  }

  /// Emits `msg` (at most once per tick); the message must not be modified afterwards.
  template <typename M>
  void emit(Io& io, std::shared_ptr<M> msg) const {
    static_assert(std::is_base_of_v<T, std::remove_const_t<M>>, "emit: message type does not match the port");
    io.emit<T>(name_, std::shared_ptr<const T>(std::move(msg)));
  }

 private:
  std::string_view name_;
};

/// An input port whose type the graph decides (kAnyType): read as the Message base.
class AnyInput {
 public:
  constexpr explicit AnyInput(std::string_view name) : name_(name) {}
  constexpr std::string_view name() const { return name_; }
  InputSpec declare(std::string doc) const { return {std::string(name_), std::string(kAnyType), true, false, std::move(doc), {}}; }
  InputSpec optional(std::string doc) const { return {std::string(name_), std::string(kAnyType), false, false, std::move(doc), {}}; }
  std::shared_ptr<const Message> operator()(const Io& io) const { return io.input<Message>(name_); }
  bool fresh(const Io& io) const { return io.fresh(name_); }

 private:
  std::string_view name_;
};

/// An output port whose type the stage's check hook sets (kAnyType).
class AnyOutput {
 public:
  constexpr explicit AnyOutput(std::string_view name) : name_(name) {}
  constexpr std::string_view name() const { return name_; }
  OutputSpec declare(std::string doc) const { return {std::string(name_), std::string(kAnyType), std::move(doc), {}}; }
  void emit(Io& io, std::shared_ptr<const Message> msg) const { io.emit<Message>(name_, std::move(msg)); }

 private:
  std::string_view name_;
};

}  // namespace augplan
