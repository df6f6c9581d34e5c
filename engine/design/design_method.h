// A design proposer behind one small interface (ask / tell): it proposes
// scale orientations for the free links and is told their scores (higher is
// better). Every random draw comes from the Rng handed to propose(), so a
// search is reproducible from its seed, and replaying the same scores
// reproduces the same proposals (how a search resumes).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "engine/util/rng.h"
#include "engine/model/project.h"

namespace squama {

using DesignVector = std::vector<double>;  // radians in [0, 2 pi), one per free link

class DesignMethod {
 public:
  virtual ~DesignMethod() = default;
  // Up to `count` designs to evaluate next (at least one).
  virtual std::vector<DesignVector> propose(int count, Rng& rng) = 0;
  // Scores of designs (proposed or not; e.g. the project's own design first).
  virtual void observe(const std::vector<DesignVector>& designs, const std::vector<double>& scores) = 0;
  // The trust region's side [rad] (NaN for methods without one) and the
  // number of restarts so far, for the design history.
  virtual double region_length() const { return std::numeric_limits<double>::quiet_NaN(); }
  virtual int restarts() const { return 0; }
  // Whether propose() is a function of the Rng and the scores told so far:
  // then a resumed run replays it; otherwise (an external program) the
  // recorded designs are told again without asking.
  virtual bool replayable() const { return true; }
};

// "trust_region": TuRBO-1 with a periodic GP and Thompson sampling over
// settings.candidates points in the region; each restart begins with a
// Latin hypercube of 2 * dims designs. With `local`, as co-design needs it
// (consecutive designs must stay close for the controller to carry over),
// there is no global Latin hypercube: until the GP has two points, designs
// are drawn uniformly in the region around the best one, and a restart
// keeps the best design and starts the region afresh around it.
std::unique_ptr<DesignMethod> make_trust_region_method(int dims, const TrustRegionSettings& settings,
                                                       bool local = false);
// "bo": global GP with expected improvement over `candidates` uniform points;
// batches by the kriging believer. Begins with a Latin hypercube of 2 * dims.
std::unique_ptr<DesignMethod> make_global_bo_method(int dims, int candidates);
// "random": uniform designs.
std::unique_ptr<DesignMethod> make_random_method(int dims);

// The names make_design_method accepts (with the project's `_rl` spellings);
// `local` as for make_trust_region_method.
std::unique_ptr<DesignMethod> make_design_method(const std::string& name, int dims, const OptimizerSettings& settings,
                                                 bool local = false);

}  // namespace squama
