#include <gtest/gtest.h>

#include "../support/input_error.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

TEST(CpgParams, DefaultsValidateAndRoundTripThroughYaml) {
  CpgParams p;
  EXPECT_NO_THROW(p.validate("cpg"));
  p.legs.tc_extra_delay = 2;
  p.joints.posture = StancePosture::high();
  p.heading.enabled = false;
  const YAML::Node node = params_to_yaml(p);
  CpgParams q;
  load_params(node, "test.yaml", q);
  EXPECT_EQ(q.legs.tc_extra_delay, 2);
  EXPECT_EQ(q.joints.posture.ctr_offset_deg, p.joints.posture.ctr_offset_deg);
  EXPECT_EQ(q.joints.posture.fti_offset_deg, p.joints.posture.fti_offset_deg);
  EXPECT_FALSE(q.heading.enabled);
  EXPECT_EQ(q.legs.ctr_delay, p.legs.ctr_delay);
}

TEST(CpgParams, ValidateNamesTheBadKey) {
  auto message = [](const CpgParams& p) {
    return test::input_error_of([&] { p.validate("cpg"); }, "no error");
  };
  CpgParams p;
  p.legs.ctr_delay[3] = 500;
  EXPECT_NE(message(p).find("ctr_delay.L1"), std::string::npos) << message(p);
  CpgParams q;
  q.legs.tc_extra_delay = -1;
  EXPECT_NE(message(q).find("tc_extra_delay"), std::string::npos) << message(q);
  CpgParams r;
  r.pcpg.threshold = 1.5;
  EXPECT_NE(message(r).find("cpg.pcpg"), std::string::npos) << message(r);
  CpgParams s;
  s.joints.limits.fti_deg = {-20.0, -130.0};
  EXPECT_NE(message(s).find("fti_deg"), std::string::npos) << message(s);
}

TEST(CpgParams, UnknownYamlKeyIsAnError) {
  CpgParams p;
  const YAML::Node node = YAML::Load("legs: {tc_extra_dealy: 2}");
  EXPECT_THROW(load_params(node, "test.yaml", p), InputError);
}

}  // namespace
}  // namespace neurohex::cpg
