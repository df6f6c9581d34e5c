#include "engine/learn/gae.h"

namespace squama {

void compute_gae(int n, const double* reward, const double* value, const unsigned char* done,
                 double last_value, double gamma, double lambda, double* advantage, double* ret) {
  double next_adv = 0.0;
  for (int t = n - 1; t >= 0; --t) {
    const double next_value = t + 1 < n ? value[t + 1] : last_value;
    const double keep = done[t] ? 0.0 : 1.0;
    const double delta = reward[t] + gamma * keep * next_value - value[t];
    next_adv = delta + gamma * lambda * keep * next_adv;
    advantage[t] = next_adv;
    ret[t] = next_adv + value[t];
  }
}

}  // namespace squama
