#include "neurohex/reservoir/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../support/input_error.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::reservoir {
namespace {

Esn trained_model() {
  Esn esn(EsnParams{}, 1, 2, 12);
  for (int t = 0; t < 400; ++t) {
    esn.step(std::sin(0.25 * t));
    esn.train(1, std::cos(0.25 * t));
  }
  esn.set_learning(false);
  return esn;
}

TEST(ModelFile, SaveLoadContinuesBitIdentically) {
  Esn a = trained_model();
  const auto path = std::filesystem::temp_directory_path() / "neurohex_model_roundtrip.json";
  save_model(path, a);
  Esn b = load_model(path);
  std::filesystem::remove(path);
  EXPECT_EQ(b.seed(), a.seed());
  EXPECT_EQ(b.outputs(), 2);
  EXPECT_EQ(b.reservoir().weights(), a.reservoir().weights());
  EXPECT_EQ(b.readout().weights(), a.readout().weights());
  ASSERT_EQ(b.readout().covariance_count(), 2);  // gated: one ρ per output
  EXPECT_EQ(b.readout().covariance(1), a.readout().covariance(1));
  EXPECT_FALSE(b.learning());
  // The saved state includes x; the median3 history restarts, so compare after it refills.
  a.reset_state();
  b.reset_state();
  for (int t = 0; t < 50; ++t) {
    a.step(std::sin(0.1 * t));
    b.step(std::sin(0.1 * t));
    EXPECT_EQ(a.predict(1), b.predict(1));
  }
}

std::string load_error(const std::string& text) {
  return test::input_error_of([&] { model_from_json(text, "m.json"); });
}

nlohmann::json good_document() {
  return nlohmann::json::parse(model_to_json(trained_model()));
}

TEST(ModelFile, SaysExactlyWhatIsWrong) {
  const std::string text = model_to_json(trained_model());
  EXPECT_NE(load_error(text.substr(0, text.size() / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(load_error("{\"format\": 3").find("m.json"), std::string::npos);

  auto doc = good_document();
  doc["version"] = 99;
  EXPECT_NE(load_error(doc.dump()).find("version"), std::string::npos);

  doc = good_document();
  doc["format"] = "something-else";
  EXPECT_NE(load_error(doc.dump()).find("format"), std::string::npos);

  doc = good_document();
  doc["weights"]["readout"][0].erase(0);
  const auto shape = load_error(doc.dump());
  EXPECT_NE(shape.find("weights.readout: row 0: has 29 values, expected 30"), std::string::npos)
      << shape;

  doc = good_document();
  doc["weights"]["weights"][3][4] = nullptr;  // what a NaN becomes in JSON
  EXPECT_NE(load_error(doc.dump()).find("weights.weights: row 3[4]: must be a finite number"),
            std::string::npos)
      << load_error(doc.dump());

  doc = good_document();
  doc["params"]["reservoir"]["leak"] = 1.5;
  EXPECT_NE(load_error(doc.dump()).find("leak = 1.5 is outside the allowed range (0, 1]"),
            std::string::npos);

  doc = good_document();
  doc["params"]["rls"].erase("forgetting");
  EXPECT_NE(load_error(doc.dump()).find("missing key 'forgetting'"), std::string::npos);

  doc = good_document();
  doc["params"]["reservoir"]["size"] = 20;
  EXPECT_NE(load_error(doc.dump()).find("expected 20"), std::string::npos);
}

TEST(ModelFile, MissingFileIsAnInputError) {
  EXPECT_THROW(load_model("/nonexistent/model.json"), InputError);
}

}  // namespace
}  // namespace neurohex::reservoir
