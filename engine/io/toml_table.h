// A checked view of one TOML table: typed getters that report file:line, the
// field path and what is allowed; finish() rejects keys nobody asked for, with
// a did-you-mean. Private to engine/io (it exposes toml++ types).
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace squama {

class TomlTable {
 public:
  // `path` names the table in messages, e.g. "link[2]" ("" for the root).
  TomlTable(const toml::table& table, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;
  int line_of(const std::string& key) const;
  bool has(const std::string& key) const;
  std::string field(const std::string& key) const;  // "link[2].mass"

  // Numbers accept integers and floats; always finite.
  double number(const std::string& key);
  double number_or(const std::string& key, double fallback);
  std::optional<double> number_opt(const std::string& key);
  double positive(const std::string& key);
  double positive_or(const std::string& key, double fallback);
  double non_negative_or(const std::string& key, double fallback);
  long long integer(const std::string& key);
  long long integer_or(const std::string& key, long long fallback);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  // A string from a fixed set; the message lists the set.
  std::string choice_or(const std::string& key, const std::vector<std::string>& allowed,
                        const std::string& fallback);
  std::vector<double> numbers(const std::string& key);  // array of numbers
  std::optional<std::vector<double>> numbers_opt(const std::string& key);
  std::vector<double> numbers_fixed(const std::string& key, size_t count);
  std::vector<std::string> strings_or(const std::string& key, std::vector<std::string> fallback);
  // [["a", "b"], ...]: pairs of strings, each with its line; empty if absent.
  struct StringPair {
    std::string first, second;
    int line = 0;
  };
  std::vector<StringPair> string_pairs(const std::string& key);
  std::vector<TomlTable> table_array(const std::string& key);  // [[key]]; empty if absent
  std::optional<TomlTable> subtable(const std::string& key);

  // Marks a key as known without reading it (read by someone else).
  void allow(const std::string& key) { used_.insert(key); }
  // Throws for any key not read or allowed.
  void finish(const std::vector<std::string>& extra_known = {}) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_table(const std::string& message) const;

 private:
  const toml::node* get(const std::string& key);
  const toml::node& require(const std::string& key);
  double as_number(const std::string& key, const toml::node& node, const std::string& what) const;

  const toml::table* table_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

// Parses a TOML file; syntax errors and missing files become UserError with file:line.
toml::table parse_toml_file(const std::string& file);
// Parses TOML text; `file` names it in messages.
toml::table parse_toml_text(const std::string& text, const std::string& file);

}  // namespace squama
