#include "neurohex/sim/course_contact_filter.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace neurohex::sim {

namespace {

// Extra clearance before a pair is skipped (m): far above the rounding of the test.
constexpr double kSlackM = 1e-3;

bool bitmask_pass(const mjModel* m, int g1, int g2) {
  return (m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
         (m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

// Distance from point c to an oriented box (centre, rotation matrix, half sizes); 0 inside.
double point_box_distance(const mjtNum* c, const mjtNum* centre, const mjtNum* mat,
                          const mjtNum* half) {
  const mjtNum d[3] = {c[0] - centre[0], c[1] - centre[1], c[2] - centre[2]};
  mjtNum local[3];
  mju_mulMatTVec(local, mat, d, 3, 3);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double out = std::max(0.0, std::abs(local[i]) - half[i]);
    sum += out * out;
  }
  return std::sqrt(sum);
}

// The box a static geom fills (false for planes and other kinds: never skipped).
bool static_box(const mjModel* m, const mjData* d, int g, mjtNum* centre, mjtNum* half) {
  mju_copy3(centre, d->geom_xpos + 3 * g);
  if (m->geom_type[g] == mjGEOM_BOX) {
    mju_copy3(half, m->geom_size + 3 * g);
    return true;
  }
  if (m->geom_type[g] == mjGEOM_HFIELD) {
    // A height field spans x ±size[0], y ±size[1], z from −size[3] (base) to +size[2].
    const mjtNum* s = m->hfield_size + 4 * m->geom_dataid[g];
    half[0] = s[0];
    half[1] = s[1];
    half[2] = (s[2] + s[3]) / 2;
    const mjtNum* mat = d->geom_xmat + 9 * g;
    for (int i = 0; i < 3; ++i) centre[i] += mat[3 * i + 2] * (s[2] - s[3]) / 2;
    return true;
  }
  return false;
}

}  // namespace

int terrain_contact_filter(const mjModel_* m, mjData_* d, int g1, int g2) {
  if (!bitmask_pass(m, g1, g2)) return 1;
  const bool static1 = m->geom_bodyid[g1] == 0, static2 = m->geom_bodyid[g2] == 0;
  if (static1 == static2) return 0;
  const int terrain = static1 ? g1 : g2, other = static1 ? g2 : g1;
  mjtNum centre[3], half[3];
  if (!static_box(m, d, terrain, centre, half)) return 0;
  const double margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  const double gap =
      point_box_distance(d->geom_xpos + 3 * other, centre, d->geom_xmat + 9 * terrain, half);
  return gap > m->geom_rbound[other] + margin + kSlackM ? 1 : 0;
}

void install_terrain_contact_filter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = terrain_contact_filter; });
}

}  // namespace neurohex::sim
