#include "neurohex/cpg/joint_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "neurohex/core/units.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

namespace {

void require_interval(const std::string& where, std::string_view key,
                      const std::array<double, 2>& range) {
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_in(where, fmt::format("{}[0]", key), range[0], -kHuge, kHuge);
  require_in(where, fmt::format("{}[1]", key), range[1], range[0], kHuge, Bounds::OpenLow);
}

void require_leg_ranges(const std::string& where, const LegRanges& r) {
  constexpr double kHuge = std::numeric_limits<double>::max();
  for (const auto& [key, range] :
       {std::pair{"tc_deg", r.tc_deg}, {"ctr_deg", r.ctr_deg}, {"fti_deg", r.fti_deg}}) {
    require_in(where, fmt::format("{}[0]", key), range[0], -kHuge, kHuge);
    require_in(where, fmt::format("{}[1]", key), range[1], -kHuge, kHuge);
  }
}

}  // namespace

const LegRanges& WalkingRanges::at(int position) const {
  if (position == 0) return front;
  if (position == 1) return middle;
  return hind;
}

StancePosture StancePosture::high() {
  // model.md §2.7: CTr stance 20° instead of 45° (top of swing unchanged), FTi −105…−95°.
  constexpr double kCtrStanceDrop = 20.0 - 45.0;
  constexpr double kFtiRaise = -105.0 - -130.0;
  StancePosture p;
  p.ctr_offset_deg = {kCtrStanceDrop, 0.0};
  p.fti_offset_deg = {kFtiRaise, kFtiRaise};
  return p;
}

void JointMapParams::validate(std::string_view where) const {
  const std::string w(where);
  constexpr double kHuge = std::numeric_limits<double>::max();
  require_leg_ranges(fmt::format("{}.ranges.front", w), ranges.front);
  require_leg_ranges(fmt::format("{}.ranges.middle", w), ranges.middle);
  require_leg_ranges(fmt::format("{}.ranges.hind", w), ranges.hind);
  for (std::size_t i = 0; i < 2; ++i) {
    require_in(fmt::format("{}.posture", w), fmt::format("ctr_offset_deg[{}]", i),
               posture.ctr_offset_deg[i], -kHuge, kHuge);
    require_in(fmt::format("{}.posture", w), fmt::format("fti_offset_deg[{}]", i),
               posture.fti_offset_deg[i], -kHuge, kHuge);
  }
  limits.validate(fmt::format("{}.limits", w));
  require_interval(w, "tc_network", tc_network);
  require_interval(w, "ctr_network", ctr_network);
  require_interval(w, "fti_network", fti_network);
  require_in(w, "bj_normal", bj_normal, -1.0, 1.0);
  require_positive(w, "bj_range_deg", bj_range_deg);
  require_in(w, "elevation_fti", elevation_fti, fti_network[0], fti_network[1]);
}

double map_signal_rad(double signal, const std::array<double, 2>& network, double first_deg,
                      double second_deg) {
  const double clipped = std::clamp(signal, network[0], network[1]);
  const double fraction = (clipped - network[0]) / (network[1] - network[0]);
  return deg_to_rad(first_deg + fraction * (second_deg - first_deg));
}

namespace {

double clip_deg(double rad, const std::array<double, 2>& limits_deg) {
  return std::clamp(rad, deg_to_rad(limits_deg[0]), deg_to_rad(limits_deg[1]));
}

/// Maps one joint of one leg: walking range + posture offset + reflex shift, then limits.
double map_joint(double signal, const std::array<double, 2>& network,
                 const std::array<double, 2>& range_deg, const std::array<double, 2>& posture_deg,
                 const LegOffsets& offsets, LegJoint joint) {
  const auto j = static_cast<std::size_t>(joint);
  const double first = range_deg[0] + posture_deg[0] + offsets.min_shift_deg[j];
  const double second = range_deg[1] + posture_deg[1] + offsets.max_shift_deg[j];
  return map_signal_rad(signal, network, first, second);
}

void map_leg(const JointMapParams& p, Leg leg, const LegSignals& s, const LegOffsets& offsets,
             const MotorCommand& previous, MotorCommand& out) {
  const LegRanges& r = p.ranges.at(leg_position(leg));
  constexpr std::array<double, 2> kNoPosture{0.0, 0.0};
  const double ctr_signal = offsets.elevate ? p.ctr_network[1] : s.ctr;
  const double fti_signal = offsets.elevate ? p.elevation_fti : s.fti;
  const int tc = joint_index(leg, LegJoint::TC);
  const int ctr = joint_index(leg, LegJoint::CTr);
  const int fti = joint_index(leg, LegJoint::FTi);
  auto& t = out.target_rad;
  t[tc] = offsets.hold_tc
              ? previous.target_rad[tc]
              : map_joint(s.tc, p.tc_network, r.tc_deg, kNoPosture, offsets, LegJoint::TC);
  t[tc] = clip_deg(t[tc], p.limits.of_joint(tc));
  t[ctr] = clip_deg(map_joint(ctr_signal, p.ctr_network, r.ctr_deg, p.posture.ctr_offset_deg,
                              offsets, LegJoint::CTr),
                    p.limits.of_joint(ctr));
  t[fti] = clip_deg(map_joint(fti_signal, p.fti_network, r.fti_deg, p.posture.fti_offset_deg,
                              offsets, LegJoint::FTi),
                    p.limits.of_joint(fti));
}

}  // namespace

MotorCommand map_to_joints(const JointMapParams& params,
                           const std::array<LegSignals, kLegCount>& legs,
                           const std::array<LegOffsets, kLegCount>& offsets,
                           std::optional<double> bj_command, const MotorCommand& previous) {
  MotorCommand out;
  for (const Leg leg : kAllLegs) {
    const auto i = static_cast<std::size_t>(leg_index(leg));
    map_leg(params, leg, legs[i], offsets[i], previous, out);
  }
  const double bj = std::clamp(bj_command.value_or(params.bj_normal), -1.0, 1.0);
  out.target_rad[kBackboneJoint] =
      clip_deg(deg_to_rad(bj * params.bj_range_deg), params.limits.bj_deg);
  return out;
}

}  // namespace neurohex::cpg
