#pragma once
/// @file scene_export.hpp
/// The scene of a World as files MuJoCo's own tools open (the `simulate` viewer, mj_loadXML).
///
/// The XML is the MJCF the World was compiled from, plus a keyframe "start" holding the
/// World's current state (qpos, qvel, ctrl: after reset(), the settled start pose), so a viewer
/// can jump to it. The uneven terrain's height field, drawn at reset(), is not part of the MJCF
/// text; it goes into a binary file beside the XML (MuJoCo's custom hfield format: int32 rows,
/// int32 columns, float32 heights) that the XML names. MuJoCo rescales a height field read
/// from a file to [0, 1]; the exported size and position make up for it, so the heights agree
/// with the in-memory ones to float rounding (docs/python.md), and exactly on every other
/// terrain.
#include <string>
#include <vector>

#include "neurohex/sim/world.hpp"

namespace neurohex::sim {

/// What export_scene produces.
struct SceneFiles {
  std::string xml;                  ///< the MJCF document
  std::string hfield_file;          ///< name the XML gives the height-field file ("" = none)
  std::vector<char> hfield_binary;  ///< that file's bytes
};

/// The World's scene and state as MJCF; `hfield_file` is the file name written into the XML
/// for the uneven terrain's height field (relative to the XML's folder).
SceneFiles export_scene(const World& world, const std::string& hfield_file);

/// Writes `xml_path` and, for the uneven terrain, `<xml_path stem>.hfield.bin` beside it
/// (atomically). Returns the paths written. Throws InputError when a file cannot be written.
std::vector<std::string> write_scene(const World& world, const std::string& xml_path);

}  // namespace neurohex::sim
