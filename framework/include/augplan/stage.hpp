// augplan — the stage contract: ports, parameters, and the Stage base class.
//
// A stage type is described by a StageSpec (static contract, checked before anything runs)
// and implemented by a subclass of Stage created once per graph node.
//
// Threading: process() of one stage instance is never called concurrently with itself, but
// different stages may run at the same time on different threads. A stage must not share
// mutable state with other stages except through messages.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "augplan/message.hpp"
#include "augplan/params.hpp"
#include "augplan/rng.hpp"

namespace spdlog {
class logger;
}

namespace augplan {

struct Metrics;

/// An input port. `required`: the stage only runs when a value is available.
/// `latched`: the port holds the most recent packet from any earlier or current tick
/// (sample-and-hold), e.g. a world handle emitted once; non-latched inputs see only packets
/// produced in the current tick, and a fresh packet on any of them triggers the stage.
/// `layout`: the fingerprint message_layout<T>() of the port's type as the declaring library
/// was compiled (empty for kAnyType); the plugin registry refuses one type name with two layouts.
struct InputSpec {
  std::string name;
  std::string type;  // message type name or kAnyType
  bool required = true;
  bool latched = false;
  std::string doc;
  std::string layout;
};

struct OutputSpec {
  std::string name;
  std::string type;  // message type name; kAnyType when decided by the check hook
  std::string doc;
  std::string layout;
};

/// Port types seen by a stage's check hook: the type connected to each input, and the type
/// of each output (writable, for outputs declared with kAnyType).
struct PortTypes {
  std::map<std::string, std::string, std::less<>> inputs;
  std::map<std::string, std::string, std::less<>> outputs;
};

class Stage;
class StageContext;

/// The static contract of a stage type.
struct StageSpec {
  std::string type;  // "family.name", e.g. "map.tsdf"
  std::string doc;   // one paragraph
  std::vector<InputSpec> inputs;
  std::vector<OutputSpec> outputs;
  std::vector<ParamSpec> params;
  /// Optional validation beyond the schema, run at graph-build time (before anything runs):
  /// may throw ParamError (bad file, inconsistent values) or std::invalid_argument (bad port
  /// types); may set the type of kAnyType outputs.
  std::function<void(const Params&, PortTypes&)> check;
  /// Creates the stage; called once per graph node before the first tick.
  std::function<std::unique_ptr<Stage>(StageContext&)> create;
  /// Keeps the run alive until this stage ends its stream, like an input-less source, even when
  /// it has (latched or back-edge) inputs — e.g. a mission that waits for its vehicle.
  bool drives_run = false;

  template <typename S>
  static StageSpec of(std::string type, std::string doc) {
    StageSpec s;
    s.type = std::move(type);
    s.doc = std::move(doc);
    s.create = [](StageContext& ctx) -> std::unique_ptr<Stage> {
      return std::make_unique<S>(ctx);
    };
    return s;
  }
  template <typename T>
  StageSpec& input(std::string name, std::string doc) {
    inputs.push_back({std::move(name), std::string(T::kTypeName), true, false, std::move(doc), message_layout<T>()});
    return *this;
  }
  template <typename T>
  StageSpec& optional_input(std::string name, std::string doc) {
    inputs.push_back({std::move(name), std::string(T::kTypeName), false, false, std::move(doc), message_layout<T>()});
    return *this;
  }
  template <typename T>
  StageSpec& latched_input(std::string name, std::string doc, bool required = true) {
    inputs.push_back({std::move(name), std::string(T::kTypeName), required, true, std::move(doc), message_layout<T>()});
    return *this;
  }
  StageSpec& any_input(std::string name, std::string doc) {
    inputs.push_back({std::move(name), std::string(kAnyType), true, false, std::move(doc), {}});
    return *this;
  }
  template <typename T>
  StageSpec& output(std::string name, std::string doc) {
    outputs.push_back({std::move(name), std::string(T::kTypeName), std::move(doc), message_layout<T>()});
    return *this;
  }
  StageSpec& any_output(std::string name, std::string doc) {
    outputs.push_back({std::move(name), std::string(kAnyType), std::move(doc), {}});
    return *this;
  }
  StageSpec& param(ParamSpec p) {
    params.push_back(std::move(p));
    return *this;
  }
  /// Adds a check; checks run in the order added (add_params() adds the parameter struct's).
  StageSpec& checked_by(std::function<void(const Params&, PortTypes&)> fn) {
    if (check) {
      check = [first = std::move(check), then = std::move(fn)](const Params& p, PortTypes& t) {
        first(p, t);
        then(p, t);
      };
    } else {
      check = std::move(fn);
    }
    return *this;
  }
  StageSpec& drives_the_run() {
    drives_run = true;
    return *this;
  }
};

/// What a stage instance knows about itself. Owned by the runtime; outlives the Stage.
class StageContext {
 public:
  virtual ~StageContext();
  virtual const std::string& name() const = 0;  // graph node name
  virtual const std::string& type() const = 0;
  virtual const Params& params() const = 0;
  /// This stage's generator, seeded from (graph seed, stage name).
  virtual Rng& rng() = 0;
  virtual std::uint64_t seed() const = 0;
  /// Logger named after the stage.
  virtual spdlog::logger& log() const = 0;
  /// Clock period (s).
  virtual double dt() const = 0;
  /// Connected type of each input / resolved type of each output.
  virtual const PortTypes& port_types() const = 0;
  /// Adds a record to the run's metrics file (for end-of-run summaries from finish()).
  virtual void report(const Metrics& record) = 0;
};

/// Per-call access to inputs and outputs.
class Io {
 public:
  virtual ~Io();
  /// Tick index (0-based) and simulated time (s) of this call.
  virtual std::int64_t tick() const = 0;
  virtual double time() const = 0;

  /// The packet on `port` for this call, or nullptr when there is none. Throws
  /// std::logic_error for an undeclared port or when T does not match the packet's type.
  template <typename T>
  std::shared_ptr<const T> input(std::string_view port) const {
    auto msg = input_message(port);
    if (!msg) return nullptr;
    if constexpr (std::is_same_v<T, Message>) {
      return msg;
    } else {
      auto typed = message_cast<T>(msg);
      if (!typed) throw_type_mismatch(port, T::kTypeName, msg->type_name());
      return typed;
    }
  }
  /// True when `port` received a packet produced in this tick.
  virtual bool fresh(std::string_view port) const = 0;

  /// Emits `msg` on output `port` (at most once per port and tick). The message must not be
  /// modified afterwards.
  template <typename T>
  void emit(std::string_view port, std::shared_ptr<const T> msg) {
    emit_message(port, std::move(msg));
  }
  /// A new message stamped with this call's time, to fill and emit.
  template <typename T>
  std::shared_ptr<T> make() const {
    auto m = std::make_shared<T>();
    m->stamp = time();
    return m;
  }
  /// A source stage says it has no more data; it will not be called again. The run ends when
  /// every source has ended (or at the clock's limit, or on request_stop()).
  virtual void end_of_stream() = 0;
  /// Ends the whole run after this tick (e.g. a mission reached its last goal).
  virtual void request_stop(std::string_view reason) = 0;

 protected:
  virtual std::shared_ptr<const Message> input_message(std::string_view port) const = 0;
  virtual void emit_message(std::string_view port, std::shared_ptr<const Message> msg) = 0;
  [[noreturn]] static void throw_type_mismatch(std::string_view port, std::string_view wanted,
                                               std::string_view got);
};

/// Base class of every stage implementation. Construct from the StageContext; throw
/// ParamError (or std::runtime_error) for failures that only show at construction.
class Stage {
 public:
  virtual ~Stage();
  /// Called on every tick the stage is scheduled and its inputs are ready.
  virtual void process(Io& io) = 0;
  /// Called once after the last tick, in topological order (flush files, report summaries).
  virtual void finish() {}
};

}  // namespace augplan
