#include "ui/Workspace.h"

#include "core/geometry/AtomicFile.h"
#include "core/geometry/Error.h"
#include "core/pipeline/Parameters.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <fstream>
#include <sstream>

namespace fm::ui {

using nlohmann::json;

std::string workspaceJson(const Workspace& w) {
  json options = json::object();
  for (const Parameter& p : parameters()) options[std::string(p.key)] = p.get(w.options);
  json j = {{"format", "fragmesh-workspace"},
            {"version", kWorkspaceVersion},
            {"input", w.input},
            {"labels", w.labels},
            {"series", w.series},
            {"options", options},
            {"layers", w.layers},
            {"cone_level", w.coneLevel}};
  if (w.camera)
    j["camera"] = {{"position", w.camera->position},
                   {"focal_point", w.camera->focalPoint},
                   {"view_up", w.camera->viewUp},
                   {"view_angle", w.camera->viewAngle}};
  return j.dump(2) + "\n";
}

void saveWorkspace(const Workspace& w, const std::filesystem::path& path) {
  writeFileAtomically(path, workspaceJson(w));
}

Workspace loadWorkspace(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw IoError("cannot read the workspace " + path.string());
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw InputError(path.string() +
                     " is damaged or not a FragMesh workspace (JSON error: " + e.what() + ")");
  }
  if (!j.is_object())
    throw InputError(path.string() + " is not a FragMesh workspace (not a JSON object)");
  if (j.value("format", json()) != "fragmesh-workspace")
    throw InputError(path.string() +
                     " is not a FragMesh workspace (no \"format\": \"fragmesh-workspace\")");
  const json version = j.value("version", json(kWorkspaceVersion));
  if (!version.is_number_integer() || version.get<std::int64_t>() < 1)
    throw InputError(path.string() + ": \"version\" must be a whole number from 1, not " +
                     version.dump());
  if (version.get<std::int64_t>() > kWorkspaceVersion)
    throw InputError(path.string() + " was written by a newer FragMesh (workspace format version " +
                     version.dump() + "; this FragMesh reads up to version " +
                     std::to_string(kWorkspaceVersion) + "): update FragMesh to open it");
  Workspace w;
  try {
    w.input = j.value("input", "");
    w.labels = j.value("labels", "");
    w.series = j.value("series", "");
    const json options = j.value("options", json::object());
    for (const auto& [key, value] : options.items()) {
      const Parameter* p = findParameter(key);
      if (!p) throw InputError("the workspace names an unknown option '" + key + "'");
      setParameter(w.options, *p, value.get<double>());
    }
    w.layers = j.value("layers", std::map<std::string, bool>{});
    const json level = j.value("cone_level", json(1));
    // A tetra-tree is never deeper than a few dozen levels; anything else is not a level (and a
    // float such as 1e300 must not reach an int conversion).
    if (!level.is_number_integer() || level.get<std::int64_t>() < 0 ||
        level.get<std::int64_t>() > 64)
      throw InputError(path.string() +
                       ": \"cone_level\" must be a whole number from 0 to 64, not " + level.dump());
    w.coneLevel = static_cast<int>(level.get<std::int64_t>());
    if (j.contains("camera")) {
      const json& c = j["camera"];
      CameraState cam;
      cam.position = c.at("position").get<std::array<double, 3>>();
      cam.focalPoint = c.at("focal_point").get<std::array<double, 3>>();
      cam.viewUp = c.at("view_up").get<std::array<double, 3>>();
      cam.viewAngle = c.value("view_angle", 30.0);
      w.camera = cam;
    }
  } catch (const json::exception& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  return w;
}

}  // namespace fm::ui
