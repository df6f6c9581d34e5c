#include "engine/task/live_run.h"

#include <algorithm>
#include <cmath>

#include "engine/task/open_loop_gait.h"

namespace squama {

LiveRun::LiveRun(const SimModel& model, LiveRunOptions options)
    : options_(options), sim_(model), gait_(model.project().joints.size()) {
  set_speed(options_.speed);
  set_frame_dt(options_.frame_dt);
  options_.history_frames = std::max<size_t>(options_.history_frames, 2);
  reset();
}

void LiveRun::set_speed(double speed) { options_.speed = std::clamp(speed, 1e-3, 1e3); }

void LiveRun::set_frame_dt(double seconds) { options_.frame_dt = std::clamp(seconds, 0.0, 0.25); }

void LiveRun::reset() {
  sim_.reset();
  sim_goal_ = 0.0;
  history_.clear();
  error_.clear();
  playing_ = false;
  record();
  cursor_ = 0;
}

void LiveRun::record() {
  LiveFrame f;
  f.t = sim_.time();
  sim_.link_poses(f.links);
  f.com = sim_.center_of_mass();
  sim_.contact_forces(force_buffer_);
  const std::vector<ContactPoint>& contacts = sim_.model().contacts();
  f.forces.reserve(contacts.size());
  for (size_t c = 0; c < contacts.size(); ++c)
    f.forces.push_back({f.links[contacts[c].link].to_world(contacts[c].local), force_buffer_[c]});
  history_.push_back(std::move(f));
  if (history_.size() > options_.history_frames) history_.pop_front();
  cursor_ = history_.size() - 1;
}

void LiveRun::simulate(double seconds) {
  if (!error_.empty() || seconds <= 0) return;
  const Project& p = sim_.model().project();
  const double h = p.sim.time_step;
  sim_goal_ += seconds;
  const long target_steps = std::lround(sim_goal_ / h);
  try {
    while (sim_.steps_taken() < target_steps) {
      if (p.task.type == TaskType::open_loop) {
        gait_references(p, sim_.time(), gait_);
        sim_.set_targets(gait_);
      }
      sim_.step();
    }
  } catch (const SimulationDiverged& e) {
    error_ = e.what();
    playing_ = false;
    return;
  }
  record();
}

void LiveRun::step_frame() {
  const double dt = options_.frame_dt * options_.speed;
  if (cursor_ + 1 < history_.size()) {
    // Replaying: move through recorded frames, then simulate what is missing.
    // At least one frame per call, so frames recorded at a higher speed still play.
    const double goal = history_[cursor_].t + dt;
    ++cursor_;
    while (cursor_ + 1 < history_.size() && history_[cursor_ + 1].t <= goal + 1e-9) ++cursor_;
    return;
  }
  simulate(dt);
}

void LiveRun::tick() {
  if (playing_) step_frame();
}

void LiveRun::simulate_to(double t) {
  cursor_ = history_.size() - 1;
  if (t > sim_goal_) simulate(t - sim_goal_);
}

void LiveRun::scrub(size_t index) { cursor_ = std::min(index, history_.size() - 1); }

void LiveRun::scrub_to_time(double t) {
  auto after = std::upper_bound(history_.begin(), history_.end(), t + 1e-9,
                                [](double v, const LiveFrame& f) { return v < f.t; });
  cursor_ = after == history_.begin() ? 0 : static_cast<size_t>(after - history_.begin()) - 1;
}

std::vector<Vec2> LiveRun::com_trace() const {
  std::vector<Vec2> out;
  out.reserve(cursor_ + 1);
  for (size_t i = 0; i <= cursor_; ++i) out.push_back(history_[i].com);
  return out;
}

}  // namespace squama
