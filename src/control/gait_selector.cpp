#include "neurohex/control/gait_selector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "neurohex/core/validate.hpp"

namespace neurohex::control {

namespace {

constexpr std::array<std::pair<Behaviour, std::string_view>, 3> kBehaviourNames = {
    {{Behaviour::Cruise, "cruise"}, {Behaviour::Gap, "gap"}, {Behaviour::Climb, "climb"}}};
constexpr int kMaxHoldSteps = 100'000;
constexpr double kMaxPitchDeg = 90.0;
constexpr double kMaxDrive = 500.0;  // A_max of the error integrators

double to_deg(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

bool sees_riser(const GaitSelectorParams& p, const GaitSelectorInput& in) {
  return std::ranges::max(in.range) >= p.range_enter;
}

// Both front legs lost ground in stance while the body pitches nose-down: the front of the
// body sinks into an edge across the path. On uneven ground the front legs also lose ground
// together now and then, but the body stays within a few degrees of level there.
bool front_dropped(const GaitSelectorParams& p, const GaitSelectorInput& in, double pitch_deg) {
  double front = 1e9;
  for (const Leg leg : kAllLegs) {
    if (is_front(leg))
      front = std::min(front, in.drive_prev[static_cast<std::size_t>(leg_index(leg))]);
  }
  return front >= p.gap_enter && pitch_deg < -p.gap_pitch_deg;
}

// No leg lost ground in its last stance: the robot stands on firm ground in front of whatever
// the rays see. Walking over a gap, the body pitches nose-down and back while the middle legs
// cross it, and the rays, tilted further down, read the ground beyond as a riser (mixed,
// seed 3: the climb mode entered there, turned the robot along the gap and stuck).
bool legs_on_ground(const GaitSelectorParams& p, const GaitSelectorInput& in) {
  return std::ranges::max(in.drive_prev) < p.gap_enter;
}

bool legs_quiet(const GaitSelectorParams& p, const GaitSelectorInput& in) {
  return std::ranges::max(in.drive_prev) < p.quiet_drive;
}

GaitSelectorOutput switch_to(GaitSelectorState& s, Behaviour b, SelectorCause cause) {
  s.behaviour = b;
  s.enter_climb_count = s.enter_gap_count = s.quiet_count = 0;
  GaitSelectorOutput out;
  out.behaviour = b;
  out.changed = true;
  out.cause = cause;
  return out;
}

}  // namespace

std::span<const std::pair<Behaviour, std::string_view>> enum_names(Behaviour) {
  return kBehaviourNames;
}

std::string_view behaviour_name(Behaviour b) {
  for (const auto& [k, n] : kBehaviourNames) {
    if (k == b) return n;
  }
  return "?";
}

std::string_view cause_name(SelectorCause c) {
  switch (c) {
    case SelectorCause::None:
      return "none";
    case SelectorCause::Range:
      return "range";
    case SelectorCause::Pitch:
      return "pitch";
    case SelectorCause::FrontDrive:
      return "front_drive";
    case SelectorCause::Quiet:
      return "quiet";
  }
  return "?";
}

void GaitSelectorParams::validate(const std::string& where) const {
  require_in(where, "range_enter", range_enter, 0.0, 1.0, Bounds::OpenLow);
  require_in(where, "range_exit", range_exit, 0.0, range_enter);
  require_in(where, "pitch_enter_deg", pitch_enter_deg, 0.0, kMaxPitchDeg, Bounds::OpenLow);
  require_in(where, "pitch_level_deg", pitch_level_deg, 0.0, pitch_enter_deg, Bounds::OpenLow);
  require_in(where, "gap_enter", gap_enter, 0.0, kMaxDrive, Bounds::OpenLow);
  require_in(where, "gap_pitch_deg", gap_pitch_deg, 0.0, kMaxPitchDeg);
  require_in(where, "quiet_drive", quiet_drive, 0.0, gap_enter, Bounds::OpenLow);
  require_in(where, "confirm_steps", confirm_steps, 1, kMaxHoldSteps);
  require_in(where, "climb_hold_steps", climb_hold_steps, 1, kMaxHoldSteps);
  require_in(where, "gap_hold_steps", gap_hold_steps, 1, kMaxHoldSteps);
}

cpg::Gait behaviour_gait(const GaitSelectorParams& p, Behaviour b) {
  switch (b) {
    case Behaviour::Gap:
      return p.gap_gait;
    case Behaviour::Climb:
      return p.climb_gait;
    case Behaviour::Cruise:
      break;
  }
  return p.cruise_gait;
}

GaitSelectorOutput gait_selector_step(const GaitSelectorParams& p, GaitSelectorState& s,
                                      const GaitSelectorInput& in) {
  const double pitch_deg = to_deg(in.pitch_rad);
  // A riser ahead of a level or nose-up body (nose-down, the rays see the far side of a dip)
  // that stands on firm ground (else the rays may look across a gap).
  const bool riser = sees_riser(p, in) && pitch_deg > -p.pitch_level_deg && legs_on_ground(p, in);
  const bool nose_up = pitch_deg > p.pitch_enter_deg;
  // Climbing has priority: a riser ahead or a nose-up body, from cruise or from the gap mode.
  s.enter_climb_count = (riser || nose_up) ? s.enter_climb_count + 1 : 0;
  const bool gap_cond = front_dropped(p, in, pitch_deg);
  s.enter_gap_count = gap_cond ? s.enter_gap_count + 1 : 0;
  GaitSelectorOutput out;
  if (s.behaviour != Behaviour::Climb && s.enter_climb_count >= p.confirm_steps) {
    out = switch_to(s, Behaviour::Climb, riser ? SelectorCause::Range : SelectorCause::Pitch);
  } else if (s.behaviour == Behaviour::Cruise && s.enter_gap_count >= p.confirm_steps) {
    out = switch_to(s, Behaviour::Gap, SelectorCause::FrontDrive);
  } else if (s.behaviour == Behaviour::Climb) {
    const bool done =
        std::ranges::max(in.range) < p.range_exit && std::abs(pitch_deg) < p.pitch_level_deg;
    s.quiet_count = done ? s.quiet_count + 1 : 0;
    if (s.quiet_count >= p.climb_hold_steps) {
      out = switch_to(s, Behaviour::Cruise, SelectorCause::Quiet);
    }
  } else if (s.behaviour == Behaviour::Gap) {
    s.quiet_count = legs_quiet(p, in) ? s.quiet_count + 1 : 0;
    if (s.quiet_count >= p.gap_hold_steps) {
      out = switch_to(s, Behaviour::Cruise, SelectorCause::Quiet);
    }
  }
  out.behaviour = s.behaviour;
  out.gait = behaviour_gait(p, s.behaviour);
  out.backbone = s.behaviour == Behaviour::Gap     ? BackboneMode::Gap
                 : s.behaviour == Behaviour::Climb ? BackboneMode::Climb
                                                   : BackboneMode::None;
  return out;
}

GaitSelectorInput selector_input(const SensorFrame& frame, const ControllerTelemetry& t) {
  GaitSelectorInput in;
  in.range = frame.range;
  in.pitch_rad = std::isfinite(frame.pitch_rad) ? frame.pitch_rad : 0.0;
  for (std::size_t i = 0; i < kLegCount; ++i) {
    in.drive_prev[i] = t.legs[i].drive_prev;
    in.elevation[i] = t.legs[i].elevation;
  }
  for (auto& r : in.range) r = std::isfinite(r) ? r : 0.0;
  return in;
}

}  // namespace neurohex::control
