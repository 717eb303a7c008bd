#include "neurohex/reservoir/params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "../support/input_error.hpp"
#include "neurohex/core/config.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::reservoir {
namespace {

std::string validation_error(const EsnParams& p) {
  return test::input_error_of([&] { p.validate("cfg.yaml"); });
}

TEST(EsnParams, DefaultsAreTheSpecValuesAndValid) {
  const EsnParams p;
  EXPECT_EQ(p.reservoir.size, 30);
  EXPECT_DOUBLE_EQ(p.reservoir.spectral_radius, 0.95);
  EXPECT_DOUBLE_EQ(p.reservoir.leak, 0.9);
  EXPECT_EQ(p.reservoir.leak_convention, LeakConvention::PaperEq1);
  EXPECT_DOUBLE_EQ(p.rls.forgetting, 0.99);
  EXPECT_DOUBLE_EQ(p.rls.beta, 1e-4);
  EXPECT_EQ(validation_error(p), "");
}

TEST(EsnParams, OutOfRangeValuesNameKeyAndRange) {
  struct Case {
    void (*apply)(EsnParams&);
    std::string key;
    std::string range;
  };
  const Case cases[] = {
      {[](EsnParams& p) { p.reservoir.size = 0; }, "size", "[1, 5000]"},
      {[](EsnParams& p) { p.reservoir.size = -3; }, "size", "[1, 5000]"},
      {[](EsnParams& p) { p.reservoir.spectral_radius = 0.0; }, "spectral_radius", "(0,"},
      {[](EsnParams& p) { p.reservoir.spectral_radius = -1.0; }, "spectral_radius", "(0,"},
      {[](EsnParams& p) { p.reservoir.leak = 0.0; }, "leak", "(0, 1]"},
      {[](EsnParams& p) { p.reservoir.leak = 1.5; }, "leak", "(0, 1]"},
      {[](EsnParams& p) { p.reservoir.density = 0.0; }, "density", "(0, 1]"},
      {[](EsnParams& p) { p.reservoir.density = 2.0; }, "density", "(0, 1]"},
      {[](EsnParams& p) { p.rls.forgetting = 0.0; }, "forgetting", "[0.5, 1]"},
      {[](EsnParams& p) { p.rls.forgetting = 1.01; }, "forgetting", "[0.5, 1]"},
  };
  for (const auto& c : cases) {
    EsnParams p;
    c.apply(p);
    const auto msg = validation_error(p);
    EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.range), std::string::npos) << msg;
    EXPECT_NE(msg.find("cfg.yaml"), std::string::npos) << msg;
  }
}

TEST(EsnParams, LoadsFromYamlByName) {
  EsnParams p;
  load_params(YAML::Load("reservoir: {size: 50, leak_convention: reference_code, leak: 0.1}\n"
                         "ip: {rule: gaussian}\nreadout: {mode: paper_sum}"),
              "cfg.yaml", p);
  EXPECT_EQ(p.reservoir.size, 50);
  EXPECT_EQ(p.reservoir.leak_convention, LeakConvention::ReferenceCode);
  EXPECT_EQ(p.ip.rule, IpRule::Gaussian);
  EXPECT_EQ(p.readout.mode, ReadoutMode::PaperSum);
  EsnParams q;
  EXPECT_THROW(load_params(YAML::Load("reservoir: {leak_convention: eq1}"), "cfg.yaml", q),
               InputError);
  EXPECT_THROW(load_params(YAML::Load("reservoir: {sise: 3}"), "cfg.yaml", q), InputError);
}

TEST(EsnParams, YamlRoundTrip) {
  EsnParams a;
  a.ip.rule = IpRule::Weibull;
  a.reservoir.input_filter = InputFilter::None;
  a.rls.forgetting = 0.995;
  EsnParams b;
  load_params(YAML::Load(YAML::Dump(params_to_yaml(a))), "roundtrip", b);
  EXPECT_EQ(b.ip.rule, IpRule::Weibull);
  EXPECT_EQ(b.reservoir.input_filter, InputFilter::None);
  EXPECT_DOUBLE_EQ(b.rls.forgetting, 0.995);
}

}  // namespace
}  // namespace neurohex::reservoir
