// The largest robot a project file may describe: the planar kernel's fixed
// storage (engine/sim/kernel/) is sized for it, and the project reader
// refuses a larger one at the line of the first table beyond it.
#pragma once

namespace squama {

constexpr int kMaxLinks = 16;   // [[link]] tables
constexpr int kMaxObjects = 4;  // [[world.object]] tables

}  // namespace squama
