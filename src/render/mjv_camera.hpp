#pragma once
/// @file mjv_camera.hpp
/// Internal: CameraParams → MuJoCo's abstract camera for the current simulation state.
#include <mujoco/mujoco.h>

#include "neurohex/render/camera.hpp"

namespace neurohex::render {

/// The free mjvCamera described by `camera` at the state in `data` (Tracking reads
/// data->subtree_com). Throws InputError if track_body is not a body of `model`.
mjvCamera to_mjv_camera(const CameraParams& camera, const mjModel* model, const mjData* data);

}  // namespace neurohex::render
