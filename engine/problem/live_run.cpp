#include "engine/problem/live_run.h"

#include <algorithm>
#include <cmath>

#include "engine/task/open_loop_gait.h"

namespace squama {

LiveRun::LiveRun(const SimModel& model, LiveRunOptions options, ActionRule policy)
    : options_(options), gait_(model.project().joints.size()) {
  const TaskType type = model.project().task.type;
  if (is_policy_task(type)) {
    const std::vector<double>& design = model.project().design.orientation;
    if (type == TaskType::point_navigation) {
      auto nav = std::make_unique<PointNavigation>(model, design);
      nav_ = nav.get();
      phased_ = nav.get();
      task_ = std::move(nav);
    } else if (type == TaskType::ski) {
      auto ski = std::make_unique<Ski>(model, design);
      phased_ = ski.get();
      ski_ = ski.get();
      task_ = std::move(ski);
    } else {
      auto delivery = std::make_unique<Delivery>(model, design);
      phased_ = delivery.get();
      delivery_ = delivery.get();
      task_ = std::move(delivery);
    }
    policy_ = std::move(policy);
    obs_.resize(task_->observation_size());
    action_.resize(task_->action_size());
  } else {
    sim_ = std::make_unique<Simulator>(model);
  }
  set_speed(options_.speed);
  set_frame_dt(options_.frame_dt);
  options_.history_frames = std::max<size_t>(options_.history_frames, 2);
  reset();
}

void LiveRun::set_speed(double speed) {
  options_.speed = std::clamp(speed, 1e-3, 1e3);
}

void LiveRun::set_frame_dt(double seconds) {
  options_.frame_dt = std::clamp(seconds, 0.0, 0.25);
}

const char* LiveRun::controller() const {
  if (task_) return policy_ ? "policy" : "zero actions (no policy)";
  return model().project().task.type == TaskType::open_loop ? "open-loop gait" : "rest angles held";
}

void LiveRun::reset() {
  if (task_) {
    rng_ = Rng(options_.seed, options_.episode);
    task_->reset(rng_);
    phase_ = 0;
  } else {
    sim_->reset();
  }
  sim_goal_ = 0.0;
  delivered_at_ = -1.0;
  history_.clear();
  error_.clear();
  playing_ = false;
  record();
  cursor_ = 0;
}

void LiveRun::record() {
  const Simulator& sim = this->sim();
  LiveFrame f;
  f.t = sim.time();
  sim.link_poses(f.links);
  sim.link_transforms(f.bodies);
  if (!sim.model().contact_mode())  // planar bodies move in z = 0: show them resting on the ground
    for (size_t i = 0; i < f.bodies.size(); ++i)
      f.bodies[i].p[2] += 0.5 * sim.model().project().links[i].height;
  f.com = sim.center_of_mass();
  sim.contact_forces(force_buffer_);
  if (nav_) {
    f.targets.push_back(nav_->target());
    f.targets_reached = nav_->nav_metrics().targets_reached;
  }
  if (ski_) f.targets.push_back(ski_->target());
  f.delivered_at = delivered_at_;
  sim.object_poses(f.objects);
  const std::vector<ContactPoint>& contacts = sim.model().contacts();
  const int n = sim.model().link_count();
  f.forces.reserve(contacts.size());
  for (size_t c = 0; c < contacts.size(); ++c) {
    const int body = contacts[c].link;
    // An object's contact points sit in its centre-of-mass frame.
    const Vec2 at = body < n
                        ? f.links[body].to_world(contacts[c].local)
                        : f.objects[body - n].to_world(
                              sim.model().object_mass_properties(body - n).com + contacts[c].local);
    f.forces.push_back({at, force_buffer_[c]});
  }
  history_.push_back(std::move(f));
  if (history_.size() > options_.history_frames) history_.pop_front();
  cursor_ = history_.size() - 1;
}

void LiveRun::physics_step() {
  if (task_) {
    if (phase_ == 0) {
      task_->observe(obs_.data());
      std::fill(action_.begin(), action_.end(), 0.0);
      if (policy_) policy_(obs_.data(), action_.data());
      phased_->begin_step(action_.data());
    }
    phased_->advance();
    if (++phase_ == phased_->steps_per_control()) {
      // Rewards and the episode limit do not matter here; a delivered
      // object stays where it is while the robot goes on.
      phased_->finish_step(rng_);
      phase_ = 0;
      if (delivery_ && delivery_->delivered() && delivered_at_ < 0) delivered_at_ = sim().time();
    }
    return;
  }
  const Project& p = sim_->model().project();
  if (p.task.type == TaskType::open_loop) {
    gait_references(p, sim_->time(), gait_);
    sim_->set_targets(gait_);
  }
  sim_->step();
}

void LiveRun::simulate(double seconds) {
  if (!error_.empty() || seconds <= 0) return;
  const double h = model().project().sim.time_step;
  sim_goal_ += seconds;
  const long target_steps = std::lround(sim_goal_ / h);
  try {
    while (sim().steps_taken() < target_steps) physics_step();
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

void LiveRun::scrub(size_t index) {
  cursor_ = std::min(index, history_.size() - 1);
}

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

std::vector<std::vector<Vec2>> LiveRun::object_traces() const {
  std::vector<std::vector<Vec2>> out(history_[cursor_].objects.size());
  for (auto& trace : out) trace.reserve(cursor_ + 1);
  for (size_t i = 0; i <= cursor_; ++i)
    for (size_t k = 0; k < out.size() && k < history_[i].objects.size(); ++k)
      out[k].push_back(history_[i].objects[k].origin());
  return out;
}

}  // namespace squama
