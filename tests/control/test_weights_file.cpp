#include "neurohex/control/weights_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "neurohex/control/controller.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/reservoir/model_file.hpp"

namespace neurohex::control {
namespace {

std::array<const reservoir::Esn*, kLegCount> pointers(const Controller& c) {
  std::array<const reservoir::Esn*, kLegCount> p{};
  for (std::size_t i = 0; i < kLegCount; ++i) p[i] = &c.models()[i].network();
  return p;
}

std::string error_of(const std::string& text) {
  try {
    weights_from_json(text, "w.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class WeightsFile : public ::testing::Test {
 protected:
  ControllerParams params;
  Controller controller{params, cpg::Gait::Wave, 11};
  std::string text = weights_to_json(pointers(controller), R"({"protocol": "gated"})");
};

TEST_F(WeightsFile, RoundTripKeepsEveryWeight) {
  const auto nets = weights_from_json(text, "w.json");
  for (std::size_t i = 0; i < kLegCount; ++i) {
    EXPECT_EQ(reservoir::model_to_json(nets[i]),
              reservoir::model_to_json(controller.models()[i].network()));
  }
}

TEST_F(WeightsFile, SavedAtomicallyAndMetaIsKept) {
  const auto path = std::filesystem::temp_directory_path() / "neurohex_weights_test.json";
  save_weights(path, pointers(controller), R"({"seed": 11})");
  EXPECT_EQ(load_weights(path).size(), kLegCount);
  EXPECT_NE(weights_meta(path).find("11"), std::string::npos);
  std::filesystem::remove(path);
}

TEST_F(WeightsFile, TruncatedFileIsReported) {
  EXPECT_NE(error_of(text.substr(0, text.size() / 2)).find("truncated"), std::string::npos);
}

TEST_F(WeightsFile, WrongVersionFormatAndGaitsAreReported) {
  auto v2 = text;
  v2.replace(v2.rfind("\"version\":1"), 11, "\"version\":2");  // top level: last key
  EXPECT_NE(error_of(v2).find("unsupported version 2"), std::string::npos);
  EXPECT_NE(error_of(R"({"format": "other"})").find("not a neurohex weights"), std::string::npos);
  auto gaits = text;
  gaits.replace(gaits.find("\"caterpillar\""), 13, "\"tripod\"");
  EXPECT_NE(error_of(gaits).find("do not match"), std::string::npos);
}

TEST_F(WeightsFile, AFileOfAnOlderBuildNamesTheFix) {
  // Before tripod was trained, files held three gaits; such a file is refused with the way out.
  const std::string tripod = ",\"tripod\"]";
  const auto at = text.find(tripod);
  ASSERT_NE(at, std::string::npos);
  const std::string old = text.substr(0, at) + "]" + text.substr(at + tripod.size());
  const auto what = error_of(old);
  EXPECT_NE(what.find("[\"wave\",\"tetrapod\",\"caterpillar\"]"), std::string::npos) << what;
  EXPECT_NE(what.find("make new weights with 'neurohex train --out FILE'"), std::string::npos)
      << what;
}

TEST_F(WeightsFile, SingleReservoirModelIsNamedAsSuch) {
  const auto single = reservoir::model_to_json(controller.models()[0].network());
  EXPECT_NE(error_of(single).find("neurohex train"), std::string::npos);
}

TEST_F(WeightsFile, MissingLegAndWrongShapeAreReported) {
  auto missing = text;
  missing.replace(missing.find("\"L3\""), 4, "\"X9\"");
  EXPECT_NE(error_of(missing).find("unknown leg 'X9'"), std::string::npos);
  ControllerParams bigger;
  bigger.forward_model.esn.reservoir.size = 40;
  Controller other(bigger, cpg::Gait::Wave, 11);
  auto ptrs = pointers(controller);
  ptrs[2] = &other.models()[2].network();
  const auto loaded = weights_from_json(weights_to_json(ptrs, "{}"), "w.json");
  EXPECT_EQ(loaded[2].size(), 40);  // sizes may differ per leg; each network is self-consistent
}

}  // namespace
}  // namespace neurohex::control
