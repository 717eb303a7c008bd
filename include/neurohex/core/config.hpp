#pragma once
/// @file config.hpp
/// Loading and saving parameter structs from YAML config files, with one rule for all layers.
///
/// A Params struct opts in with a member template listing its fields once, usually written with
/// NEUROHEX_FIELDS (core/fields.hpp) when every key is its member's name:
/// @code
///   struct Params {
///     int size = 30;
///     double leak = 0.9;
///     LeakConvention convention = LeakConvention::Paper;
///     template <class V> void visit_fields(V& v) {
///       v("size", size); v("leak", leak); v("leak_convention", convention);
///     }
///   };
///   struct Simple { int size = 30; double leak = 0.9; NEUROHEX_FIELDS(size, leak) };
/// @endcode
/// Supported field types: double, int, long long, bool, std::string, std::array<double, N>,
/// std::vector<double>, and enums that provide `enum_names(E)` found by ADL, returning a
/// `std::span<const std::pair<E, std::string_view>>`. Nested Params are supported too (any type
/// with visit_fields becomes a YAML mapping).
///
/// load_params() reads the keys that are present (absent keys keep their defaults) and throws
/// InputError naming the file and key for an unknown key, a wrong type, or an unknown enum name
/// (listing the valid ones). Range checks belong in each Params' own validate().
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <concepts>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "neurohex/core/error.hpp"

namespace neurohex {

/// A key a Params struct no longer has and what replaced it. A Params struct lists its own in
/// `static std::span<const RetiredKey> retired_keys()`; loading a file that still has one fails
/// with a message naming the replacement instead of a bare "unknown key".
struct RetiredKey {
  std::string_view key;
  std::string_view replacement;
};

namespace config_detail {

/// A visitor that accepts every field, used only to detect visit_fields.
struct ProbeVisitor {
  template <class T>
  void operator()(std::string_view, T&) {}
};

template <class T>
concept HasFields = requires(T& t, ProbeVisitor& v) {
  t.visit_fields(v);
};

template <class T>
concept HasRetiredKeys = requires {
  { T::retired_keys() } -> std::convertible_to<std::span<const RetiredKey>>;
};

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  enum_names(e);
};

std::string join_names(const std::vector<std::string>& names);
[[noreturn]] void fail(std::string_view where, std::string_view key, std::string_view what);

class Reader {
 public:
  Reader(const YAML::Node& node, std::string where) : node_(node), where_(std::move(where)) {}

  template <class T>
  void operator()(std::string_view key, T& field) {
    known_.emplace_back(key);
    const YAML::Node child = node_[std::string(key)];
    if (!child) return;
    read(child, key, field);
  }

  /// Keys that get a "replaced by" message instead of "unknown key".
  void retire(std::span<const RetiredKey> keys) { retired_ = keys; }

  template <class T>
  void retire_keys_of() {
    if constexpr (HasRetiredKeys<T>) retire(T::retired_keys());
  }

  void finish() const;

 private:
  template <class T>
  void read(const YAML::Node& child, std::string_view key, T& field) {
    if constexpr (NamedEnum<T>) {
      read_enum(child, key, field);
    } else if constexpr (HasFields<T>) {
      if (!child.IsMap()) fail(where_, key, "must be a mapping");
      Reader sub(child, where_ + "." + std::string(key));
      sub.retire_keys_of<T>();
      field.visit_fields(sub);
      sub.finish();
    } else {
      read_scalar(child, key, field);
    }
  }

  template <class E>
  void read_enum(const YAML::Node& child, std::string_view key, E& field) {
    const std::string name = scalar<std::string>(child, key);
    std::vector<std::string> valid;
    for (const auto& [value, text] : enum_names(field)) {
      if (text == name) {
        field = value;
        return;
      }
      valid.emplace_back(text);
    }
    fail(where_, key, "unknown value '" + name + "'; valid: " + join_names(valid));
  }

  template <class T>
  void read_scalar(const YAML::Node& child, std::string_view key, T& field) {
    field = scalar<T>(child, key);
  }
  template <class T, std::size_t N>
  void read_scalar(const YAML::Node& child, std::string_view key, std::array<T, N>& field) {
    if (!child.IsSequence() || child.size() != N) {
      fail(where_, key, "must be a list of " + std::to_string(N) + " numbers");
    }
    for (std::size_t i = 0; i < N; ++i) field[i] = scalar<T>(child[i], key);
  }
  template <class T>
  void read_scalar(const YAML::Node& child, std::string_view key, std::vector<T>& field) {
    if (!child.IsSequence()) fail(where_, key, "must be a list");
    field.clear();
    for (const auto& item : child) field.push_back(scalar<T>(item, key));
  }

  template <class T>
  T scalar(const YAML::Node& child, std::string_view key) const {
    if (!child.IsScalar()) fail(where_, key, "must be a single value");
    try {
      return child.as<T>();
    } catch (const YAML::Exception&) {
      fail(where_, key, "cannot read '" + printable(child.Scalar()) + "' as " + type_name<T>());
    }
  }

  template <class T>
  static std::string type_name() {
    if constexpr (std::is_same_v<T, bool>) return "true/false";
    if constexpr (std::is_integral_v<T>) return "an integer";
    if constexpr (std::is_floating_point_v<T>) return "a number";
    return "text";
  }

  YAML::Node node_;
  std::string where_;
  std::vector<std::string> known_;
  std::span<const RetiredKey> retired_;
};

/// std::vector<double> and std::array<double, N>: written element by element as numbers.
template <class T>
struct IsDoubleSequence : std::false_type {};
template <>
struct IsDoubleSequence<std::vector<double>> : std::true_type {};
template <std::size_t N>
struct IsDoubleSequence<std::array<double, N>> : std::true_type {};

class Writer {
 public:
  explicit Writer(YAML::Node& node) : node_(node) {}
  template <class T>
  void operator()(std::string_view key, const T& field) {
    node_[std::string(key)] = to_node(field);
  }

 private:
  template <class T>
  static YAML::Node to_node(const T& field) {
    if constexpr (NamedEnum<T>) {
      for (const auto& [value, text] : enum_names(field)) {
        if (value == field) return YAML::Node(std::string(text));
      }
      return YAML::Node("?");
    } else if constexpr (HasFields<T>) {
      YAML::Node sub(YAML::NodeType::Map);
      Writer w(sub);
      const_cast<T&>(field).visit_fields(w);
      return sub;
    } else if constexpr (std::is_same_v<T, double>) {
      return number_node(field);
    } else if constexpr (IsDoubleSequence<T>::value) {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (const double v : field) seq.push_back(number_node(v));
      return seq;
    } else {
      return YAML::Node(field);
    }
  }
  /// The shortest text that reads back as the same double (fmt's "{}"): 0.3, not yaml-cpp's
  /// 0.29999999999999999. Not finite: yaml-cpp's own (.inf, .nan).
  static YAML::Node number_node(double v) {
    return std::isfinite(v) ? YAML::Node(fmt::format("{}", v)) : YAML::Node(v);
  }
  YAML::Node& node_;
};

}  // namespace config_detail

/// Reads params from a YAML mapping; `where` names the file and section in messages.
template <class P>
void load_params(const YAML::Node& node, const std::string& where, P& params) {
  if (!node) return;
  if (!node.IsMap()) throw InputError(where + ": must be a mapping of key: value");
  config_detail::Reader reader(node, where);
  reader.retire_keys_of<P>();
  params.visit_fields(reader);
  reader.finish();
}

/// Writes params to a YAML mapping (the resolved config saved next to every result).
template <class P>
YAML::Node params_to_yaml(const P& params) {
  YAML::Node node(YAML::NodeType::Map);
  config_detail::Writer writer(node);
  const_cast<P&>(params).visit_fields(writer);
  return node;
}

/// The text of a mapping key. Throws InputError naming `where` for a key that is a list or a
/// mapping (YAML allows `? [a, b] : 1`; configs do not).
std::string mapping_key(const YAML::Node& key, std::string_view where);

/// Parses YAML text; `source` names it in messages. Throws InputError with the line and column
/// on a syntax error (also for nesting too deep for the parser).
YAML::Node parse_yaml(std::string_view text, std::string_view source);

/// Parses a YAML file; throws InputError with the file name and line on a syntax error.
YAML::Node load_yaml_file(const std::string& path);

}  // namespace neurohex
