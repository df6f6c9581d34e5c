#include "engine/io/toml_format.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "engine/util/angles.h"

namespace squama {

std::string toml_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0 && std::signbit(v)) return "-0.0";  // "-0" would read as the integer 0
  // Shortest round-trip representation, always a TOML float: fmt writes a
  // whole number without a point ("-9752986040066116"), which TOML reads as an
  // integer, and toml++ will not give one beyond 2^53 as a double.
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    unsigned char u = static_cast<unsigned char>(c);
    if (c == '"')
      out += "\\\"";
    else if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\u{:04X}", u);
    else
      out += c;
  }
  return out + "\"";
}

std::string toml_vec2(Vec2 v) {
  return "[" + toml_number(v.x) + ", " + toml_number(v.y) + "]";
}

std::string toml_numbers(const std::vector<double>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + toml_number(v[i]);
  return out + "]";
}

std::string toml_strings(const std::vector<std::string>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + toml_string(v[i]);
  return out + "]";
}

double exact_degrees(double rad, double (*to_rad)(double)) {
  const double plain = rad_to_deg(rad);
  if (!std::isfinite(plain)) return plain;
  for (int digits = 1; digits <= 17; ++digits) {
    double d = std::strtod(fmt::format("{:.{}g}", plain, digits).c_str(), nullptr);
    if (to_rad(d) == rad) return d;
  }
  double up = plain, down = plain;
  for (int step = 0; step < 64; ++step) {
    up = std::nextafter(up, INFINITY);
    down = std::nextafter(down, -INFINITY);
    if (to_rad(up) == rad) return up;
    if (to_rad(down) == rad) return down;
  }
  return plain;
}

}  // namespace squama
