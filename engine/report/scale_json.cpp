#include "engine/report/scale_json.h"

namespace squama {

nlohmann::json scale_json(const ScaleType& s) {
  nlohmann::json j;
  j["id"] = s.id;
  j["description"] = s.description;
  j["provenance"] = s.provenance;
  j["mu"] = s.mu;
  j["mu_effective"] = effective_profile(s.polygon);
  if (s.mu_std) j["mu_std"] = *s.mu_std;
  j["footprint_mm"] = {s.footprint_length_mm, s.footprint_width_mm};
  j["mesh"] = s.mesh;
  j["source_file"] = s.source_file;
  nlohmann::json verts = nlohmann::json::array();
  for (int i = 0; i < s.polygon.count; ++i) verts.push_back({s.polygon.vertex[i].x, s.polygon.vertex[i].y});
  j["polygon"] = verts;
  return j;
}

nlohmann::json scale_library_json(const ScaleLibrary& scales) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& id : scales.ids()) arr.push_back(scale_json(scales.at(id)));
  return {{"dir", scales.dir().string()}, {"scales", arr}};
}

}  // namespace squama
