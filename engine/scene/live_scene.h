// The simulation view of one live frame: the robot at the frame's link
// poses, the COM path so far, a friction arrow at every contact point and
// the task's targets (with the arrivals so far in the title). Seen from
// above, or in 3D (robot3d_scene.h) for contact mode.
#pragma once

#include <vector>

#include "engine/model/project.h"
#include "engine/scene/orbit_scene.h"
#include "engine/scene/scene.h"
#include "engine/problem/live_run.h"

namespace squama::scene {

// Arrow length per newton chosen so that a contact's full weight (mu = 1)
// draws as 40% of the mean link length.
double force_arrow_scale(const Project& project);

// `object_traces`: the objects' paths (LiveRun::object_traces), drawn in
// the object colour.
Scene live_frame_scene(const Project& project, const LiveFrame& frame,
                       const std::vector<Vec2>& com_trace,
                       std::vector<std::vector<Vec2>> object_traces = {});
Scene live_frame_scene3d(const Project& project, const LiveFrame& frame,
                         const std::vector<Vec2>& com_trace, const OrbitCamera& camera,
                         std::vector<std::vector<Vec2>> object_traces = {});

// The shown frame of `run` with its COM trace.
Scene live_run_scene(const LiveRun& run);
Scene live_run_scene3d(const LiveRun& run, const OrbitCamera& camera);

// Simulates `run` forward to time t [s], recording a frame every
// max(min_period, t / 2000) s so the COM trace is smooth, and returns the
// scene at t (at the newest frame when t is already past).
Scene live_scene_at(LiveRun& run, double t, double min_period = 0.01);
Scene live_scene3d_at(LiveRun& run, double t, const OrbitCamera& camera, double min_period = 0.01);

}  // namespace squama::scene
