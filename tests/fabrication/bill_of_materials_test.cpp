#include "fabrication/bill_of_materials.h"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace squama::fab;

namespace {

BillOfMaterials sample() {
  BillOfMaterials bom;
  bom.project = "demo";
  bom.parts = {{"head_chassis", "chassis", "stl/head_chassis.stl", 1, 4000.0, 12000.0, 500, "PLA"},
               {"rearward_scale", "scale", "stl/rearward_scale.stl", 21, 100.0, 250.0, 80, "TPU 95A"},
               {"LX-16A", "servo", "", 2, 0.0, 40500.0, 0, ""},
               {"M2 x 40 mm screw", "screw", "", 4, 0.0, 0.0, 0, "steel"}};
  bom.links = {{"head", "rearward", 90.0, 21, 24, 2, 1, 4, 3773.0, 72800.0, 67.5, 52.0, -19.5}};
  bom.links[0].alignment_rings = 2;
  bom.servos = {{"j1", "head", "tail", 1}, {"j2", "tail", "end", 2}};
  return bom;
}

}  // namespace

TEST_CASE(
    "bill of materials: filament counts printed parts times their count, never bought servos or screws") {
  CHECK(sample().printed_volume_mm3() == Approx(12000.0 + 21 * 250.0));
  BillOfMaterials empty;
  CHECK(empty.printed_volume_mm3() == 0.0);
}

TEST_CASE(
    "bill of materials: the JSON carries units, every part, link and servo, and the filament") {
  const nlohmann::json j = nlohmann::json::parse(bom_json(sample()));
  CHECK(j["project"] == "demo");
  CHECK(j["units"]["length"] == "mm");
  CHECK(j["units"]["angle"] == "deg");
  REQUIRE(j["parts"].size() == 4);
  CHECK(j["parts"][1]["count"] == 21);
  CHECK(j["parts"][1]["volume_mm3"].get<double>() == Approx(250.0));
  CHECK(j["parts"][2]["file"] == "");
  REQUIRE(j["links"].size() == 1);
  CHECK(j["links"][0]["orientation_deg"].get<double>() == Approx(90.0));
  CHECK(j["links"][0]["dropped_outside_margin"] == 2);
  CHECK(j["links"][0]["dropped_near_screws_or_joints"] == 1);
  CHECK(j["links"][0]["screws"] == 4);
  CHECK(j["links"][0]["alignment_rings"] == 2);
  CHECK(j["links"][0]["bay_volume_mm3"].get<double>() == Approx(72800.0));
  CHECK(j["links"][0]["ballast_g"].get<double>() == Approx(-19.5));
  REQUIRE(j["servos"].size() == 2);
  CHECK(j["servos"][1]["servo_id"] == 2);
  CHECK(j["servos"][1]["model"] == "LX-16A");
  CHECK(j["filament"]["volume_cm3"].get<double>() == Approx((12000.0 + 21 * 250.0) / 1000.0));
}

TEST_CASE(
    "bill of materials: the Markdown has one row per part, link and servo, bought parts marked") {
  const std::string md = bom_markdown(sample());
  CHECK_THAT(md, Catch::StartsWith("# Bill of materials: demo\n"));
  CHECK_THAT(md, Catch::Contains(
                     "| head_chassis | chassis | stl/head_chassis.stl | PLA | 1 | 4000.0 | 12000.0 |"));
  CHECK_THAT(md, Catch::Contains("| LX-16A | servo | (bought) | - | 2 |"));
  CHECK_THAT(md, Catch::Contains("| head | rearward | 90.0 | 21 | 24 | 2 | 1 |"));
  CHECK_THAT(md, Catch::Contains("| j2 | 2 | tail | end |"));
  CHECK_THAT(md, Catch::Contains("| M2 x 40 mm screw | screw | (bought) | steel | 4 |"));
  // A link heavier than the project's mass is said to be, not given negative ballast.
  CHECK_THAT(md, Catch::Contains("| head | 4 (2) | 3773 | 72.8 | 67.5 | 52.0 | 19.5 too heavy |"));
  CHECK_THAT(md, Catch::Contains("Estimated filament: 17250 mm³ = 17.25 cm³"));
}
