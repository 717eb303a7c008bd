#include "neurohex/cpg/leg_coordination.hpp"

#include <gtest/gtest.h>

#include "neurohex/cpg/cpg.hpp"

namespace neurohex::cpg {
namespace {

TEST(DelayLine, ReturnsValuesPushedDStepsAgoAndTheFillBefore) {
  DelayLine<8> line(-3.0);
  EXPECT_EQ(line.at(5), -3.0);
  for (int i = 0; i < 20; ++i) line.push(i);
  EXPECT_EQ(line.at(0), 19.0);
  EXPECT_EQ(line.at(7), 12.0);
}

// Every leg's signals are the R3 premotor signals read through the model.md §2.6 delays.
TEST(LegCoordination, LegsReadR3SignalsAtTheirDelays) {
  const CpgParams params;
  Cpg cpg(params, 0.06);
  CpgInput in;
  in.mi = 0.06;
  in.heading_target_rad = 0.0;
  std::vector<CpgOutput> outs;
  for (int t = 0; t < 600; ++t) outs.push_back(cpg.step(in));
  const auto& d = params.legs;
  const auto r3 = static_cast<std::size_t>(leg_index(Leg::R3));
  const auto l3 = static_cast<std::size_t>(leg_index(Leg::L3));
  for (const Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg_index(leg));
    const std::size_t ref = is_left(leg) ? l3 : r3;
    const int base_ctr = d.ctr_delay[ref];
    const int base_tc = d.tc_delay[ref];
    for (int t = 300; t < 600; ++t) {
      const auto& now = outs[static_cast<std::size_t>(t)].legs[i];
      const auto& src_ctr =
          outs[static_cast<std::size_t>(t - (d.ctr_delay[i] - base_ctr))].legs[ref];
      const auto& src_tc = outs[static_cast<std::size_t>(t - (d.tc_delay[i] - base_tc))].legs[ref];
      ASSERT_EQ(now.ctr_unclamped, src_ctr.ctr_unclamped) << leg_name(leg) << " t " << t;
      ASSERT_EQ(now.tc, src_tc.tc) << leg_name(leg) << " t " << t;
    }
  }
  // Left hind = right hind 48 steps later (τ_L) for CTr.
  for (int t = 300; t < 600; ++t) {
    ASSERT_EQ(outs[static_cast<std::size_t>(t)].legs[l3].ctr_unclamped,
              outs[static_cast<std::size_t>(t - 48)].legs[r3].ctr_unclamped);
  }
}

TEST(LegCoordination, StanceClampsCtrAndDefinesTheEfferenceCopy) {
  Cpg cpg(CpgParams{}, 0.09);
  CpgInput in;
  in.mi = 0.09;
  std::array<double, kLegCount> previous{};
  for (int t = 0; t < 1000; ++t) {
    const CpgOutput& out = cpg.step(in);
    for (std::size_t i = 0; i < kLegCount; ++i) {
      const LegSignals& s = out.legs[i];
      EXPECT_EQ(out.stance[i], s.stance);
      EXPECT_EQ(out.efference_copy[i], s.ctr);
      if (t > 0) {
        EXPECT_EQ(s.stance, !(s.ctr_unclamped > previous[i]));
      }
      EXPECT_EQ(s.ctr, s.stance ? -1.0 : s.ctr_unclamped);
      previous[i] = s.ctr_unclamped;
    }
  }
}

TEST(LegCoordination, ExtraTcDelayShiftsOnlyTheTcLines) {
  CpgParams base;
  CpgParams delayed;
  delayed.legs.tc_extra_delay = 3;
  Cpg a(base, 0.04);
  Cpg b(delayed, 0.04);
  CpgInput in;
  in.mi = 0.04;
  std::vector<CpgOutput> oa;
  std::vector<CpgOutput> ob;
  for (int t = 0; t < 400; ++t) {
    oa.push_back(a.step(in));
    ob.push_back(b.step(in));
  }
  for (std::size_t t = 200; t < 400; ++t) {
    for (std::size_t i = 0; i < kLegCount; ++i) {
      ASSERT_EQ(ob[t].legs[i].tc, oa[t - 3].legs[i].tc);
      ASSERT_EQ(ob[t].legs[i].ctr, oa[t].legs[i].ctr);
      ASSERT_EQ(ob[t].legs[i].fti, oa[t].legs[i].fti);
    }
  }
}

}  // namespace
}  // namespace neurohex::cpg
