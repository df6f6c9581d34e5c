#include "engine/deploy/deploy_bundle.h"

#include <fmt/format.h>
#include <unistd.h>

#include "engine/deploy/bundle_manifest.h"
#include "engine/deploy/gait_schedule.h"
#include "engine/deploy/policy_file.h"
#include "engine/deploy/run_py.h"
#include "engine/deploy/servo_map.h"
#include "engine/io/design_file.h"
#include "engine/util/atomic_file.h"
#include "engine/util/check.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

const std::string& DeployBundle::file(const std::string& name) const {
  for (const auto& [n, content] : files)
    if (n == name) return content;
  SQUAMA_ASSERT(false, "bundle has no file " + name);
}

DeployBundle make_deploy_bundle(const Project& p, const DeployOptions& o) {
  ManifestInputs in;
  in.project = &p;
  in.servos = servo_map(p);
  if (o.design_file.empty()) {
    in.orientation = p.design.orientation;
    in.design_source = "project";
  } else {
    in.orientation = read_design_file(o.design_file, p);
    in.design_source = o.design_file;
  }
  DeployBundle b;
  if (o.policy_file.empty()) {
    in.schedule = make_gait_schedule(p, in.servos, o.rate_hz);
    b.files.emplace_back("schedule.csv", schedule_csv(*in.schedule, in.servos));
  } else {
    if (p.task.type == TaskType::ski)
      throw UserError(fmt::format(
          "{}: --policy: a ski policy observes its velocity, tilt and the target, which run.py cannot "
          "measure (it reads servos only); deploy point-navigation or open-loop projects",
          p.source_file));
    if (p.task.type == TaskType::delivery)
      throw UserError(fmt::format(
          "{}: --policy: a delivery policy observes the object and the zone, which run.py cannot "
          "measure (it reads servos only); deploy point-navigation or open-loop projects",
          p.source_file));
    PolicyFile policy = read_policy_file(o.policy_file, observation_size(p), int(p.joints.size()));
    in.policy = policy.summary;
    b.files.emplace_back("policy.json", policy.content);
  }
  b.files.emplace_back("manifest.json", bundle_manifest(in).dump(2) + "\n");
  b.files.emplace_back("run.py", run_py_source());
  return b;
}

void write_deploy_bundle(const fs::path& dir_in, const DeployBundle& b) {
  const fs::path dir = fs::absolute(dir_in).lexically_normal();
  const fs::path target = dir.has_filename() ? dir : dir.parent_path();
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec))
      throw UserError(fmt::format("{}: --out exists and is not a directory", dir_in.string()));
    if (!fs::is_empty(target, ec) && !fs::exists(target / "manifest.json", ec))
      throw UserError(fmt::format("{}: --out is a non-empty directory without manifest.json "
                                  "(not a squama bundle); refusing to replace it",
                                  dir_in.string()));
  }
  const std::string tag = std::to_string(::getpid());
  const fs::path stage = target.parent_path() / (target.filename().string() + ".partial-" + tag);
  const fs::path old = target.parent_path() / (target.filename().string() + ".old-" + tag);
  fs::remove_all(stage, ec);
  try {
    for (const auto& [name, content] : b.files) write_file_atomic(stage / name, content);
    fs::permissions(stage / "run.py", fs::perms::owner_exec | fs::perms::group_exec |
                                          fs::perms::others_exec, fs::perm_options::add);
    if (fs::exists(target, ec)) fs::rename(target, old);
    fs::rename(stage, target);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(stage, ec);
    if (!fs::exists(target, ec) && fs::exists(old, ec)) fs::rename(old, target, ec);
    throw UserError(fmt::format("{}: cannot write the bundle: {}", dir_in.string(), e.what()));
  } catch (...) {
    fs::remove_all(stage, ec);
    throw;
  }
  fs::remove_all(old, ec);
}

}  // namespace squama
