#include "neurohex/experiment/weights_sensor_check.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "neurohex/control/weights_file.hpp"
#include "neurohex/experiment/training.hpp"

namespace neurohex::experiment {
namespace {

namespace fs = std::filesystem;

// CTest runs this file's tests in parallel processes: each gets its own folder.
fs::path test_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / "neurohex_test_weights_sensor_check" / info->name();
}

struct TrainedFile {
  fs::path dir = test_folder();
  fs::path path = dir / "w.json";
  TrainResult result;

  explicit TrainedFile(bool mean) {
    fs::create_directories(dir);
    TrainConfig c;
    c.steps_per_gait = 20;
    c.transition_steps = 0;
    c.eval_steps = 10;
    c.world.sensors.foot_force_mean = mean;
    result = train_forward_models(c, false);
    write_training_outputs(path, c, result);
  }
  ~TrainedFile() { fs::remove_all(dir); }
};

sim::SensorParams sensors(bool mean) {
  sim::SensorParams s;
  s.foot_force_mean = mean;
  return s;
}

TEST(WeightsSensorCheck, SameReadingIsQuietAnotherIsNamed) {
  const TrainedFile f(true);
  EXPECT_FALSE(weights_sensor_mismatch(f.path, sensors(true)));
  const auto w = weights_sensor_mismatch(f.path, sensors(false));
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("world.sensors.foot_force_mean"), std::string::npos) << *w;
  EXPECT_NE(w->find("neurohex train --out"), std::string::npos) << *w;
  const TrainedFile g(false);
  EXPECT_FALSE(weights_sensor_mismatch(g.path, sensors(false)));
  EXPECT_TRUE(weights_sensor_mismatch(g.path, sensors(true)));
}

TEST(WeightsSensorCheck, AFileThatDoesNotSayIsFromAnOlderVersion) {
  const TrainedFile f(true);
  std::array<const reservoir::Esn*, kLegCount> nets{};
  for (std::size_t i = 0; i < kLegCount; ++i) nets[i] = &f.result.controller->models()[i].network();
  const fs::path old = f.dir / "old.json";
  control::save_weights(old, nets, "{\"seed\": 1}");
  const auto w = weights_sensor_mismatch(old, sensors(true));
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("older neurohex"), std::string::npos) << *w;
}

TEST(WeightsSensorCheck, AMissingFileIsLeftToTheLoader) {
  EXPECT_FALSE(weights_sensor_mismatch("/nonexistent/w.json", sensors(true)));
}

}  // namespace
}  // namespace neurohex::experiment
