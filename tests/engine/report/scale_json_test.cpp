#include "engine/report/scale_json.h"

#include <catch2/catch.hpp>

#include "scale_library_fixture.h"

using namespace squama;

TEST_CASE(
    "scale json: a scale carries its profile, effective profile, footprint, mesh and polygon") {
  const ScaleType& s = test::shipped_scales().at("rearward");
  const nlohmann::json j = scale_json(s);
  CHECK(j["id"] == "rearward");
  REQUIRE(j["mu"].size() == 8);
  for (size_t k = 0; k < 8; ++k) CHECK(j["mu"][k] == s.mu[k]);
  REQUIRE(j["mu_effective"].size() == 8);
  for (size_t k = 0; k < 8; ++k) CHECK(j["mu_effective"][k].get<double>() <= s.mu[k] + 1e-12);
  CHECK(j["footprint_mm"][0] == s.footprint_length_mm);
  CHECK(j["mesh"] == s.mesh);
  CHECK(j["polygon"].size() == static_cast<size_t>(s.polygon.count));
  CHECK(j.contains("mu_std") == s.mu_std.has_value());
}

TEST_CASE("scale json: the library lists every scale in id order with its directory") {
  const nlohmann::json j = scale_library_json(test::shipped_scales());
  CHECK(j["dir"] == test::shipped_scales().dir().string());
  REQUIRE(j["scales"].size() == test::shipped_scales().ids().size());
  for (size_t i = 0; i < j["scales"].size(); ++i)
    CHECK(j["scales"][i]["id"] == test::shipped_scales().ids()[i]);
}
