#include "engine/io/toml_table.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/io/did_you_mean.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

int node_line(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

int TomlTable::line() const { return node_line(*table_); }

int TomlTable::line_of(const std::string& key) const {
  const toml::node* n = table_->get(key);
  return n ? node_line(*n) : line();
}

bool TomlTable::has(const std::string& key) const { return table_->contains(key); }

std::string TomlTable::field(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void TomlTable::fail(const std::string& key, const std::string& message) const {
  throw_user_error(file_, line_of(key), field(key), message);
}

void TomlTable::fail_table(const std::string& message) const {
  throw_user_error(file_, line(), path_, message);
}

const toml::node* TomlTable::get(const std::string& key) {
  used_.insert(key);
  return table_->get(key);
}

const toml::node& TomlTable::require(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) {
    throw_user_error(file_, line(), field(key),
                     path_.empty() ? "missing required field"
                                   : fmt::format("missing required field in [{}]", path_));
  }
  return *n;
}

double TomlTable::as_number(const std::string& key, const toml::node& node,
                            const std::string& what) const {
  double v = 0;
  if (auto i = node.value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else if (auto d = node.value_exact<double>()) {
    v = *d;
  } else {
    throw_user_error(file_, node_line(node), field(key),
                     fmt::format("expected {}, got {}", what, type_name(node)));
  }
  if (!std::isfinite(v)) {
    throw_user_error(file_, node_line(node), field(key),
                     fmt::format("must be a finite number (got {})", v));
  }
  return v;
}

double TomlTable::number(const std::string& key) { return as_number(key, require(key), "a number"); }

double TomlTable::number_or(const std::string& key, double fallback) {
  const toml::node* n = get(key);
  return n ? as_number(key, *n, "a number") : fallback;
}

std::optional<double> TomlTable::number_opt(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  return as_number(key, *n, "a number");
}

double TomlTable::positive(const std::string& key) {
  double v = number(key);
  if (!(v > 0)) fail(key, fmt::format("must be > 0 (got {})", v));
  return v;
}

double TomlTable::positive_or(const std::string& key, double fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return positive(key);
}

double TomlTable::non_negative_or(const std::string& key, double fallback) {
  double v = number_or(key, fallback);
  if (v < 0) fail(key, fmt::format("must be >= 0 (got {})", v));
  return v;
}

long long TomlTable::integer(const std::string& key) {
  const toml::node& n = require(key);
  auto i = n.value_exact<int64_t>();
  if (!i) fail(key, fmt::format("expected an integer, got {}", type_name(n)));
  return *i;
}

long long TomlTable::integer_or(const std::string& key, long long fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return integer(key);
}

bool TomlTable::boolean_or(const std::string& key, bool fallback) {
  const toml::node* n = get(key);
  if (!n) return fallback;
  auto b = n->value_exact<bool>();
  if (!b) fail(key, fmt::format("expected true or false, got {}", type_name(*n)));
  return *b;
}

std::string TomlTable::string(const std::string& key) {
  const toml::node& n = require(key);
  auto s = n.value_exact<std::string>();
  if (!s) fail(key, fmt::format("expected a string, got {}", type_name(n)));
  return *s;
}

std::string TomlTable::string_or(const std::string& key, const std::string& fallback) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  return string(key);
}

std::string TomlTable::choice_or(const std::string& key, const std::vector<std::string>& allowed,
                                 const std::string& fallback) {
  std::string v = string_or(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  fail(key, fmt::format("unknown value '{}'{}; allowed: {}", v, did_you_mean(v, allowed),
                        quoted_list(allowed)));
}

std::vector<double> TomlTable::numbers(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* arr = n.as_array();
  if (!arr) fail(key, fmt::format("expected an array of numbers, got {}", type_name(n)));
  std::vector<double> out;
  for (const toml::node& e : *arr) out.push_back(as_number(key, e, "an array of numbers"));
  return out;
}

std::optional<std::vector<double>> TomlTable::numbers_opt(const std::string& key) {
  if (!has(key)) {
    used_.insert(key);
    return std::nullopt;
  }
  return numbers(key);
}

std::vector<double> TomlTable::numbers_fixed(const std::string& key, size_t count) {
  std::vector<double> v = numbers(key);
  if (v.size() != count)
    fail(key, fmt::format("expected {} numbers, got {}", count, v.size()));
  return v;
}

std::vector<std::string> TomlTable::strings_or(const std::string& key,
                                               std::vector<std::string> fallback) {
  const toml::node* n = get(key);
  if (!n) return fallback;
  const toml::array* arr = n->as_array();
  if (!arr) fail(key, fmt::format("expected an array of strings, got {}", type_name(*n)));
  std::vector<std::string> out;
  for (const toml::node& e : *arr) {
    auto s = e.value_exact<std::string>();
    if (!s)
      throw_user_error(file_, node_line(e), field(key),
                       fmt::format("expected an array of strings, found {}", type_name(e)));
    out.push_back(*s);
  }
  return out;
}

std::vector<TomlTable::StringPair> TomlTable::string_pairs(const std::string& key) {
  std::vector<StringPair> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr) fail(key, fmt::format("expected an array of [\"a\", \"b\"] pairs, got {}", type_name(*n)));
  for (const toml::node& e : *arr) {
    const toml::array* pair = e.as_array();
    std::optional<std::string> a, b;
    if (pair && pair->size() == 2) {
      a = (*pair)[0].value_exact<std::string>();
      b = (*pair)[1].value_exact<std::string>();
    }
    if (!a || !b)
      throw_user_error(file_, node_line(e), field(key),
                       fmt::format("expected a pair of names like [\"a\", \"b\"], found {}", type_name(e)));
    out.push_back({*a, *b, node_line(e)});
  }
  return out;
}

std::vector<TomlTable> TomlTable::table_array(const std::string& key) {
  std::vector<TomlTable> out;
  const toml::node* n = get(key);
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables())
    fail(key, fmt::format("expected one or more [[{}]] tables, got {}", field(key), type_name(*n)));
  int index = 0;
  for (const toml::node& e : *arr)
    out.emplace_back(*e.as_table(), file_, fmt::format("{}[{}]", field(key), ++index));
  return out;
}

std::optional<TomlTable> TomlTable::subtable(const std::string& key) {
  const toml::node* n = get(key);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) fail(key, fmt::format("expected a table [{}], got {}", field(key), type_name(*n)));
  return TomlTable(*t, file_, field(key));
}

void TomlTable::finish(const std::vector<std::string>& extra_known) const {
  std::vector<std::string> known(used_.begin(), used_.end());
  known.insert(known.end(), extra_known.begin(), extra_known.end());
  for (const auto& [k, node] : *table_) {
    std::string key(k.str());
    if (used_.count(key)) continue;
    bool extra = false;
    for (const auto& e : extra_known) extra = extra || e == key;
    if (extra) continue;
    throw_user_error(file_, node_line(node), field(key),
                     fmt::format("unknown key{}; known keys here: {}", did_you_mean(key, known),
                                 quoted_list(known)));
  }
}

toml::table parse_toml_file(const std::string& file) { return parse_toml_text(read_file(file), file); }

toml::table parse_toml_text(const std::string& text, const std::string& file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw_user_error(file, static_cast<int>(e.source().begin.line), "",
                     fmt::format("TOML syntax error: {}", e.description()));
  }
}

}  // namespace squama
