// Formatting of TOML values for writers: numbers that parse back to the same
// double, escaped strings, arrays, and degrees that convert back exactly.
#pragma once

#include <string>
#include <vector>

#include "engine/util/vec2.h"

namespace squama {

std::string toml_number(double v);  // shortest form that reads back bit-identical
std::string toml_string(const std::string& s);  // quoted basic string, escaped
std::string toml_vec2(Vec2 v);
std::string toml_numbers(const std::vector<double>& v);
std::string toml_strings(const std::vector<std::string>& v);

// The shortest decimal degree value d with to_rad(d) == rad exactly (falls back
// to the plain conversion when no nearby value converts back exactly).
double exact_degrees(double rad, double (*to_rad)(double));

}  // namespace squama
