#pragma once
/// @file course_contact_filter.hpp
/// A cheaper MuJoCo contact filter for scenes of many wide terrain geoms (the courses).
///
/// MuJoCo 2.2 sends every geom pair that passes its bounding-sphere test to the narrow phase.
/// A course's terrain boxes are 3 m wide, so their bounding spheres (radius ≥ 1.5 m) hold the
/// whole robot: every robot geom was tested against every terrain box within ≈ 2 m, each
/// physics substep, although only the feet (and the belly on a riser) touch one or two.
///
/// The filter keeps MuJoCo's own rule (contype/conaffinity, which is all our scenes use: the
/// robot's geoms never collide with each other, the terrain's never with each other) and adds
/// one exact, conservative test: a robot geom whose bounding sphere is farther than its
/// margin from a terrain box (or a height field's box) cannot touch it, so the pair is skipped.
/// A skipped pair would have made no contact, so the contacts, their order and every result
/// stay bit-identical (the golden test and tests/sim/test_course.cpp check it).
///
/// MuJoCo has one filter callback per process (mjcb_contactfilter); install_terrain_contact_filter
/// sets it once, for every model the process builds.

struct mjModel_;
struct mjData_;

namespace neurohex::sim {

/// The filter: 1 = skip the pair (MuJoCo's callback convention).
int terrain_contact_filter(const mjModel_* m, mjData_* d, int geom1, int geom2);

/// Installs terrain_contact_filter as MuJoCo's contact filter (idempotent, thread-safe).
void install_terrain_contact_filter();

}  // namespace neurohex::sim
