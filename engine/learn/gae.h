// Generalized advantage estimation over one environment's trajectory.
#pragma once

namespace squama {

// done[t] != 0: the episode ended after step t (no bootstrap through it; a
// time-limit end adds gamma V(s_final) to reward[t] before this, see
// rollout/rollout.h). last_value: V of the observation after the last step.
//   delta_t = r_t + gamma (1 - done_t) V_{t+1} - V_t
//   A_t     = delta_t + gamma lambda (1 - done_t) A_{t+1}
// Writes advantages and returns (A + V), each of length n.
void compute_gae(int n, const double* reward, const double* value, const unsigned char* done,
                 double last_value, double gamma, double lambda, double* advantage, double* ret);

}  // namespace squama
