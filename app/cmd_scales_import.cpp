// `squama scales import MEASUREMENTS.csv --id NAME [--out-dir DIR]`: turn pull-test
// measurements into a measured scale file DIR/NAME.toml (format: engine/scale/scale_import.h).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "engine/io/data_dir.h"
#include "engine/scale/scale_import.h"
#include "engine/scale/scale_library.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama::app {

namespace fs = std::filesystem;

namespace {

// Where the scale file refers to its measurements: relative to the library's parent
// (the data dir, like mesh paths) when the file lies under it, else absolute.
std::string measurements_ref(const fs::path& csv, const fs::path& out_dir) {
  fs::path abs = fs::absolute(csv).lexically_normal();
  fs::path rel = abs.lexically_relative(fs::absolute(out_dir).lexically_normal().parent_path());
  return !rel.empty() && *rel.begin() != ".." ? rel.string() : abs.string();
}

void check_id(const std::string& id, const fs::path& target, const fs::path& out_dir, bool force) {
  if (id.empty() || id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.-") !=
                        std::string::npos)
    throw UserError("--id '" + id + "': use letters, digits, '_', '.', '-' (it names the file)");
  std::error_code ec;
  if (fs::exists(target, ec) && !force)
    throw UserError(target.string() + ": exists; pass --force to replace it");
  if (!fs::is_directory(out_dir, ec)) return;
  for (const auto& e : fs::directory_iterator(out_dir)) {
    if (e.path().extension() != ".toml" || e.path() == target) continue;
    std::string other;
    try {
      other = read_scale_file(e.path()).id;
    } catch (const UserError&) {
      continue;  // a broken neighbour is reported by `squama scales`, not here
    }
    if (other == id) throw UserError(e.path().string() + ": already defines scale id '" + id + "'");
  }
}

}  // namespace

void add_scales_import_command(CLI::App& scales) {
  struct Options {
    std::string csv;
    std::string out_dir;
    std::vector<double> footprint{10.0, 10.0};
    bool force = false;
    ScaleImport import;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = scales.add_subcommand("import", "Make a measured scale file from pull-test measurements (CSV)");
  cmd->add_option("measurements", opt->csv,
                  "CSV with header direction_deg,normal_load_n,friction_force_n,trial")->required();
  cmd->add_option("--id", opt->import.id, "Scale id; also the file name ID.toml")->required();
  cmd->add_option("--out-dir", opt->out_dir, "Scale library directory (default: shipped scales/)")
      ->transform(output_path());
  cmd->add_option("--footprint-mm", opt->footprint, "Scale footprint length and width in mm (default 10 10)")
      ->expected(2);
  cmd->add_option("--description", opt->import.description, "Description (default: generated)");
  cmd->add_option("--mesh", opt->import.mesh,
                  "The measured part's printable mesh, relative to the data dir (e.g. "
                  "meshes/scale_sawtooth.stl); squama fabricate prints it");
  cmd->add_option("--material", opt->import.material, "What the measured part was printed in (e.g. PLA, TPU 95A)");
  cmd->add_flag("--force", opt->force, "Replace an existing ID.toml");
  cmd->callback([opt] {
    fs::path out_dir = scales_dir_or_default(opt->out_dir);
    fs::path target = out_dir / (opt->import.id + ".toml");
    check_id(opt->import.id, target, out_dir, opt->force);
    if (!(opt->footprint[0] > 0 && opt->footprint[1] > 0))
      throw UserError("--footprint-mm: both sides must be > 0 mm");
    opt->import.footprint_length_mm = opt->footprint[0];
    opt->import.footprint_width_mm = opt->footprint[1];
    opt->import.measurements = measurements_ref(opt->csv, out_dir);
    std::error_code ec;
    if (!opt->import.mesh.empty() && !fs::is_regular_file(data_dir() / opt->import.mesh, ec))
      throw UserError(fmt::format("--mesh {}: no such file under the data dir {}", opt->import.mesh,
                                  data_dir().string()));
    std::vector<DirectionStats> d = read_measurements(opt->csv);
    const std::string text = measured_scale_toml(opt->import, d);
    ScaleType s = read_scale_text(text, target);  // validated before anything is written
    write_file_atomic(target, text);
    fmt::print("wrote {}: {} directions\n  mu     ", target.string(), d.size());
    for (double v : s.mu) fmt::print(" {:.3f}", v);
    fmt::print("\n  mu_std ");
    for (double v : *s.mu_std) fmt::print(" {:.3f}", v);
    fmt::print("\n");
  });
}

}  // namespace squama::app
