// What every robot fabricate() builds shares: a link or joint name as a
// file name, the shipped meshes it loads (scale parts, the servo), and the
// printed parts as they are collected: each one's STL, flat side down, its
// bill-of-materials row and its copies on the print plates, then the
// finishing files (plates/*.3mf, assembly.3mf, bom.json, bom.md).
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "fabrication/chassis_layout.h"
#include "fabrication/chassis_params.h"
#include "fabrication/fabricate.h"
#include "fabrication/print_plates.h"
#include "fabrication/tri_mesh.h"

namespace squama::fab {

inline constexpr double kPlaDensity = 1.24e-3;  // g/mm^3
inline constexpr double kTpuDensity = 1.21e-3;

// TPU's density for a material naming it, else PLA's.
double density_of(const std::string& material);

// `name` with every character but [A-Za-z0-9._-] replaced by '_'.
std::string file_stem(const std::string& name);

// A shipped part mesh (millimetres on disk) in metres, validated; UserError
// naming `source` and `field` when it is missing or not a solid.
TriMesh load_part_mesh(const std::filesystem::path& file, const std::string& source,
                       const std::string& field);

// The scale's mesh in its print frame (meshes/README.md), checked against
// the keyed slot of `lay`: UserError naming the scale's file when it has no
// flange that holds it or its plug does not fit the slot one way only.
TriMesh load_scale_mesh(const ScaleType& scale, const ChassisLayout& lay,
                        const ChassisParams& params);

// A generated part without the micrometre slivers its cuts can leave
// (short_edges.h), when removing them keeps it a valid solid.
TriMesh tidy(const TriMesh& metres);

// A BOM row for a mesh in millimetres.
BomPart part_entry(const std::string& name, const std::string& kind, const std::string& file,
                   int count, const TriMesh& mm);

// The M2 screw through `through_mm` of a stack whose bottom `chassis_mm`
// is tapped: the longest stock length whose tip stays inside and that bites
// at least 1.5 mm, else a threaded rod cut to length with a nut on top.
std::string screw_name(double through_mm, double chassis_mm);

// BomLink's printed contact patch: every scale footprint (its slot less the
// clearance, less the key chamfers) as a point load at its slot centre,
// against the simulated contact points.
void set_contact_patch(const Project& project, const Link& link, const ChassisLayout& layout,
                       const ChassisParams& params, BomLink& entry);

class PartFiles {
 public:
  PartFiles(const Project& project, FabricationResult& result) : project_(project), r_(result) {}

  // Writes stl/<stem>.stl (PLA) from a part in metres, printed upside down
  // when `flip`; its file name colliding with another part's is a UserError
  // at `line`. Returns its volume, mm^3.
  double add(const std::string& stem, const std::string& kind, const TriMesh& metres, bool flip,
             int line);
  // Parts added so far, and part k as written (mm, print orientation).
  size_t size() const { return printed_.size(); }
  const TriMesh& print_mesh(size_t k) const { return printed_[k].mesh; }
  // The part added last is printed `count` times.
  void set_last_count(int count);
  // One file per scale type, counted once per slot of every link that
  // carries it (result.layouts, per link).
  void add_scales(const std::map<std::string, TriMesh>& scale_mesh, const ScaleLibrary& scales);
  // The bought servos' row (their envelope's volume).
  void add_servos(const TriMesh& servo, int count);
  // The print plates, assembly.3mf (result.assembly) and the BOM files.
  void finish(const ChassisParams& params);

 private:
  const Project& project_;
  FabricationResult& r_;
  std::vector<PrintedPart> printed_;
  std::set<std::string> stems_;
};

}  // namespace squama::fab
