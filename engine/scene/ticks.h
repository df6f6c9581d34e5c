// Axis ticks for charts and grids: round steps (1, 2 or 5 times a power of ten).
#pragma once

#include <string>
#include <vector>

namespace squama::scene {

// The smallest round step >= `raw` (raw > 0; 1 for anything else).
double nice_step(double raw);

// Round tick values covering [lo, hi] with about `count` intervals; the first
// tick is <= lo and the last >= hi.
std::vector<double> nice_ticks(double lo, double hi, int count);

// A short label for a tick value at the given step ("0.25", "-2", "1e-05";
// steps of a thousand and more in k or M: "20k", "120k", "1.5M").
std::string tick_label(double value, double step);

}  // namespace squama::scene
