#include "engine/io/toml_format.h"

#include <catch2/catch.hpp>

#include <toml++/toml.h>

#include <cmath>
#include <limits>
#include <random>

#include "engine/util/angles.h"

using namespace squama;

namespace {

toml::table parse(const std::string& text) {
  return toml::parse(text);
}

double read_back(double v) {
  const toml::table t = parse("v = " + toml_number(v));
  return t["v"].value<double>().value();
}

}  // namespace

TEST_CASE(
    "toml format: every written number reads back bit-identical, signed zero and infinities "
    "included") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 2000; ++i) {
    const double v = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    REQUIRE(read_back(v) == v);
  }
  for (double v : {0.0, 1.0, 0.1, 1e300, 5e-324, std::numeric_limits<double>::max()})
    CHECK(read_back(v) == v);
  CHECK(toml_number(-0.0) == "-0.0");
  CHECK(std::signbit(read_back(-0.0)));
  CHECK(read_back(std::numeric_limits<double>::infinity()) ==
        std::numeric_limits<double>::infinity());
  CHECK(std::isnan(read_back(std::nan(""))));
  // A whole number is written as a TOML float, not an integer.
  CHECK(toml_number(3.0) == "3.0");
  CHECK(parse("v = " + toml_number(3.0))["v"].is_floating_point());
  CHECK(read_back(-9752986040066116.0) == -9752986040066116.0);  // beyond 2^53: no integer detour
}

TEST_CASE("toml format: strings with quotes, backslashes and control characters round-trip") {
  const std::string nasty = "a \"quoted\" \\ path\nwith\ttabs and \x01 bell \x7f";
  const toml::table t = parse("s = " + toml_string(nasty));
  CHECK(t["s"].value<std::string>() == nasty);
  CHECK(toml_string("plain") == "\"plain\"");
}

TEST_CASE("toml format: arrays of numbers, strings and a Vec2 parse as TOML arrays") {
  const toml::table t =
      parse("a = " + toml_numbers({1.5, -2.0, 1e-9}) + "\nb = " + toml_strings({"x", "y\"z"}) +
            "\nc = " + toml_vec2({0.25, -0.5}) + "\nd = " + toml_numbers({}));
  CHECK(t["a"][2].value<double>() == 1e-9);
  CHECK(t["b"][1].value<std::string>() == "y\"z");
  CHECK(t["c"][1].value<double>() == -0.5);
  CHECK(t["d"].as_array()->empty());
}

TEST_CASE(
    "toml format: exact degrees give the shortest value that converts back to the same radians") {
  CHECK(exact_degrees(deg_to_rad(90.0), deg_to_rad) == 90.0);
  CHECK(exact_degrees(deg_to_rad(12.5), deg_to_rad) == 12.5);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 2.0 * kPi);
  for (int i = 0; i < 500; ++i) {
    const double rad = u(rng);
    const double d = exact_degrees(rad, deg_to_rad);
    CHECK(std::abs(d - rad_to_deg(rad)) < 1e-9);
    if (deg_to_rad(d) != rad)
      CHECK(d == rad_to_deg(rad));  // fallback only when nothing converts back
  }
  CHECK(std::isnan(exact_degrees(std::nan(""), deg_to_rad)));
}
