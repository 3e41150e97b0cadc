// augplan SDK — parameters declared once, bound to the members of an option struct.
//
// The option struct (suffix `Params`) is the single source of names' defaults: its member
// initialisers. A ParamSet binds each member once, with its YAML name, unit, range, choices and
// doc; from it come the stage's ParamSpecs (defaults read from a default-constructed struct) and
// the filled struct at construction:
//
//   struct GradientParams {
//     double phi = 0.25;
//     int blur_kernel = 0;
//     void validate() const;           // optional: cross-field rules, throws ParamError
//   };
//   const augplan::ParamSet<GradientParams>& gradient_params() {
//     static const augplan::ParamSet<GradientParams> set = augplan::ParamSet<GradientParams>()
//         .bind("phi", &GradientParams::phi).range(0, 1).describe("fraction of pixels kept")
//         .bind("blur_kernel", &GradientParams::blur_kernel).range(0, 31).in("px");
//     return set;
//   }
//   augplan::add_params(spec, gradient_params());              // in the StageSpec
//   GradientParams p = gradient_params().read(ctx.params());   // in the stage's constructor
//
// Member types and their YAML types: bool; int, std::int64_t, std::size_t (int, range-checked
// into the member's type); double, float; std::string (string, or a path with `.as_path()` /
// `.as_output_path()`); std::vector<double | std::int64_t | int | std::string>; DoubleMatrix;
// Eigen::Vector3d (list of 3 numbers); std::optional<T> of any of these (an optional parameter
// without default: absent stays std::nullopt). An enum member binds with `bind_choice` and a
// name table; a nested struct shared by several stages binds with
// `include(&P::mount, mount_params())`; a library's option struct held whole in P binds member
// by member through a path (`bind("v_max", &P::planner, &PlannerOptions::v_max)`), with
// `scaled()` where its units differ from the parameter's (radians under a name in degrees).
// `read()` fills every bound member, then calls `validate()` (of included structs, then of P)
// when the struct has one; the runtime reports a ParamError from it at the file, line and key it
// names. `add_params()` runs read() in the spec's check, at graph build.
//
// The runtime has already checked types, ranges, choices and lengths against the specs before
// read() runs (graph build), so read() converts and never re-validates single fields.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <stdexcept>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "augplan/params.hpp"
#include "augplan/stage.hpp"

namespace augplan {

namespace param_set_detail {

template <typename T> struct is_optional : std::false_type {};
template <typename T> struct is_optional<std::optional<T>> : std::true_type {
  using value_type = T;
};

template <typename T>
constexpr bool is_integer_v = std::is_integral_v<T> && !std::is_same_v<T, bool>;

/// The ParamType a member of type T is declared as.
template <typename T>
ParamType type_of() {
  if constexpr (std::is_same_v<T, bool>) return ParamType::Bool;
  else if constexpr (is_integer_v<T>) return ParamType::Int;
  else if constexpr (std::is_floating_point_v<T>) return ParamType::Double;
  else if constexpr (std::is_same_v<T, std::string>) return ParamType::String;
  else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, Eigen::Vector3d>)
    return ParamType::DoubleList;
  else if constexpr (std::is_same_v<T, std::vector<std::int64_t>> || std::is_same_v<T, std::vector<int>>)
    return ParamType::IntList;
  else if constexpr (std::is_same_v<T, std::vector<std::string>>) return ParamType::StringList;
  else if constexpr (std::is_same_v<T, DoubleMatrix>) return ParamType::DoubleMatrix;
  else static_assert(sizeof(T) == 0, "ParamSet: unsupported member type");
}

/// A member value as the ParamValue the spec holds as its default.
template <typename T>
ParamValue to_value(const T& v) {
  if constexpr (std::is_same_v<T, bool>) return v;
  else if constexpr (is_integer_v<T>) return static_cast<std::int64_t>(v);
  else if constexpr (std::is_floating_point_v<T>) return static_cast<double>(v);
  else if constexpr (std::is_same_v<T, Eigen::Vector3d>) return std::vector<double>{v.x(), v.y(), v.z()};
  else if constexpr (std::is_same_v<T, std::vector<int>>)
    return std::vector<std::int64_t>(v.begin(), v.end());
  else return v;
}

/// The validated ParamValue converted into a member of type T.
template <typename T>
T from_value(const ParamValue& v, const std::string& name) {
  if constexpr (is_integer_v<T>) {
    const std::int64_t i = std::get<std::int64_t>(v);
    if (i < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
        (i > 0 && static_cast<std::uint64_t>(i) > static_cast<std::uint64_t>(std::numeric_limits<T>::max())))
      throw ParamError(name, "value " + std::to_string(i) + " does not fit this parameter's integer type");
    return static_cast<T>(i);
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(std::get<double>(v));
  } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
    const auto& l = std::get<std::vector<double>>(v);
    if (l.size() != 3) throw ParamError(name, "expected a list of 3 numbers, got " + std::to_string(l.size()));
    return Eigen::Vector3d(l[0], l[1], l[2]);
  } else if constexpr (std::is_same_v<T, std::vector<int>>) {
    std::vector<int> out;
    for (std::int64_t i : std::get<std::vector<std::int64_t>>(v)) {
      if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
        throw ParamError(name, "element " + std::to_string(i) + " does not fit a 32-bit integer");
      out.push_back(static_cast<int>(i));
    }
    return out;
  } else {
    return std::get<T>(v);
  }
}

/// The member at the end of a path of member pointers: member_at(p, &P::a, &A::b) is p.a.b.
template <typename O, typename M, typename... Ms>
decltype(auto) member_at(O& o, M member, Ms... path) {
  if constexpr (sizeof...(Ms) == 0) return (o.*member);
  else return member_at(o.*member, path...);
}

/// A member's value in its parameter's units (member * den / num), as the shortest decimal of
/// 10-17 significant digits that reads back to the member's bits (60 deg, not 59.99999999999999).
inline double in_parameter_units(double member, double num, double den) {
  const double raw = member * den / num;
  for (int digits = 10; digits <= 17; ++digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, raw);
    const double d = std::strtod(text, nullptr);
    if (d * num / den == member) return d;
  }
  return raw;
}

/// The YAML-name table of an enum member at a path (a non-deduced context: the member's type
/// comes from the path).
template <typename P, typename M, typename... Ms>
using choice_table = std::vector<std::pair<
    std::string, std::remove_cvref_t<decltype(member_at(std::declval<P&>(), std::declval<M>(), std::declval<Ms>()...))>>>;

template <typename P, typename = void> struct has_validate : std::false_type {};
template <typename P>
struct has_validate<P, std::void_t<decltype(std::declval<const P&>().validate())>> : std::true_type {};

}  // namespace param_set_detail

/// The parameters of one option struct P (default-constructible): specs with P{}'s defaults,
/// and read() that fills a P from validated Params. Build it once (a function-local static) and
/// share it; the modifiers after bind() apply to the parameter bound last.
template <typename P>
class ParamSet {
 public:
  /// Binds `member` to the parameter `name`; its type and default come from the member. More
  /// members after the first name a path into nested structs, e.g. a library's option struct
  /// held whole: `bind("v_max", &P::planner, &PlannerOptions::loco, &LocoOptions::v_max)`.
  template <typename M, typename... Ms>
  ParamSet& bind(std::string name, M member, Ms... path) {
    namespace d = param_set_detail;
    static_assert(std::is_member_object_pointer_v<M>, "ParamSet::bind: expected pointers to data members");
    using T = std::remove_cvref_t<decltype(d::member_at(std::declval<P&>(), member, path...))>;
    auto at = [member, path...](auto& p) -> auto& { return d::member_at(p, member, path...); };
    Field f;
    f.spec.name = name;
    if constexpr (d::is_optional<T>::value) {
      using V = typename d::is_optional<T>::value_type;
      f.spec.type = d::type_of<V>();
      f.spec.optional = true;
      f.get = [at](const P& p) -> std::optional<ParamValue> {
        if (!at(p).has_value()) return std::nullopt;
        return d::to_value(*at(p));
      };
      f.set = [at, name](P& p, const ParamValue& v) { at(p) = d::from_value<V>(v, name); };
    } else {
      f.spec.type = d::type_of<T>();
      f.get = [at](const P& p) -> std::optional<ParamValue> { return d::to_value(at(p)); };
      f.set = [at, name](P& p, const ParamValue& v) { at(p) = d::from_value<T>(v, name); };
    }
    f.spec.default_value = f.get(P{});
    if constexpr (std::is_same_v<T, Eigen::Vector3d> || std::is_same_v<T, std::optional<Eigen::Vector3d>>)
      f.spec.length = 3;
    if constexpr (d::is_integer_v<T> && std::is_unsigned_v<T>) f.spec.min = 0.0;
    f.is_double = std::is_same_v<T, double>;
    fields_.push_back(std::move(f));
    return *this;
  }

  /// Binds every parameter of `inner` (the option struct of a shared group, e.g. a camera
  /// mount) to the nested member `member`, under the same names. Defaults come from P's
  /// initialiser of that member; `inner`'s validate() runs on it in read(), before P's.
  template <typename Q>
  ParamSet& include(Q P::*member, const ParamSet<Q>& inner) {
    for (const auto& f : inner.fields_) {
      Field g;
      g.spec = f.spec;
      g.get = [member, get = f.get](const P& p) { return get(p.*member); };
      g.set = [member, set = f.set](P& p, const ParamValue& v) { set(p.*member, v); };
      g.is_double = f.is_double;
      if (g.spec.default_value) g.spec.default_value = g.get(P{});
      fields_.push_back(std::move(g));
    }
    for (const auto& check : inner.checks_) checks_.push_back([member, check](const P& p) { check(p.*member); });
    if constexpr (param_set_detail::has_validate<Q>::value)
      checks_.push_back([member](const P& p) { (p.*member).validate(); });
    return *this;
  }

  /// Binds an enum (or any comparable value) member through a table of YAML names: the spec
  /// lists the names as its choices, and its default is the name of P{}'s value. More members
  /// after the first name a path into nested structs, as in bind().
  template <typename M, typename... Ms>
  ParamSet& bind_choice(std::string name, param_set_detail::choice_table<P, M, Ms...> table, M member, Ms... path) {
    namespace d = param_set_detail;
    auto at = [member, path...](auto& p) -> auto& { return d::member_at(p, member, path...); };
    const P defaults{};
    Field f;
    f.spec.name = name;
    f.spec.type = ParamType::String;
    for (const auto& [key, value] : table) {
      f.spec.choices.push_back(key);
      if (value == at(defaults)) f.spec.default_value = ParamValue(key);
    }
    if (!f.spec.default_value)
      throw std::logic_error("ParamSet: the default of '" + name + "' has no name in its table");
    f.get = [at, table](const P& p) -> std::optional<ParamValue> {
      for (const auto& [k, value] : table)
        if (value == at(p)) return ParamValue(k);
      return std::nullopt;
    };
    f.set = [at, table = std::move(table)](P& p, const ParamValue& v) {
      const auto& key = std::get<std::string>(v);
      for (const auto& [k, value] : table)
        if (k == key) at(p) = value;
    };
    fields_.push_back(std::move(f));
    return *this;
  }
  /// The same for a member of P itself, table last.
  template <typename E>
  ParamSet& bind_choice(std::string name, E P::*member, std::vector<std::pair<std::string, E>> table) {
    return bind_choice(std::move(name), std::move(table), member);
  }

  // Modifiers of the parameter bound last (see ParamSpec).
  ParamSet& range(double lo, double hi) { return last(&ParamSpec::range, lo, hi); }
  ParamSet& at_least(double lo) { return last(&ParamSpec::at_least, lo); }
  ParamSet& one_of(std::vector<std::string> c) { return last(&ParamSpec::one_of, std::move(c)); }
  ParamSet& with_length(std::size_t n) { return last(&ParamSpec::with_length, n); }
  ParamSet& in(std::string unit) { return last(&ParamSpec::in, std::move(unit)); }
  ParamSet& describe(std::string doc) { return last(&ParamSpec::describe, std::move(doc)); }
  /// A double member in other units than its parameter, e.g. radians under a name in
  /// degrees: reading stores `value * num / den` (in that order, so `scaled(pi, 180)` and
  /// `scaled(pi / 180)` are distinct roundings), and the spec's default and range stay in the
  /// parameter's units (the member's default * den / num).
  ParamSet& scaled(double num, double den = 1.0) {
    current();  // throws before the first bind()
    Field& f = fields_.back();
    if (!f.is_double || num == 0.0 || den == 0.0)
      throw std::logic_error("ParamSet: scaled() needs a double member and non-zero factors ('" + f.spec.name + "')");
    const auto raw = f.get;
    f.get = [raw, num, den](const P& p) -> std::optional<ParamValue> {
      auto v = raw(p);
      if (v) v = ParamValue(param_set_detail::in_parameter_units(std::get<double>(*v), num, den));
      return v;
    };
    f.set = [set = f.set, num, den](P& p, const ParamValue& v) { set(p, ParamValue(std::get<double>(v) * num / den)); };
    if (f.spec.default_value) {
      // The runtime reads an absent parameter as its default: that must give back the bits.
      f.spec.default_value = f.get(P{});
      if (std::get<double>(*f.spec.default_value) * num / den != std::get<double>(*raw(P{})))
        throw std::logic_error("ParamSet: the default of '" + f.spec.name +
                               "' is no value in its units times the scale; initialise the member as value * num / den");
    }
    return *this;
  }
  /// A string member read as an input path (relative to the YAML file); an empty default
  /// makes it required (or absent, for a std::optional member).
  ParamSet& as_path() { return path_type(ParamType::Path); }
  /// A string member read as an output path (relative to --output-dir).
  ParamSet& as_output_path() { return path_type(ParamType::OutputPath); }
  /// The user must give it: the member's initialiser is then only what a test may construct.
  ParamSet& required() {
    current().default_value.reset();
    current().optional = false;
    return *this;
  }

  /// The declared parameters, in binding order.
  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> out;
    out.reserve(fields_.size());
    for (const Field& f : fields_) out.push_back(f.spec);
    return out;
  }

  /// A P from Params the runtime validated against specs(); then P::validate() if it exists.
  /// Absent optional parameters keep the member's initialiser (std::nullopt).
  P read(const Params& params) const {
    P p{};
    for (const Field& f : fields_)
      if (params.has(f.spec.name)) f.set(p, params.raw(f.spec.name));
    for (const auto& check : checks_) check(p);
    if constexpr (param_set_detail::has_validate<P>::value) p.validate();
    return p;
  }

 private:
  template <typename> friend class ParamSet;  // include() reads another set's fields

  struct Field {
    ParamSpec spec;
    std::function<std::optional<ParamValue>(const P&)> get;  // the member as a value (none: absent)
    std::function<void(P&, const ParamValue&)> set;
    bool is_double = false;  // a double member (scaled() applies)
  };

  ParamSpec& current() {
    if (fields_.empty()) throw std::logic_error("ParamSet: a modifier before the first bind()");
    return fields_.back().spec;
  }
  template <typename M, typename... A>
  ParamSet& last(M method, A&&... args) {
    (current().*method)(std::forward<A>(args)...);
    return *this;
  }
  ParamSet& path_type(ParamType t) {
    ParamSpec& s = current();
    if (s.type != ParamType::String) throw std::logic_error("ParamSet: '" + s.name + "' is not a string member");
    s.type = t;
    if (s.default_value && std::get<std::string>(*s.default_value).empty()) s.default_value.reset();
    return *this;
  }

  std::vector<Field> fields_;
  std::vector<std::function<void(const P&)>> checks_;  // validate() of included groups
};

/// Appends a ParamSet's parameters to a stage's spec, and a check that reads them at graph
/// build (so P::validate()'s errors come before anything runs, located at their key).
template <typename P>
StageSpec& add_params(StageSpec& spec, const ParamSet<P>& set) {
  for (ParamSpec& p : set.specs()) spec.params.push_back(std::move(p));
  return spec.checked_by([set](const Params& p, PortTypes&) { (void)set.read(p); });
}

}  // namespace augplan
