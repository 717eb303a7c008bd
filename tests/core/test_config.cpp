#include "neurohex/core/config.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "neurohex/core/fields.hpp"

namespace neurohex {
namespace {

enum class Color { Red, Green };
constexpr std::array<std::pair<Color, std::string_view>, 2> kColorNames = {
    {{Color::Red, "red"}, {Color::Green, "green"}}};
std::span<const std::pair<Color, std::string_view>> enum_names(Color) {
  return kColorNames;
}

struct Inner {
  double gain = 1.0;
  template <class V>
  void visit_fields(V& v) {
    v("gain", gain);
  }
};

struct Example {
  int size = 30;
  double leak = 0.9;
  bool on = true;
  Color color = Color::Red;
  std::array<double, 2> pair{1.0, 2.0};
  Inner inner;
  template <class V>
  void visit_fields(V& v) {
    v("size", size);
    v("leak", leak);
    v("on", on);
    v("color", color);
    v("pair", pair);
    v("inner", inner);
  }
};

TEST(Config, ReadsPresentKeysAndKeepsDefaults) {
  Example e;
  load_params(YAML::Load("size: 50\ncolor: green\ninner: {gain: 2.5}\npair: [3, 4]"), "t.yaml", e);
  EXPECT_EQ(e.size, 50);
  EXPECT_DOUBLE_EQ(e.leak, 0.9);
  EXPECT_EQ(e.color, Color::Green);
  EXPECT_DOUBLE_EQ(e.inner.gain, 2.5);
  EXPECT_DOUBLE_EQ(e.pair[1], 4.0);
}

std::string load_error(const std::string& yaml) {
  Example e;
  try {
    load_params(YAML::Load(yaml), "t.yaml", e);
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

TEST(Config, UnknownKeyNamesFileKeyAndValidKeys) {
  const auto msg = load_error("sise: 3");
  EXPECT_NE(msg.find("t.yaml"), std::string::npos);
  EXPECT_NE(msg.find("'sise'"), std::string::npos);
  EXPECT_NE(msg.find("size"), std::string::npos);
  EXPECT_NE(load_error("inner: {gian: 1}").find("t.yaml.inner"), std::string::npos);
}

TEST(Config, WrongTypesAndEnumNamesAreReported) {
  EXPECT_NE(load_error("size: abc").find("an integer"), std::string::npos);
  EXPECT_NE(load_error("color: blue").find("valid: red, green"), std::string::npos);
  EXPECT_NE(load_error("pair: [1]").find("list of 2"), std::string::npos);
}

TEST(Config, SaveThenLoadRoundTrips) {
  Example a;
  a.size = 7;
  a.color = Color::Green;
  a.inner.gain = -0.25;
  Example b;
  load_params(YAML::Load(YAML::Dump(params_to_yaml(a))), "roundtrip", b);
  EXPECT_EQ(b.size, 7);
  EXPECT_EQ(b.color, Color::Green);
  EXPECT_DOUBLE_EQ(b.inner.gain, -0.25);
}

TEST(Config, NumbersAreWrittenShortAndReadBackBitForBit) {
  Example a;
  a.leak = 0.3;
  a.pair = {0.1 + 0.2, -1.0 / 3.0};
  a.inner.gain = 6.02214076e23;
  const std::string text = YAML::Dump(params_to_yaml(a));
  EXPECT_NE(text.find("leak: 0.3\n"), std::string::npos) << text;  // not 0.29999999999999999
  EXPECT_EQ(text.find("0.2999"), std::string::npos) << text;
  Example b;
  load_params(YAML::Load(text), "numbers", b);
  EXPECT_EQ(b.leak, a.leak);
  EXPECT_EQ(b.pair, a.pair);  // 0.30000000000000004 and -0.3333333333333333 exactly
  EXPECT_EQ(b.inner.gain, a.inner.gain);
}

struct WithRetired {
  int size = 30;
  double leak = 0.9;
  NEUROHEX_FIELDS(size, leak)
  static std::span<const RetiredKey> retired_keys() {
    static constexpr std::array<RetiredKey, 1> kKeys = {{{"length", "size (neurons)"}}};
    return kKeys;
  }
};

struct OuterOfRetired {
  WithRetired inner;
  NEUROHEX_FIELDS(inner)
};

TEST(Config, FieldsMacroListsEveryFieldUnderItsName) {
  WithRetired w;
  std::vector<std::string> names;
  auto collect = [&names](std::string_view name, auto&) { names.emplace_back(name); };
  w.visit_fields(collect);
  EXPECT_EQ(names, (std::vector<std::string>{"size", "leak"}));
  load_params(YAML::Load("size: 7\nleak: 0.5"), "t.yaml", w);
  EXPECT_EQ(w.size, 7);
  EXPECT_DOUBLE_EQ(w.leak, 0.5);
  EXPECT_EQ(params_to_yaml(w)["size"].as<int>(), 7);
}

TEST(Config, RetiredKeyNamesItsReplacement) {
  WithRetired w;
  try {
    load_params(YAML::Load("length: 7"), "t.yaml", w);
    FAIL() << "a retired key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t.yaml: 'length' is a key of an earlier version; it was replaced by size (neurons)");
  }
  OuterOfRetired outer;
  try {
    load_params(YAML::Load("inner: {length: 7}"), "t.yaml", outer);
    FAIL() << "a retired nested key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml.inner: 'length' is a key of an earlier version"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace neurohex
