#include "fabrication/three_mf.h"

#include <minizip/unzip.h>
#include <catch2/catch.hpp>

#include "engine/util/atomic_file.h"
#include "fabrication/mesh_primitives.h"
#include "test_paths.h"

using namespace squama;
using namespace squama::fab;

namespace {

// One entry of a zip file ("" when it has none of that name).
std::string zip_entry(const std::filesystem::path& zip, const char* name) {
  unzFile z = unzOpen64(zip.string().c_str());
  REQUIRE(z != nullptr);
  std::string out;
  if (unzLocateFile(z, name, 1) == UNZ_OK && unzOpenCurrentFile(z) == UNZ_OK) {
    char buf[4096];
    for (int n; (n = unzReadCurrentFile(z, buf, sizeof buf)) > 0;) out.append(buf, n);
    unzCloseCurrentFile(z);
  }
  unzClose(z);
  return out;
}

}  // namespace

TEST_CASE(
    "three mf: a package of content types, relationships and a millimetre model with named "
    "objects") {
  const std::vector<ThreeMfPart> parts = {
      {"head_chassis", box_mesh({0, 0, 0}, {10, 4, 3})},
      {"servo_j1 <A&B>", box_mesh({20, 0, 0}, {30, 4, 6}), false}};
  const auto file = test::temp_dir("three_mf") / "parts.3mf";
  write_file_atomic(file, three_mf_bytes(parts));
  CHECK_THAT(zip_entry(file, "[Content_Types].xml"),
             Catch::Contains("3dmanufacturing-3dmodel+xml"));
  CHECK_THAT(zip_entry(file, "_rels/.rels"), Catch::Contains("Target=\"/3D/3dmodel.model\""));
  const std::string model = zip_entry(file, "3D/3dmodel.model");
  CHECK_THAT(model, Catch::Contains("unit=\"millimeter\""));
  CHECK_THAT(model, Catch::Contains("<object id=\"1\" name=\"head_chassis\" type=\"model\">"));
  CHECK_THAT(model, Catch::Contains("name=\"servo_j1 &lt;A&amp;B&gt;\""));  // escaped
  // Each object about its bottom centre, its item translating it back; the
  // servo drawn but not printed.
  CHECK_THAT(model,
             Catch::Contains(
                 "<item objectid=\"1\" transform=\"1 0 0 0 1 0 0 0 1 5 2 0\" printable=\"1\"/>"));
  CHECK_THAT(model,
             Catch::Contains(
                 "<item objectid=\"2\" transform=\"1 0 0 0 1 0 0 0 1 25 2 0\" printable=\"0\"/>"));
  CHECK_THAT(model, Catch::Contains("<vertex x=\"-5\" y=\"-2\" z=\"0\"/>"));
}

TEST_CASE("three mf: the same parts give the same bytes") {
  const std::vector<ThreeMfPart> parts = {{"a", cylinder_mesh({0, 5}, 1.0, 0.0, 2.0, 12)}};
  CHECK(three_mf_bytes(parts) == three_mf_bytes(parts));
}
