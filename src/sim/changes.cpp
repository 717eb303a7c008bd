#include "neurohex/sim/changes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>

#include "neurohex/core/error.hpp"
#include "neurohex/core/units.hpp"
#include "neurohex/sim/model_loader.hpp"

namespace neurohex::sim {

namespace {

constexpr std::array<std::pair<ChangeKind, std::string_view>, 6> kKindNames{{
    {ChangeKind::FootGain, "foot-gain"},
    {ChangeKind::Payload, "payload"},
    {ChangeKind::LegShort, "leg-short"},
    {ChangeKind::LegLifted, "leg-lifted"},
    {ChangeKind::Slope, "slope"},
    {ChangeKind::SoftGround, "soft-ground"},
}};
constexpr std::string_view kKindList =
    "foot-gain:LEG:G, payload:KG[:X], leg-short:LEG:S, leg-lifted:LEG, slope:DEG, soft-ground:K";
/// solmix of a soft ground: a contact's solref is the solmix-weighted mean of its two geoms',
/// so this weight makes it the ground's (1 − 10⁻⁶ of it).
constexpr double kGroundSolmix = 1.0e6;

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == sep) {
      parts.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

[[noreturn]] void bad(std::string_view where, std::string_view spec, const std::string& why) {
  throw InputError(fmt::format("{}: change '{}': {}", where, spec, why));
}

double number(std::string_view where, std::string_view spec, std::string_view name,
              std::string_view text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v)) {
    bad(where, spec, fmt::format("{} '{}' is not a number", name, text));
  }
  return v;
}

void in_range(std::string_view where, std::string_view spec, std::string_view name, double v,
              double lo, double hi, bool open_lo, bool open_hi) {
  const bool ok = (open_lo ? v > lo : v >= lo) && (open_hi ? v < hi : v <= hi);
  if (!ok) {
    bad(where, spec,
        fmt::format("{} = {:g} is outside {}{:g}, {:g}{}", name, v, open_lo ? '(' : '[', lo, hi,
                    open_hi ? ')' : ']'));
  }
}

Leg leg_of(std::string_view where, std::string_view spec, std::string_view text) {
  Leg leg{};
  if (!parse_leg(text, leg)) {
    bad(where, spec, fmt::format("unknown leg '{}'; valid: R1, R2, R3, L1, L2, L3", text));
  }
  return leg;
}

ChangeKind kind_of(std::string_view where, std::string_view spec, std::string_view text) {
  for (const auto& [k, name] : kKindNames) {
    if (name == text) return k;
  }
  bad(where, spec, fmt::format("unknown change kind '{}'; valid: {}", text, kKindList));
}

/// Number of ':'-separated arguments after the kind: {min, max}.
std::pair<std::size_t, std::size_t> arity(ChangeKind k) {
  switch (k) {
    case ChangeKind::FootGain:
    case ChangeKind::LegShort:
      return {2, 2};
    case ChangeKind::Payload:
      return {1, 2};
    case ChangeKind::LegLifted:
    case ChangeKind::Slope:
    case ChangeKind::SoftGround:
      break;
  }
  return {1, 1};
}

void parse_arguments(std::string_view where, std::string_view spec,
                     const std::vector<std::string_view>& a, Change& c) {
  using L = ChangeLimits;
  switch (c.kind) {
    case ChangeKind::FootGain:
      c.leg = leg_of(where, spec, a[1]);
      c.value = number(where, spec, "gain G", a[2]);
      in_range(where, spec, "gain G", c.value, 0.0, L::kMaxGain, true, false);
      break;
    case ChangeKind::Payload:
      c.value = number(where, spec, "mass KG", a[1]);
      in_range(where, spec, "mass KG", c.value, 0.0, L::kMaxPayloadKg, true, false);
      if (a.size() > 2) c.offset_m = number(where, spec, "offset X", a[2]);
      break;
    case ChangeKind::LegShort:
      c.leg = leg_of(where, spec, a[1]);
      c.value = number(where, spec, "scale S", a[2]);
      in_range(where, spec, "scale S", c.value, L::kMinShort, 1.0, false, true);
      break;
    case ChangeKind::LegLifted:
      c.leg = leg_of(where, spec, a[1]);
      break;
    case ChangeKind::Slope:
      c.value = number(where, spec, "angle DEG", a[1]);
      in_range(where, spec, "angle DEG", c.value, -L::kMaxSlopeDeg, L::kMaxSlopeDeg, false, false);
      break;
    case ChangeKind::SoftGround:
      c.value = number(where, spec, "stiffness scale K", a[1]);
      in_range(where, spec, "stiffness scale K", c.value, L::kMinSoft, 1.0, false, true);
      break;
  }
}

std::string_view kind_name(ChangeKind k) {
  for (const auto& [kind, name] : kKindNames) {
    if (kind == k) return name;
  }
  return "?";
}

int require_body(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (id < 0) throw InputError(fmt::format("MuJoCo model: no body named '{}'", name));
  return id;
}

template <class T>
void copy_field(T* dst, const T* src, int count) {
  std::memcpy(dst, src, sizeof(T) * static_cast<std::size_t>(count));
}

/// Recomputes the model's derived constants (subtree masses, invweights) on a scratch data, so
/// the running data is untouched.
void set_constants(mjModel* m) {
  mjData* scratch = mj_makeData(m);
  mj_setConst(m, scratch);
  mj_deleteData(scratch);
}

/// MuJoCo 2.2's sameframe flag of a geom or site that sits at its body's inertial frame
/// (mjmodel.h: "same as body frame (1) or iframe (2)").
constexpr mjtByte kSameAsInertialFrame = 2;

/// Before a body's inertial frame moves: its geoms and sites that MuJoCo places at the
/// inertial frame (a body with one geom, like the rear segment's box) are placed by their own
/// pose in the body frame instead (geom_pos/geom_quat hold it), so they stay where they are.
/// Without this a payload turned the rear box with the inertia's principal axes.
void detach_from_inertial_frame(mjModel* m, int body) {
  m->body_sameframe[body] = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body && m->geom_sameframe[g] == kSameAsInertialFrame) {
      m->geom_sameframe[g] = 0;
    }
  }
  for (int s = 0; s < m->nsite; ++s) {
    if (m->site_bodyid[s] == body && m->site_sameframe[s] == kSameAsInertialFrame) {
      m->site_sameframe[s] = 0;
    }
  }
}

}  // namespace

std::span<const std::pair<ChangeKind, std::string_view>> enum_names(ChangeKind) {
  return kKindNames;
}

Change parse_change(std::string_view spec, std::string_view where) {
  Change c;
  c.spec = std::string(spec);
  std::string_view body = spec;
  if (const auto at = spec.find('@'); at != std::string_view::npos) {
    body = spec.substr(0, at);
    c.onset_s = number(where, spec, "onset T", spec.substr(at + 1));
    in_range(where, spec, "onset T", c.onset_s, 0.0, ChangeLimits::kMaxOnsetS, false, false);
  }
  const auto parts = split(body, ':');
  c.kind = kind_of(where, spec, parts[0]);
  const auto [lo, hi] = arity(c.kind);
  const std::size_t n = parts.size() - 1;
  if (n < lo || n > hi) {
    bad(where, spec,
        fmt::format("'{}' takes {} argument{}, got {}; forms: {}", parts[0],
                    lo == hi ? fmt::format("{}", lo) : fmt::format("{} or {}", lo, hi),
                    hi == 1 ? "" : "s", n, kKindList));
  }
  parse_arguments(where, spec, parts, c);
  return c;
}

std::vector<Change> parse_changes(const std::vector<std::string>& specs, const RobotParams& robot,
                                  TerrainKind terrain, std::string_view where) {
  std::vector<Change> out;
  const double half_rear = (robot.trunk_length_m - robot.front_length_m) / 2;
  for (const auto& s : specs) {
    Change c = parse_change(s, where);
    if (c.kind == ChangeKind::Payload) {
      in_range(where, s, "offset X", c.offset_m, -half_rear, half_rear, false, false);
    }
    if (c.kind == ChangeKind::Slope && terrain != TerrainKind::Flat) {
      bad(where, s,
          "the scenario cannot take a slope: only 'flat' can (the gap, obstacle, stairs and "
          "uneven courses are sized on level ground)");
    }
    for (const auto& o : out) {
      if (o.kind == c.kind && o.leg == c.leg) {
        bad(where, s,
            fmt::format("a second '{}' change{} (the first: '{}')", kind_name(c.kind),
                        c.leg ? fmt::format(" on {}", leg_name(*c.leg)) : "", o.spec));
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

void require_onsets_before(const std::vector<std::string>& specs, double end_s,
                           std::string_view where) {
  for (const auto& s : specs) {
    const Change c = parse_change(s, where);
    if (c.onset_s > end_s) {
      bad(where, s,
          fmt::format("onset T = {:g} s is after the run's end ({:g} s); allowed: [0, {:g}]",
                      c.onset_s, end_s, end_s));
    }
  }
}

std::string describe(const Change& c) {
  const std::string from = fmt::format("from {:g} s", c.onset_s);
  const std::string leg = c.leg ? std::string(leg_name(*c.leg)) : "";
  switch (c.kind) {
    case ChangeKind::FootGain:
      return fmt::format("foot-gain: {}'s foot sensor reads {:g} x the force, {}", leg, c.value,
                         from);
    case ChangeKind::Payload:
      return fmt::format("payload: {:g} kg on the rear segment, {:g} m ahead of its centre, {}",
                         c.value, c.offset_m, from);
    case ChangeKind::LegShort:
      return fmt::format("leg-short: {}'s tibia at {:g} x its length, {}", leg, c.value, from);
    case ChangeKind::LegLifted:
      return fmt::format("leg-lifted: {} held lifted, {}", leg, from);
    case ChangeKind::Slope:
      return fmt::format("slope: {:+g} deg along the walking direction, {}", c.value, from);
    case ChangeKind::SoftGround:
      return fmt::format("soft-ground: contact stiffness x {:g}, {}", c.value, from);
  }
  return c.spec;
}

ChangeSet::ChangeSet(const std::vector<Change>& changes, const mjModel* model,
                     const RobotParams& robot)
    : changes_(changes), applied_(changes.size(), false), robot_(robot) {
  if (!changes_.empty()) pristine_.reset(mj_copyModel(nullptr, model));
}

void ChangeSet::reset(mjModel* m) {
  std::fill(applied_.begin(), applied_.end(), false);
  if (!pristine_) return;
  const mjModel* p = pristine_.get();
  copy_field(m->body_mass, p->body_mass, m->nbody);
  copy_field(m->body_ipos, p->body_ipos, 3 * m->nbody);
  copy_field(m->body_iquat, p->body_iquat, 4 * m->nbody);
  copy_field(m->body_inertia, p->body_inertia, 3 * m->nbody);
  copy_field(m->geom_size, p->geom_size, 3 * m->ngeom);
  copy_field(m->geom_pos, p->geom_pos, 3 * m->ngeom);
  copy_field(m->geom_rbound, p->geom_rbound, m->ngeom);
  copy_field(m->geom_solref, p->geom_solref, mjNREF * m->ngeom);
  copy_field(m->geom_solmix, p->geom_solmix, m->ngeom);
  copy_field(m->site_pos, p->site_pos, 3 * m->nsite);
  copy_field(m->body_sameframe, p->body_sameframe, m->nbody);
  copy_field(m->geom_sameframe, p->geom_sameframe, m->ngeom);
  copy_field(m->site_sameframe, p->site_sameframe, m->nsite);
  copy_field(m->opt.gravity, p->opt.gravity, 3);
  set_constants(m);
}

bool ChangeSet::apply_due(mjModel* m, double time_s) {
  bool any_applied = false;
  bool body_changed = false;
  for (std::size_t i = 0; i < changes_.size(); ++i) {
    if (applied_[i] || time_s < changes_[i].onset_s) continue;
    apply(m, changes_[i]);
    applied_[i] = true;
    any_applied = true;
    const ChangeKind k = changes_[i].kind;
    body_changed |= k == ChangeKind::Payload || k == ChangeKind::LegShort;
  }
  if (body_changed) set_constants(m);
  return any_applied;
}

void ChangeSet::apply(mjModel* m, const Change& c) {
  switch (c.kind) {
    case ChangeKind::Payload:
      apply_payload(m, c);
      break;
    case ChangeKind::LegShort:
      apply_leg_short(m, c);
      break;
    case ChangeKind::Slope: {
      const double g = mju_norm3(m->opt.gravity);
      const double a = deg_to_rad(c.value);
      m->opt.gravity[0] = -g * std::sin(a);
      m->opt.gravity[1] = 0.0;
      m->opt.gravity[2] = -g * std::cos(a);
      break;
    }
    case ChangeKind::SoftGround:
      apply_soft_ground(m, c);
      break;
    case ChangeKind::FootGain:
    case ChangeKind::LegLifted:
      break;  // sensor and servo side: foot_gain(), hold()
  }
}

void ChangeSet::apply_payload(mjModel* m, const Change& c) {
  const int b = require_body(m, "rear");
  const double m0 = m->body_mass[b], mp = c.value;
  const double total = m0 + mp;
  mjtNum* com = m->body_ipos + 3 * b;
  // The payload sits at the segment's centre of mass, X m ahead (body x).
  const std::array<double, 3> at{com[0] + c.offset_m, com[1], com[2]};
  std::array<double, 3> new_com{};
  for (int k = 0; k < 3; ++k) {
    new_com[static_cast<std::size_t>(k)] =
        (m0 * com[k] + mp * at[static_cast<std::size_t>(k)]) / total;
  }
  // Inertia about the new centre, in body axes: R·diag(I)·Rᵀ + parallel-axis terms.
  mjtNum rot[9], tmp[9], inertia[9] = {0};
  mju_quat2Mat(rot, m->body_iquat + 4 * b);
  mjtNum diag[9] = {0};
  for (int k = 0; k < 3; ++k) diag[4 * k] = m->body_inertia[3 * b + k];
  mju_mulMatMat(tmp, rot, diag, 3, 3, 3);
  mju_mulMatMatT(inertia, tmp, rot, 3, 3, 3);
  auto add_point = [&](double mass, const std::array<double, 3>& p) {
    std::array<double, 3> r{};
    for (std::size_t k = 0; k < 3; ++k) r[k] = p[k] - new_com[k];
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        inertia[3 * i + j] += mass * ((i == j ? r2 : 0.0) - r[i] * r[j]);
      }
    }
  };
  add_point(m0, {com[0], com[1], com[2]});
  add_point(mp, at);
  mjtNum eigval[3], eigvec[9], quat[4];
  mju_eig3(eigval, eigvec, quat, inertia);
  detach_from_inertial_frame(m, b);
  m->body_mass[b] = total;
  for (int k = 0; k < 3; ++k) {
    com[k] = new_com[static_cast<std::size_t>(k)];
    m->body_inertia[3 * b + k] = eigval[k];
  }
  mju_copy4(m->body_iquat + 4 * b, quat);
}

void ChangeSet::apply_leg_short(mjModel* m, const Change& c) {
  const std::string name(leg_name(*c.leg));
  const int tibia = require_body(m, name + "_tibia");
  const int foot = mj_name2id(m, mjOBJ_GEOM, (name + "_foot").c_str());
  const int site = mj_name2id(m, mjOBJ_SITE, (name + "_touch").c_str());
  if (foot < 0 || site < 0) throw InputError("MuJoCo model: no foot geom or touch site of " + name);
  const double r = robot_.foot_radius_m;
  const double foot_centre = c.value * robot_.tibia_length_m - r;
  const double shaft = std::max(0.0, foot_centre - r);
  m->geom_pos[3 * foot] = foot_centre;
  m->site_pos[3 * site] = foot_centre;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != tibia || g == foot || m->geom_type[g] != mjGEOM_CAPSULE) continue;
    m->geom_size[3 * g + 1] = shaft / 2;  // capsule half-length along the tibia (local x)
    m->geom_pos[3 * g] = shaft / 2;
    m->geom_rbound[g] = shaft / 2 + m->geom_size[3 * g];
  }
  detach_from_inertial_frame(m, tibia);
  for (int k = 0; k < 3; ++k) m->body_ipos[3 * tibia + k] *= c.value;
}

void ChangeSet::apply_soft_ground(mjModel* m, const Change& c) {
  const double scale = 1.0 / std::sqrt(c.value);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) continue;  // the ground: every geom of the world body
    m->geom_solref[mjNREF * g] *= scale;
    m->geom_solmix[g] = kGroundSolmix;
  }
}

double ChangeSet::foot_gain(int leg, double time_s) const {
  double g = 1.0;
  for (const auto& c : changes_) {
    if (c.kind == ChangeKind::FootGain && c.leg && leg_index(*c.leg) == leg &&
        time_s >= c.onset_s) {
      g *= c.value;
    }
  }
  return g;
}

void ChangeSet::hold(MotorCommand& command, double time_s) const {
  for (const auto& c : changes_) {
    if (c.kind != ChangeKind::LegLifted || time_s < c.onset_s) continue;
    const Leg leg = *c.leg;
    command.target_rad[joint_index(leg, LegJoint::TC)] =
        deg_to_rad(lifted_.tc_deg[static_cast<std::size_t>(leg_position(leg))]);
    command.target_rad[joint_index(leg, LegJoint::CTr)] = deg_to_rad(lifted_.ctr_deg);
    command.target_rad[joint_index(leg, LegJoint::FTi)] = deg_to_rad(lifted_.fti_deg);
  }
}

double ChangeSet::slope_rad(double time_s) const {
  for (const auto& c : changes_) {
    if (c.kind == ChangeKind::Slope && time_s >= c.onset_s) return deg_to_rad(c.value);
  }
  return 0.0;
}

}  // namespace neurohex::sim
