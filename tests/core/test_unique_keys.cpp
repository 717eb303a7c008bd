/// Duplicate mapping keys in YAML are refused with the file, line and key; aliases are events,
/// not expansions, so an alias bomb stays cheap.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>

#include "../support/input_error.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/yaml_keys.hpp"

namespace neurohex {
namespace {

std::string message_of(const std::string& text) {
  return test::input_error_of([&] { parse_yaml(text, "c.yaml"); }, "(accepted)");
}

TEST(UniqueKeys, DuplicateKeysAreRefusedWithTheirLines) {
  EXPECT_EQ(message_of("seed: 1\nseed: 2\n"),
            "c.yaml:2:1: duplicate key 'seed' (first at line 1); each key may appear once");
  EXPECT_NE(message_of("a:\n  b: 1\n  c: 2\n  b: 3\n").find("c.yaml:4:3: duplicate key 'b'"),
            std::string::npos);
  EXPECT_NE(message_of("{x: 1, x: 2}").find("duplicate key 'x'"), std::string::npos);
  EXPECT_NE(message_of("- {k: 1}\n- {k: 2, k: 3}\n").find("duplicate key 'k'"), std::string::npos);
}

TEST(UniqueKeys, SameKeysInDifferentMappingsAndListsAreFine) {
  EXPECT_NO_THROW(parse_yaml("a: {x: 1}\nb: {x: 1}\nl: [x, x, {x: 1}, {x: 2}]\n", "c.yaml"));
  EXPECT_NO_THROW(parse_yaml("[a, a]", "c.yaml"));
  EXPECT_NO_THROW(parse_yaml("", "c.yaml"));
}

TEST(UniqueKeys, ComplexKeysAndAliasesDoNotConfuseTheWalk) {
  EXPECT_NO_THROW(parse_yaml("? [a, b]\n: 1\nc: 2\n", "c.yaml"));
  EXPECT_NO_THROW(parse_yaml("base: &b {x: 1}\nother: *b\nx: 2\n", "c.yaml"));
  EXPECT_NE(message_of("base: &b {x: 1}\nother: *b\nother: 3\n").find("duplicate key 'other'"),
            std::string::npos);
}

TEST(UniqueKeys, AliasBombIsCheap) {
  constexpr int kLevels = 30;
  constexpr int kFanOut = 10;
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < kLevels; ++i) {
    text += fmt::format("a{0}: &a{0} [*a{1}", i, i - 1);
    for (int j = 1; j < kFanOut; ++j) text += fmt::format(", *a{}", i - 1);
    text += "]\n";
  }
  EXPECT_NO_THROW(require_unique_keys(text, "bomb.yaml"));  // 10^30 nodes if expanded
}

}  // namespace
}  // namespace neurohex
