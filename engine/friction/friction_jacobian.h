// Derivative of the friction force with respect to the sliding velocity, for
// the linearly implicit step (sim/simulator.cpp): near rest and near a tie
// between polygon vertices the regularized law is stiff, and an explicit step
// chatters. Treating -df/dv implicitly keeps the 1 ms step converged.
#pragma once

#include "engine/friction/friction_law.h"

namespace squama {

// Row-major 2x2: [xx xy; yx yy].
struct Mat2 {
  double xx = 0, xy = 0, yx = 0, yy = 0;
};

enum class JacobianPart {
  full,   // the exact derivative
  speed,  // only the speed regularization's part: d s(|v|)/dv, direction held fixed
};

// df/dv [N/(m/s)] of friction_force(polygon, law, v, c, s, fn), in the same
// frame as v. The smoothed support contributes -(1/(T|v|)) Cov_w(p) (I - v^v^T);
// the exact rule has zero angular derivative away from ties.
//
// The simulator uses JacobianPart::speed: the angular part is large only
// within ~T of a tie between vertices, and linearizing across that kink
// over-damps (measured: a 5-link sine gait 8% off its small-step reference
// with it, 1.3% without).
Mat2 friction_force_jacobian(const FrictionPolygon& polygon, const FrictionLaw& law, Vec2 v,
                             double c, double s, double fn, JacobianPart part = JacobianPart::full);

// The JacobianPart::speed derivative from an already evaluated force:
// fn * s'(|v|) * g v^T, with g the support per unit normal force (the force
// is fn * s(|v|) * g), all in the frame of v.
Mat2 speed_regularization_jacobian(Vec2 v, Vec2 g, double fn, double eps);

}  // namespace squama
