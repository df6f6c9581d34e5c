#include "engine/parsing/sweep_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "engine/io/did_you_mean.h"
#include "engine/io/toml_format.h"
#include "engine/io/toml_table.h"
#include "engine/model/codesign_method.h"
#include "engine/util/subprocess.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

int line_of(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

// Options `squama batch` sets for every run itself.
const std::vector<std::string>& reserved_options() {
  static const std::vector<std::string> r = {"out", "seed", "method", "resume", "compare", "seeds"};
  return r;
}

SweepValue scalar(const std::string& file, const std::string& field, const toml::node& n) {
  SweepValue v;
  if (const auto* f = n.as_floating_point()) {
    v.kind = SweepValue::Kind::number;
    v.number = f->get();
    if (!std::isfinite(v.number)) throw_user_error(file, line_of(n), field, "must be finite");
  } else if (const auto* i = n.as_integer()) {
    v.kind = SweepValue::Kind::integer;
    v.integer = i->get();
  } else if (const auto* b = n.as_boolean()) {
    v.kind = SweepValue::Kind::boolean;
    v.boolean = b->get();
  } else if (const auto* s = n.as_string()) {
    v.kind = SweepValue::Kind::string;
    v.string = s->get();
    // "{sweep_dir}": the sweep file's folder, absolute (a proposer runs in its run's folder).
    const std::string dir = fs::absolute(fs::path(file).parent_path()).lexically_normal().string();
    for (size_t at; (at = v.string.find("{sweep_dir}")) != std::string::npos;)
      v.string.replace(at, 11, dir);
  } else {
    throw_user_error(file, line_of(n), field, "expected a number, a boolean or a string");
  }
  return v;
}

// An inline or standard table of scalars, in file order.
SweepSettings settings(const std::string& file, const std::string& path, const toml::node& n,
                       bool options) {
  const toml::table* t = n.as_table();
  if (!t) throw_user_error(file, line_of(n), path, "expected a table of name = value");
  std::vector<std::pair<int, std::pair<std::string, SweepValue>>> ordered;
  for (const auto& [key, value] : *t) {
    const std::string name(key.str());
    const std::string field = path + "." + name;
    if (options) {
      if (name.empty() || name[0] == '-')
        throw_user_error(file, line_of(value), field,
                         "an option is named without dashes (designs, not --designs)");
      for (const std::string& r : reserved_options())
        if (name == r)
          throw_user_error(file, line_of(value), field,
                           fmt::format("--{} is set by squama batch for every run", name));
    }
    ordered.push_back({line_of(value), {name, scalar(file, field, value)}});
  }
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  SweepSettings out;
  for (auto& [line, entry] : ordered) out.push_back(std::move(entry));
  return out;
}

std::string resolve(const std::string& sweep_file, const std::string& project) {
  const fs::path p(project);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(sweep_file).parent_path() / p).lexically_normal().string();
}

}  // namespace

namespace {

Sweep parse_sweep(const std::string& text, const std::string& file, bool check_projects) {
  const toml::table root_table = parse_toml_text(text, file);
  TomlTable root(root_table, file, "");
  Sweep s;
  s.file = file;
  std::optional<TomlTable> batch = root.subtable("batch");
  if (!batch)
    throw_user_error(file, 0, "batch", "missing: a sweep file starts with a [batch] table");
  TomlTable& b = *batch;
  s.name = b.string_or("name", fs::path(file).stem().string());
  s.command = b.choice_or("command", {"codesign", "design"}, "codesign");
  const bool codesign = s.command == "codesign";

  const std::vector<std::string> projects = b.strings_or("projects", {});
  if (projects.empty()) b.fail("projects", "list at least one project file");
  for (const std::string& p : projects) {
    const std::string path = resolve(file, p);
    std::error_code ec;
    if (check_projects && !fs::is_regular_file(path, ec))
      b.fail("projects",
             fmt::format("no project file '{}' (paths are relative to the sweep file)", path));
    for (const std::string& seen : s.projects)
      if (seen == path) b.fail("projects", fmt::format("'{}' is listed twice", p));
    s.projects.push_back(path);
  }

  s.line_methods = b.line_of("methods");
  s.methods = b.strings_or("methods", {});
  if (s.methods.empty()) b.fail("methods", "list at least one method");
  std::set<std::string> methods;
  for (const std::string& m : s.methods) {
    if (codesign) {
      try {
        codesign_method(m, "");
      } catch (const UserError& e) {
        b.fail("methods", std::string(e.what()).substr(2));  // without the empty "where: "
      }
    }
    if (!methods.insert(m).second) b.fail("methods", fmt::format("'{}' is listed twice", m));
  }

  for (double v : b.numbers("seeds")) {
    if (v < 0 || v != std::floor(v) || v > 9.007e15)
      b.fail("seeds", "seeds are whole numbers >= 0");
    const auto seed = static_cast<std::uint64_t>(v);
    for (std::uint64_t seen : s.seeds)
      if (seen == seed) b.fail("seeds", fmt::format("seed {} is listed twice", seed));
    s.seeds.push_back(seed);
  }
  if (s.seeds.empty()) b.fail("seeds", "list at least one seed");

  s.default_method = b.string_or("default_method", s.methods.front());
  if (!methods.count(s.default_method))
    b.fail("default_method",
           fmt::format("'{}' is not one of the methods {}{}", s.default_method,
                       quoted_list(s.methods), did_you_mean(s.default_method, s.methods)));
  s.metric = b.string_or("metric", codesign ? "speed_m_s" : "score");
  s.curve = b.string_or("curve", codesign ? s.metric : "best_score");
  s.fraction_of_best = b.number_or("fraction_of_best", 0.9);
  if (!(s.fraction_of_best > 0.0 && s.fraction_of_best <= 1.0))
    b.fail("fraction_of_best", "must be in (0, 1]");
  b.finish();

  if (const auto* options = root_table.get("options"))
    s.options = settings(file, "options", *options, true);
  root.allow("options");
  std::vector<TomlTable> overrides = root.table_array("override");
  const toml::array* raw =
      root_table.get("override") ? root_table.get("override")->as_array() : nullptr;
  for (size_t i = 0; i < overrides.size(); ++i) {
    TomlTable& t = overrides[i];
    const toml::table& table = *(*raw)[i].as_table();
    SweepOverride o;
    o.line = t.line();
    o.method = t.string_or("method", "");
    if (!o.method.empty() && !methods.count(o.method))
      t.fail("method", fmt::format("'{}' is not one of the methods {}{}", o.method,
                                   quoted_list(s.methods), did_you_mean(o.method, s.methods)));
    const std::string project = t.string_or("project", "");
    if (!project.empty()) {
      o.project = resolve(file, project);
      bool listed = false;
      for (const std::string& p : s.projects) listed = listed || p == o.project;
      if (!listed) t.fail("project", fmt::format("'{}' is not one of the projects", project));
    }
    if (const auto* n = table.get("options"))
      o.options = settings(file, t.field("options"), *n, true);
    if (const auto* n = table.get("set")) o.set = settings(file, t.field("set"), *n, false);
    if (o.options.empty() && o.set.empty())
      t.fail_table("an override needs options = {...} or set = {...}");
    t.allow("options");
    t.allow("set");
    t.finish();
    s.overrides.push_back(std::move(o));
  }
  root.finish();
  return s;
}

std::string sweep_file_text(const std::string& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw UserError(file + ": no such sweep file");
  std::ostringstream text;
  text << std::ifstream(file).rdbuf();
  return text.str();
}

}  // namespace

Sweep read_sweep_text(const std::string& text, const std::string& file) {
  return parse_sweep(text, file, true);
}

Sweep read_sweep(const std::string& file) {
  return read_sweep_text(sweep_file_text(file), file);
}

Sweep read_sweep_record(const std::string& file) {
  return parse_sweep(sweep_file_text(file), file, false);
}

std::string project_with_settings(const std::string& project_file, const SweepSettings& set) {
  toml::table root = parse_toml_file(project_file);
  for (const auto& [key, value] : set) {
    toml::table* at = &root;
    std::string rest = key;
    for (size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
      const std::string part = rest.substr(0, dot);
      toml::node* next = at->get(part);
      if (!next) next = &at->insert_or_assign(part, toml::table{}).first->second;
      if (!next->is_table())
        throw UserError(fmt::format("{}: {}: '{}' is not a table (set in a sweep override)",
                                    project_file, key, part));
      at = next->as_table();
    }
    if (const toml::node* old = at->get(rest); old && old->is_table())
      throw UserError(fmt::format("{}: {}: names a table, not a value (set in a sweep override)",
                                  project_file, key));
    switch (value.kind) {
      case SweepValue::Kind::number:
        at->insert_or_assign(rest, value.number);
        break;
      case SweepValue::Kind::integer:
        at->insert_or_assign(rest, value.integer);
        break;
      case SweepValue::Kind::boolean:
        at->insert_or_assign(rest, value.boolean);
        break;
      case SweepValue::Kind::string:
        at->insert_or_assign(rest, value.string);
        break;
    }
  }
  std::ostringstream out;
  out << root << "\n";
  return out.str();
}

std::string option_arguments(const std::string& name, const SweepValue& v) {
  const std::string flag = "--" + name;
  switch (v.kind) {
    case SweepValue::Kind::boolean:
      return v.boolean ? flag : "";
    case SweepValue::Kind::integer:
      return flag + " " + std::to_string(v.integer);
    case SweepValue::Kind::number:
      return flag + " " + toml_number(v.number);
    case SweepValue::Kind::string:
      return flag + " " + shell_quoted(v.string);
  }
  return "";
}

}  // namespace squama
