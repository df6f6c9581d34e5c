// Fabrication constants for chassis plates and scale plugs (metres; nominal
// values for FDM printing with a 0.4 mm nozzle, M2 screws, LX-16A servos).
#pragma once

namespace squama::fab {

struct ChassisParams {
  double plate_thickness = 3e-3;     // also the height of a scale's plug
  double scale_flange = 1e-3;        // thickness of the flange below a scale part's plug (print frame),
                                     // which rests on the plate's top face once mounted
  double scale_flange_overhang = 1e-3;  // the flange's reach beyond the footprint, per side
  double slot_clearance = 0.2e-3;    // per side, between scale plug and slot wall
  double key_chamfer = 3e-3;         // 45 deg chamfer legs on a plug's two +x corners (the key)
  double slot_web = 2e-3;            // material left between neighbouring slots
  double edge_margin = 2e-3;         // material left between a slot and the plate edge
  double mount_hole_diameter = 2.4e-3;  // M2 clearance
  double mount_hole_spacing = 8e-3;  // the two holes of a mount, across the link (y)
  double mount_inset = 6e-3;         // a mount's centre stays this far inside the plate edge
  double mount_keepout = 7e-3;       // no slot comes closer than this to a mount centre
  int hole_segments = 24;            // facets of a round hole
  double bed_x = 0.22;               // print bed the plates are arranged on (plates/*.3mf)
  double bed_y = 0.22;
  double bed_gap = 5e-3;             // between parts on a plate, and from the bed's edge
};

}  // namespace squama::fab
