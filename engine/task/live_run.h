// The driver behind the workbench's live simulation view and `squama render
// --view simulation` without a trajectory: it runs a project's open-loop gait
// frame by frame (play, pause, step, speed) and keeps a bounded history of
// sampled frames so that the view can scrub back and replay exactly what was
// simulated. Plain engine code: no GUI, testable frame by frame.
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "engine/model/link_pose.h"
#include "engine/sim/simulator.h"

namespace squama {

// Friction on one contact point, world frame.
struct ContactForce {
  Vec2 at;     // m, the contact point
  Vec2 force;  // N
};

// What the view shows at one instant.
struct LiveFrame {
  double t = 0.0;                    // s, simulated time
  std::vector<LinkPose> links;       // one per link
  Vec2 com;                          // m
  std::vector<ContactForce> forces;  // model().contacts() order
  std::vector<Vec2> targets;         // task targets (empty for open-loop gaits)
};

struct LiveRunOptions {
  double frame_dt = 1.0 / 30.0;  // s of wall time per frame
  double speed = 1.0;            // simulated seconds per wall second
  size_t history_frames = 4000;  // oldest frames are dropped beyond this
};

class LiveRun {
 public:
  // `model` must outlive the run. Starts paused at t = 0 with one frame.
  explicit LiveRun(const SimModel& model, LiveRunOptions options = {});

  const SimModel& model() const { return sim_.model(); }
  const LiveRunOptions& options() const { return options_; }
  void set_speed(double speed);           // clamped to 1e-3..1e3
  void set_frame_dt(double seconds);      // clamped to 0..0.25 s (the GUI passes its frame time)
  bool playing() const { return playing_; }
  void set_playing(bool playing) { playing_ = playing && error_.empty(); }
  // Non-empty after the simulation diverged (the run is then paused for good).
  const std::string& error() const { return error_; }

  // Back to t = 0 (initial state), history cleared, paused.
  void reset();
  // One GUI frame: when playing, shown time moves by frame_dt * speed —
  // through the history when the view was scrubbed back, by simulating
  // when it is at the newest frame.
  void tick();
  // One frame forward whatever the play state (the Step button).
  void step_frame();
  // Simulates until the simulated time reaches `t` (to the nearest step),
  // recording one frame there, and shows it. Times already past are ignored.
  void simulate_to(double t);

  // History, oldest first; the shown frame is frame(cursor()).
  size_t frame_count() const { return history_.size(); }
  const LiveFrame& frame(size_t i) const { return history_[i]; }
  size_t cursor() const { return cursor_; }
  const LiveFrame& current() const { return history_[cursor_]; }
  // Shows an earlier frame (clamped to the history).
  void scrub(size_t index);
  // Shows the latest frame at or before `t`.
  void scrub_to_time(double t);
  // COM path from the oldest kept frame up to the shown one.
  std::vector<Vec2> com_trace() const;
  // Time of the simulator (the newest frame).
  double sim_time() const { return sim_.time(); }

 private:
  void simulate(double seconds);
  void record();

  LiveRunOptions options_;
  Simulator sim_;
  std::deque<LiveFrame> history_;
  size_t cursor_ = 0;
  bool playing_ = false;
  std::string error_;
  double sim_goal_ = 0.0;  // s, accumulated requested time (keeps fractional steps)
  std::vector<double> gait_;
  std::vector<Vec2> force_buffer_;
};

}  // namespace squama
