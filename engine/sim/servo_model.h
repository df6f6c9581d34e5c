// The hinge servo: an LX-16A-class position servo. Its internal setpoint slews
// toward the commanded target at the servo's maximum speed (a real position
// servo cannot jump), and a PID with torque saturation tracks the setpoint.
// The simulator treats the P and D terms implicitly (see sim/stepper.cpp), so
// stiff gains and step-like commands (the paper's +-90 deg square wave) stay
// stable at the default step.
#pragma once

#include <algorithm>
#include <cmath>

namespace squama {

struct ServoParams {
  double kp = 5.0;     // N*m/rad
  double ki = 0.0;     // N*m/(rad*s)
  double kd = 0.02;    // N*m*s/rad
  double torque_limit = 1.67;  // N*m
  double max_speed = 5.24;     // rad/s, setpoint slew rate
  double lower = -2.0944, upper = 2.0944;  // rad
};

// Hard joint stops beyond the limits: a stiff one-sided spring-damper.
constexpr double kStopStiffness = 20.0;  // N*m/rad
constexpr double kStopDamping = 0.05;    // N*m*s/rad

// Moves a setpoint toward target by at most max_speed * dt.
inline double slew(double setpoint, double target, double max_speed, double dt) {
  double step = max_speed * dt;
  return setpoint + std::clamp(target - setpoint, -step, step);
}

struct ServoTorque {
  double torque = 0.0;    // N*m applied to the joint (child relative to parent)
  double implicit_d = 0.0;  // d(torque)/d(rate), negated: damping the stepper treats implicitly
  double implicit_k = 0.0;  // d(torque)/d(angle), negated: stiffness the stepper treats implicitly
};

// Torque for joint angle q, rate u, setpoint s and integral of the error.
// Saturated torque has no implicit part (its derivative is zero).
inline ServoTorque servo_torque(const ServoParams& p, double s, double q, double u, double integral) {
  ServoTorque out;
  double pid = p.kp * (s - q) + p.ki * integral - p.kd * u;
  if (std::abs(pid) < p.torque_limit) {
    out.torque = pid;
    out.implicit_k = p.kp;
    out.implicit_d = p.kd;
  } else {
    out.torque = std::copysign(p.torque_limit, pid);
  }
  double over = q > p.upper ? q - p.upper : (q < p.lower ? q - p.lower : 0.0);
  if (over != 0.0) {
    out.torque += -kStopStiffness * over - kStopDamping * u;
    out.implicit_k += kStopStiffness;
    out.implicit_d += kStopDamping;
  }
  return out;
}

}  // namespace squama
