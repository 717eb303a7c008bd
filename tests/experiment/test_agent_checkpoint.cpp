// Checkpoints of the built-in agents and the contact-agreement meter: restored, they continue
// bit for bit; a checkpoint that does not fit is refused with InputError and changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/input_error.hpp"
#include "neurohex/experiment/adaptive_agent.hpp"
#include "neurohex/experiment/contact_agreement.hpp"
#include "neurohex/experiment/cpg_agent.hpp"

namespace neurohex::experiment {
namespace {

using test::input_error_of;

constexpr int kBefore = 200;  ///< steps before the checkpoint
constexpr int kAfter = 200;   ///< steps compared after it
constexpr std::uint64_t kSeed = 5;
constexpr std::uint64_t kOtherSeed = 6;
constexpr long kSkipSteps = 20;           ///< the agents' NRMSE warm-up
constexpr double kYawRate = 0.002;        ///< rad per step: the heading keeper steers
constexpr double kThreshold = 0.25;       ///< contact_agreement.hpp's threshold
constexpr double kOtherThreshold = 0.75;  ///< the fresh meter's own, replaced by the restore
constexpr int kMaxLag = 4;
constexpr double kHalfLoad = 0.5;  ///< a loaded foot reads 0.5: loaded only for kThreshold

/// A synthetic robot: each foot is loaded when the agent said stance two steps ago; the body
/// turns slowly. A value: copying it copies where it is.
class Body {
 public:
  SensorFrame frame() {
    SensorFrame f;
    for (std::size_t i = 0; i < kLegCount; ++i) f.foot_contact[i] = old_[i] ? 1.0 : 0.0;
    f.yaw_rad = kYawRate * static_cast<double>(step_++);
    return f;
  }
  void commanded(const AgentReport& r) {
    old_ = last_;
    last_ = r.stance;
  }

 private:
  std::array<bool, kLegCount> last_{}, old_{};
  long step_ = 0;
};

std::vector<MotorCommand> walk(Agent& agent, Body& body, int steps) {
  std::vector<MotorCommand> out;
  for (int i = 0; i < steps; ++i) {
    out.push_back(agent.step(body.frame()));
    body.commanded(agent.report());
  }
  return out;
}

void expect_same(const std::vector<MotorCommand>& a, const std::vector<MotorCommand>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) ASSERT_EQ(a[s].target_rad, b[s].target_rad) << s;
}

CpgAgentParams tetrapod() {
  CpgAgentParams p;
  p.gait = cpg::Gait::Tetrapod;
  return p;
}

TEST(AgentCheckpoint, CpgAgentRestoredWalksOnBitForBit) {
  CpgAgent original(tetrapod());
  Body body;
  walk(original, body, kBefore);
  const CpgAgentCheckpoint saved = original.checkpoint();
  Body at_save = body;
  const auto expected = walk(original, body, kAfter);

  CpgAgent fresh{CpgAgentParams{}};  // tripod, at t = 0
  fresh.restore(saved);
  expect_same(walk(fresh, at_save, kAfter), expected);
}

TEST(AgentCheckpoint, CpgAgentRefusesAnUnknownGaitAndStaysAsItWas) {
  CpgAgent agent(tetrapod());
  Body body;
  walk(agent, body, kBefore);
  CpgAgentCheckpoint bad = agent.checkpoint();
  bad.params.gait = static_cast<cpg::Gait>(kLegCount);  // no such gait
  CpgAgent twin = agent;
  EXPECT_NE(input_error_of([&] { agent.restore(bad); }).find("gait"), std::string::npos);
  Body b2 = body;
  expect_same(walk(agent, body, kAfter), walk(twin, b2, kAfter));
}

nlohmann::json summary_of(const AdaptiveAgent& a) {
  nlohmann::json j;
  a.add_summary(j);
  return j;
}

TEST(AgentCheckpoint, AdaptiveAgentWithItsControllerRestoredKeepsItsStatistics) {
  const control::ControllerParams p;
  AdaptiveAgent original(std::make_shared<control::Controller>(p, cpg::Gait::Tetrapod, kSeed),
                         kSkipSteps);
  Body body;
  walk(original, body, kBefore);
  const AdaptiveAgentCheckpoint saved = original.checkpoint();
  const control::ControllerCheckpoint saved_controller = original.controller().checkpoint();
  Body at_save = body;
  const auto expected = walk(original, body, kAfter);

  AdaptiveAgent fresh(std::make_shared<control::Controller>(p, cpg::Gait::Tetrapod, kOtherSeed), 0);
  fresh.controller().restore(saved_controller);
  fresh.restore(saved);
  expect_same(walk(fresh, at_save, kAfter), expected);
  EXPECT_EQ(summary_of(fresh).dump(), summary_of(original).dump());

  AdaptiveAgentCheckpoint bad = saved;
  bad.steps = -1;
  const std::string before = summary_of(fresh).dump();
  EXPECT_NE(input_error_of([&] { fresh.restore(bad); }).find("steps"), std::string::npos);
  EXPECT_EQ(summary_of(fresh).dump(), before);
}

/// Agreement fractions by lag, the meter's whole result.
std::vector<double> fractions(const ContactAgreementMeter& m) {
  return m.result(kMaxLag).fraction_by_lag;
}

TEST(AgentCheckpoint, ContactAgreementMeterRestoresItsRecordAndRefusesUnevenRows) {
  ContactAgreementMeter original(kThreshold);
  CpgAgent agent(tetrapod());
  Body body;
  std::vector<std::array<double, kLegCount>> feet;
  std::vector<std::array<bool, kLegCount>> stances;
  for (int t = 0; t < kBefore + kAfter; ++t) {
    const SensorFrame f = body.frame();
    agent.step(f);
    body.commanded(agent.report());
    stances.push_back(agent.report().stance);
    feet.push_back(f.foot_contact);
    for (double& load : feet.back()) load *= kHalfLoad;  // between the two thresholds
  }
  for (int t = 0; t < kBefore; ++t) original.add(stances[t], feet[t]);
  const ContactAgreementCheckpoint saved = original.checkpoint();
  for (int t = kBefore; t < kBefore + kAfter; ++t) original.add(stances[t], feet[t]);

  ContactAgreementMeter fresh(kOtherThreshold);
  fresh.restore(saved);
  for (int t = kBefore; t < kBefore + kAfter; ++t) fresh.add(stances[t], feet[t]);
  EXPECT_EQ(fractions(fresh), fractions(original));

  ContactAgreementCheckpoint bad = saved;
  bad.contact.pop_back();
  EXPECT_NE(input_error_of([&] { fresh.restore(bad); }).find("rows"), std::string::npos);
  EXPECT_EQ(fractions(fresh), fractions(original));
  bad = saved;
  bad.threshold = std::nan("");
  EXPECT_NE(input_error_of([&] { fresh.restore(bad); }).find("threshold"), std::string::npos);
}

}  // namespace
}  // namespace neurohex::experiment
