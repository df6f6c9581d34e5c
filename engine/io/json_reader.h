// Checked reading of JSON inputs (design files, policies, checkpoints, an
// external proposer's answer): every access names the file and the JSON path,
// says what was expected and what was found, and throws UserError (exit 2):
//   "run/checkpoint.json: records[3].score: expected a number or null, found "high""
// No library exception text reaches the user. Numbers are finite unless a
// reader asks for null (read as NaN).
#pragma once

#include <cstddef>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace squama {

class JsonReader {
 public:
  static constexpr size_t kAny = std::numeric_limits<size_t>::max();

  // `node` must outlive the reader and every reader made from it.
  JsonReader(std::string file, const nlohmann::json& node, std::string path = "");

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const nlohmann::json& raw() const { return *node_; }

  // Objects: a required key, an optional one (has), a key's reader.
  bool has(const std::string& key) const;
  JsonReader operator[](const std::string& key) const;
  // Arrays: the size (this must be an array of `expected` entries, kAny: any)
  // and an element.
  size_t size(size_t expected = kAny) const;
  JsonReader operator[](size_t i) const;

  double number() const;                         // finite
  double number(double lo, double hi) const;     // finite, within [lo, hi]
  double non_negative() const;                   // finite, >= 0
  double number_or_null() const;                 // null: NaN
  long long integer(long long lo, long long hi) const;
  bool boolean() const;
  std::string string() const;
  std::vector<double> numbers(size_t expected = kAny) const;  // finite
  std::vector<double> numbers(size_t expected, double lo, double hi) const;
  std::vector<double> non_negatives(size_t expected = kAny) const;

  // "file: path: expected <what>, found <the value>".
  [[noreturn]] void fail(const std::string& expected) const;
  // "file: path: <message>".
  [[noreturn]] void error(const std::string& message) const;

 private:
  std::string file_;
  const nlohmann::json* node_;
  std::string path_;
};

// Reads `file` (a regular file, size-limited) and parses it; UserError with
// file:line on a syntax error.
nlohmann::json read_json_file(const std::string& file);

}  // namespace squama
