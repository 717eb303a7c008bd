#include "neurohex/sim/scene_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/sim/mjcf.hpp"

namespace neurohex::sim {
namespace {

/// Shortest text that reads back as the same double.
std::string exact_list(const double* values, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += fmt::format("{}{}", i ? " " : "", values[i]);
  return out;
}

std::string keyframe(const World& world) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  return fmt::format(
      "<keyframe>\n  <key name=\"start\" time=\"{}\" qpos=\"{}\" qvel=\"{}\" ctrl=\"{}\"/>\n"
      "</keyframe>\n",
      d->time, exact_list(d->qpos, m->nq), exact_list(d->qvel, m->nv), exact_list(d->ctrl, m->nu));
}

/// The height-field asset element of the generated MJCF, from "<hfield" to "/>".
std::pair<std::size_t, std::size_t> find_hfield(const std::string& xml) {
  const auto start = xml.find("<hfield name=\"" + std::string(kUnevenHfieldName) + "\"");
  if (start == std::string::npos) throw std::logic_error("export_scene: no uneven hfield");
  return {start, xml.find("/>", start) + 2};
}

/// The hfield read from `file`: MuJoCo rescales file data to [0, 1], so the elevation
/// becomes (max − min)·elevation and the geom moves up by min·elevation.
void hfield_from_file(const World& world, const std::string& file, SceneFiles& out) {
  const mjModel* m = world.model();
  const int id = mj_name2id(m, mjOBJ_HFIELD, std::string(kUnevenHfieldName).c_str());
  const int rows = m->hfield_nrow[id], cols = m->hfield_ncol[id];
  const float* data = m->hfield_data + m->hfield_adr[id];
  const auto [lo_it, hi_it] = std::minmax_element(data, data + rows * cols);
  const double lo = *lo_it, span = std::max(static_cast<double>(*hi_it) - lo, 1e-12);
  const double* size = m->hfield_size + 4 * id;
  auto [start, end] = find_hfield(out.xml);
  out.xml.replace(start, end - start,
                  fmt::format("<hfield name=\"{}\" file=\"{}\" size=\"{} {} {} {}\"/>",
                              kUnevenHfieldName, file, size[0], size[1], size[2] * span, size[3]));
  const int geom = mj_name2id(m, mjOBJ_GEOM, "patch");
  const double* pos = m->geom_pos + 3 * geom;
  const std::string old_pos = fmt::format("pos=\"{:.6f} 0 {:.6f}\"", pos[0], pos[2]);
  const auto at = out.xml.find(old_pos);
  if (at == std::string::npos) throw std::logic_error("export_scene: patch position not found");
  out.xml.replace(at, old_pos.size(),
                  fmt::format("pos=\"{} 0 {}\"", pos[0], pos[2] + size[2] * lo));
  out.hfield_file = file;
  const std::int32_t header[2] = {rows, cols};
  out.hfield_binary.resize(sizeof(header) + sizeof(float) * static_cast<std::size_t>(rows * cols));
  std::memcpy(out.hfield_binary.data(), header, sizeof(header));
  std::memcpy(out.hfield_binary.data() + sizeof(header), data,
              sizeof(float) * static_cast<std::size_t>(rows * cols));
}

}  // namespace

SceneFiles export_scene(const World& world, const std::string& hfield_file) {
  const WorldParams& p = world.params();
  SceneFiles out;
  out.xml = scene_mjcf(p.robot, p.sensors, p.terrain);
  if (p.terrain.kind == TerrainKind::Uneven) hfield_from_file(world, hfield_file, out);
  const auto end = out.xml.rfind("</mujoco>");
  out.xml.insert(end, keyframe(world));
  return out;
}

std::vector<std::string> write_scene(const World& world, const std::string& xml_path) {
  const std::filesystem::path path(xml_path);
  std::filesystem::path bin = path;
  bin.replace_extension(".hfield.bin");
  const SceneFiles files = export_scene(world, bin.filename().string());
  std::vector<std::string> written;
  if (!files.hfield_file.empty()) {
    write_file_atomically(bin,
                          std::string_view(files.hfield_binary.data(), files.hfield_binary.size()));
    written.push_back(bin.string());
  }
  write_file_atomically(path, files.xml);
  written.push_back(path.string());
  return written;
}

}  // namespace neurohex::sim
