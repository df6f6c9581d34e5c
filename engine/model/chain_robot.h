// A serial chain robot built in code: the benchmark robot of `squama bench sim`
// and a fixture for tests. N identical links along -x from the head, joined at
// their ends, every link's scale oriented along the link.
#pragma once

#include <string>

#include "engine/model/project.h"

namespace squama {

struct ChainSpec {
  int links = 5;
  double length = 0.1, width = 0.02, height = 0.02, mass = 0.1;  // m, kg
  std::string scale = "directional";
  double kp = 5.0, kd = 0.02;  // servo gains
  // Travelling sine gait: amplitude, frequency, phase lag per joint.
  double amplitude_deg = 60.0, frequency = 2.0, phase_lag_deg = 60.0;
  std::string wave = "sine";  // or "square"
};

// The project (source_file "<chain N>"); passes the same validation as a file.
Project make_chain_robot(const ChainSpec& spec);

}  // namespace squama
