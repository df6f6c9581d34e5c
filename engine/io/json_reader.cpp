#include "engine/io/json_reader.h"

#include <fmt/format.h>

#include <cmath>

#include "engine/io/json_file.h"
#include "engine/util/atomic_file.h"
#include "engine/util/user_error.h"

namespace squama {

namespace {

// A value as the user wrote it, shortened.
std::string shown(const nlohmann::json& j) {
  if (j.is_array()) return fmt::format("an array of {}", j.size());
  if (j.is_object()) return fmt::format("an object of {} keys", j.size());
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

// Every entry of an array of `expected` entries, read by `one`.
template <class Read>
std::vector<double> each(const JsonReader& j, size_t expected, Read one) {
  const size_t n = j.size(expected);
  std::vector<double> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(one(j[i]));
  return out;
}

}  // namespace

JsonReader::JsonReader(std::string file, const nlohmann::json& node, std::string path)
    : file_(std::move(file)), node_(&node), path_(std::move(path)) {}

void JsonReader::fail(const std::string& expected) const {
  error(fmt::format("expected {}, found {}", expected, shown(*node_)));
}

void JsonReader::error(const std::string& message) const {
  throw_user_error(file_, 0, path_.empty() ? std::string("(the document)") : path_, message);
}

bool JsonReader::has(const std::string& key) const { return node_->is_object() && node_->contains(key); }

JsonReader JsonReader::operator[](const std::string& key) const {
  if (!node_->is_object()) fail(fmt::format("an object with \"{}\"", key));
  const std::string at = path_.empty() ? key : path_ + "." + key;
  const auto it = node_->find(key);
  if (it == node_->end()) throw_user_error(file_, 0, at, "missing");
  return JsonReader(file_, *it, at);
}

size_t JsonReader::size(size_t expected) const {
  if (!node_->is_array() || (expected != kAny && node_->size() != expected))
    fail(expected == kAny ? std::string("an array") : fmt::format("an array of {}", expected));
  return node_->size();
}

JsonReader JsonReader::operator[](size_t i) const {
  if (!node_->is_array() || i >= node_->size()) fail(fmt::format("an array of at least {}", i + 1));
  return JsonReader(file_, (*node_)[i], fmt::format("{}[{}]", path_, i));
}

double JsonReader::number() const {
  if (!node_->is_number() || !std::isfinite(node_->get<double>())) fail("a finite number");
  return node_->get<double>();
}

double JsonReader::number(double lo, double hi) const {
  const double v = node_->is_number() ? node_->get<double>() : std::nan("");
  if (!(v >= lo && v <= hi)) fail(fmt::format("a number within [{}, {}]", lo, hi));
  return v;
}

double JsonReader::non_negative() const {
  if (!node_->is_number() || !std::isfinite(node_->get<double>()) || !(node_->get<double>() >= 0.0))
    fail("a finite number >= 0");
  return node_->get<double>();
}

double JsonReader::number_or_null() const {
  if (node_->is_null()) return std::nan("");
  if (!node_->is_number() || !std::isfinite(node_->get<double>())) fail("a number or null");
  return node_->get<double>();
}

long long JsonReader::integer(long long lo, long long hi) const {
  const std::string want = fmt::format("an integer within [{}, {}]", lo, hi);
  long long v = 0;
  if (node_->is_number_unsigned()) {
    const unsigned long long u = node_->get<unsigned long long>();
    if (hi < 0 || u > static_cast<unsigned long long>(hi)) fail(want);
    v = static_cast<long long>(u);
  } else if (node_->is_number_integer()) {
    v = node_->get<long long>();
  } else {
    fail(want);
  }
  if (v < lo || v > hi) fail(want);
  return v;
}

bool JsonReader::boolean() const {
  if (!node_->is_boolean()) fail("true or false");
  return node_->get<bool>();
}

std::string JsonReader::string() const {
  if (!node_->is_string()) fail("a string");
  return node_->get<std::string>();
}

std::vector<double> JsonReader::numbers(size_t expected) const {
  return each(*this, expected, [](const JsonReader& e) { return e.number(); });
}

std::vector<double> JsonReader::numbers(size_t expected, double lo, double hi) const {
  return each(*this, expected, [&](const JsonReader& e) { return e.number(lo, hi); });
}

std::vector<double> JsonReader::non_negatives(size_t expected) const {
  return each(*this, expected, [](const JsonReader& e) { return e.non_negative(); });
}

nlohmann::json read_json_file(const std::string& file) { return parse_json_text(file, read_file(file)); }

}  // namespace squama
