#include "engine/io/run_manifest.h"

#include "engine/util/atomic_file.h"

namespace squama {

nlohmann::json run_manifest_json(const RunManifest& m) {
  nlohmann::json j = {{"command", m.command},
                      {"method", m.method},
                      {"squama_version", SQUAMA_VERSION},
                      {"project", m.project},
                      {"seed", m.seed},
                      {"workers", m.workers},
                      {"control_steps", m.control_steps},
                      {"finished", m.finished},
                      {"wall_seconds", m.wall_seconds}};
  if (m.eval_control_steps >= 0) j["eval_control_steps"] = m.eval_control_steps;
  for (auto it = m.extra.begin(); it != m.extra.end(); ++it) j[it.key()] = it.value();
  return j;
}

void write_run_manifest(const std::filesystem::path& dir, const RunManifest& m) {
  write_file_atomic(dir / "run.json", run_manifest_json(m).dump(2) + "\n");
}

}  // namespace squama
