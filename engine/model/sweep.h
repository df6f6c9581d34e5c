// A study as data (`squama batch SWEEP.toml`, format in projects/sweeps/README.md):
// projects x methods x seeds, one run each of `squama design` or `squama
// codesign`, with command-line options for every run and overrides for the
// runs an entry selects (its options, and project settings set in a copy of
// the project file).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace squama {

// A scalar as written in the sweep file.
struct SweepValue {
  enum class Kind { number, integer, boolean, string };
  Kind kind = Kind::string;
  double number = 0.0;
  long long integer = 0;
  bool boolean = false;
  std::string string;
};

using SweepSettings = std::vector<std::pair<std::string, SweepValue>>;

struct SweepOverride {
  std::string method;     // empty: every method
  std::string project;    // empty: every project (else a path as resolved in Sweep::projects)
  SweepSettings options;  // command-line options ("designs" is --designs)
  SweepSettings set;      // project settings by dotted key ("optimizer.trust_region.side_init_deg")
  int line = 0;
};

struct Sweep {
  std::string file;  // the sweep file, for messages
  std::string name;
  std::string command;  // "design" or "codesign"
  std::vector<std::string>
      projects;  // paths, relative ones resolved against the sweep file's folder
  std::vector<std::string> methods;
  std::vector<std::uint64_t> seeds;
  std::string default_method;  // significance.md compares it with every other method
  std::string
      metric;  // the final metric: a key of eval.json (codesign) or best_design.json (design)
  std::string curve;  // design_history.csv column plotted against control steps
  double fraction_of_best =
      0.9;  // summary.md: control steps until the curve reaches this fraction of the best
  SweepSettings options;  // for every run
  std::vector<SweepOverride> overrides;
  int line_methods = 0;
};

}  // namespace squama
