// The parts to show in a fabrication preview, coloured by kind, from a
// `squama fabricate` output directory or generated in memory from a project.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/model/project.h"
#include "engine/scale/scale_library.h"
#include "engine/scene/orbit_scene.h"
#include "fabrication/mesh_io.h"

namespace squama::fab {

enum class PartKind { chassis, panel, body, adapter, scale, servo, other };

// By the names fabricate() gives: "<link>_chassis", "<link>_bottom_panel",
// "<link>_upper_panel", "<link>_top_cover", "<link>_body", "<link>_scale_<n>",
// "<joint>_horn_adapter", "<joint>_spacer_<k>", "servo_<joint>"; on legs
// "<body>_lid", "<joint>_leg", "<joint>_retainer".
PartKind part_kind(const std::string& name);
scene::Color part_color(PartKind kind);

// Reads a fabricate output directory: assembly.3mf with part names from
// bom.json, else every stl/*.stl laid out along +x. UserError naming the
// directory when it holds neither.
std::vector<NamedMesh> read_fabrication_dir(const std::filesystem::path& dir);

// Runs fabricate() on the project's design and returns its assembly (mm).
std::vector<NamedMesh> generate_assembly(const Project& project, const ScaleLibrary& scales);

std::vector<scene::MeshPart> preview_parts(const std::vector<NamedMesh>& meshes);

// The parts of one link: its stack and scales, the servos it seats (and on
// legs the legs and retainers holding them) and the adapter parts of the
// joint it hangs from. UserError naming the link when
// the project has no such link.
std::vector<NamedMesh> parts_of_link(const Project& project, const std::string& link,
                                     const std::vector<NamedMesh>& meshes);

// An exploded view: every part lifted by `gap_mm` times its level in the
// stack (retainers -2, scales and a leg's servo -1, chassis and legs 0,
// bottom panel 1, body and servo 2, upper panel 3, top cover and lid 4, servo
// caps 5, spacers 6, adapter 7).
std::vector<NamedMesh> exploded(std::vector<NamedMesh> meshes, double gap_mm);

}  // namespace squama::fab
