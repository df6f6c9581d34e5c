#include "engine/io/run_folder.h"

#include "engine/io/json_file.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

// Re-reads `f` when it changed: `load(text)` on success, `clear()` when it
// vanished; a failed read keeps the previous content and records why.
template <class File, class Load, class Clear>
bool refresh_file(File& f, Load load, Clear clear) {
  if (!f.file.changed()) return false;
  f.error.clear();
  if (!f.file.exists()) {
    clear();
    return true;
  }
  try {
    load(read_file(f.file.path()), f.file.path().string());
  } catch (const UserError& e) {
    f.error = e.what();
  }
  return true;
}

bool refresh_csv(RunCsv& c) {
  return refresh_file(
      c,
      [&](const std::string& text, const std::string& name) {
        c.table = parse_growing_csv(text, name);
      },
      [&] { c.table.reset(); });
}

bool refresh_json(RunText& j) {
  return refresh_file(
      j,
      [&](const std::string& text, const std::string& name) {
        j.text = parse_json_text(name, text).dump(2);
      },
      [&] { j.text.clear(); });
}

bool refresh_text(RunText& t) {
  return refresh_file(
      t, [&](const std::string& text, const std::string&) { t.text = text; },
      [&] { t.text.clear(); });
}

}  // namespace

CsvTable parse_growing_csv(const std::string& text, const std::string& file) {
  const size_t end = text.rfind('\n');
  return parse_csv(end == std::string::npos ? text : text.substr(0, end + 1), file);
}

std::vector<int> orientation_columns(const CsvTable& t) {
  std::vector<int> out;
  for (int c = 0; c < static_cast<int>(t.columns.size()); ++c) {
    const std::string& n = t.columns[c];
    // Link orientations: every *_deg column but the trust region's side.
    if (n.size() > 4 && n.compare(n.size() - 4, 4, "_deg") == 0 && n != "tr_side_deg")
      out.push_back(c);
  }
  return out;
}

RunFolder::RunFolder(fs::path dir) : dir_(std::move(dir)) {
  curves.file = WatchedFile(dir_ / "curves.csv");
  history.file = WatchedFile(dir_ / "design_history.csv");
  summary.file = WatchedFile(dir_ / "summary.json");
  eval.file = WatchedFile(dir_ / "eval.json");
  batch_summary.file = WatchedFile(dir_ / "summary.md");
  significance.file = WatchedFile(dir_ / "significance.md");
}

bool RunFolder::has_project() const {
  std::error_code ec;
  return fs::is_regular_file(project_file(), ec);
}

bool RunFolder::refresh() {
  bool any = refresh_csv(curves);
  any = refresh_csv(history) || any;
  any = refresh_json(summary) || any;
  any = refresh_json(eval) || any;
  any = refresh_text(batch_summary) || any;
  any = refresh_text(significance) || any;
  return any;
}

std::vector<std::string> RunFolder::problems() const {
  std::vector<std::string> out;
  for (const RunCsv* c : {&curves, &history})
    if (!c->error.empty()) out.push_back(c->error);
  for (const RunText* j : {&summary, &eval, &batch_summary, &significance})
    if (!j->error.empty()) out.push_back(j->error);
  return out;
}

std::vector<std::string> RunFolder::missing() const {
  std::vector<std::string> out;
  std::error_code ec;
  if (fs::is_regular_file(dir_ / "sweep.toml", ec)) {  // a batch: its reports, not a run's files
    for (const WatchedFile* f : {&batch_summary.file, &curves.file, &significance.file})
      if (!f->exists()) out.push_back(f->path().filename().string());
    return out;
  }
  if (!has_project()) out.push_back("project.toml");
  for (const WatchedFile* f : {&curves.file, &history.file, &summary.file, &eval.file})
    if (!f->exists()) out.push_back(f->path().filename().string());
  return out;
}

}  // namespace squama
