// The driver behind the workbench's live simulation view and `squama render
// --view simulation` without a trajectory: it runs a project frame by frame
// (play, pause, step, speed) and keeps a bounded history of sampled frames so
// that the view can scrub back and replay exactly what was simulated. Plain
// engine code: no GUI, testable frame by frame.
//
// What moves the joints depends on the project's task: an open-loop gait is
// followed; point navigation runs the task (paper Sec. 7: targets drawn from
// options.seed and options.episode, regenerated on arrival, no episode
// limit) and delivery runs its task (the object placed from the same), each with a policy's action
// rule, or with zero actions (joints held mid-range) when there is no policy;
// any other task holds the rest angles.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "engine/learn/evaluate.h"
#include "engine/model/link_pose.h"
#include "engine/sim/simulator.h"
#include "engine/task/delivery.h"
#include "engine/task/ski.h"
#include "engine/task/point_navigation.h"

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
  std::vector<LinkPose3> bodies;     // the same links in 3D (lift and tilt in contact mode)
  std::vector<LinkPose> objects;     // planar mode: one per [[world.object]], its frame
  Vec2 com;                          // m
  std::vector<ContactForce> forces;  // model().contacts() order
  std::vector<Vec2> targets;         // task targets (empty for open-loop gaits)
  int targets_reached = 0;           // point navigation: arrivals so far
  double delivered_at = -1.0;  // delivery: s, when the object first reached the zone (< 0: not yet)
};

struct LiveRunOptions {
  double frame_dt = 1.0 / 30.0;  // s of wall time per frame
  double speed = 1.0;            // simulated seconds per wall second
  size_t history_frames = 4000;  // oldest frames are dropped beyond this
  std::uint64_t seed = 1;        // point navigation: target placement; delivery: the object's
  // The task is reset from Rng(seed, episode): the same start as episode
  // `episode` of `squama eval --seed seed` (evaluate() seeds episode k so).
  std::uint64_t episode = 0;
};

class LiveRun {
 public:
  // `model` must outlive the run. Starts paused at t = 0 with one frame.
  // `policy` (point navigation and delivery; ignored otherwise) maps the task's
  // observation to actions; null means zero actions.
  explicit LiveRun(const SimModel& model, LiveRunOptions options = {}, ActionRule policy = nullptr);

  const SimModel& model() const { return sim().model(); }
  // What drives the joints, for the view's caption: "open-loop gait",
  // "policy", "zero actions (no policy)" or "rest angles held".
  const char* controller() const;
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
  // Each object's path (its frame origin), over the same frames.
  std::vector<std::vector<Vec2>> object_traces() const;
  // Time of the simulator (the newest frame).
  double sim_time() const { return sim().time(); }

 private:
  const Simulator& sim() const { return phased_ ? phased_->simulator() : *sim_; }
  void simulate(double seconds);
  void physics_step();
  void record();

  LiveRunOptions options_;
  std::unique_ptr<Simulator> sim_;       // open loop / rest angles
  std::unique_ptr<Environment> task_;    // a policy task (owns its simulator)
  PhasedTask* phased_ = nullptr;          // task_ stepped in phases
  PointNavigation* nav_ = nullptr;        // task_ when it is point navigation (its target)
  Ski* ski_ = nullptr;                    // task_ when it is skiing (its target)
  Delivery* delivery_ = nullptr;          // task_ when it is delivery
  double delivered_at_ = -1.0;            // s, first arrival in the zone (< 0: not yet)
  ActionRule policy_;
  Rng rng_;
  int phase_ = 0;  // physics steps into the current control step
  std::vector<double> obs_, action_;
  std::deque<LiveFrame> history_;
  size_t cursor_ = 0;
  bool playing_ = false;
  std::string error_;
  double sim_goal_ = 0.0;  // s, accumulated requested time (keeps fractional steps)
  std::vector<double> gait_;
  std::vector<Vec2> force_buffer_;
};

}  // namespace squama
