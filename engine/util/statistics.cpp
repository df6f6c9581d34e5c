#include "engine/util/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace squama {

double mean_of(const std::vector<double>& x) {
  return x.empty() ? 0.0 : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_std(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean_of(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

namespace {

// Continued fraction of the incomplete beta function (modified Lentz).
double beta_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < kEps) break;
  }
  return h;
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

double student_t_two_sided_p(double t, double df) {
  if (!std::isfinite(t)) return 0.0;
  return incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
}

WelchTest welch_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  WelchTest w;
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  if (a.size() < 2 || b.size() < 2) return w;
  const double va = std::pow(sample_std(a), 2), vb = std::pow(sample_std(b), 2);
  const double se2 = va / na + vb / nb;
  if (!(se2 > 0.0)) return w;
  w.defined = true;
  const double diff = mean_of(a) - mean_of(b);
  w.t = diff / std::sqrt(se2);
  w.df = se2 * se2 / (std::pow(va / na, 2) / (na - 1.0) + std::pow(vb / nb, 2) / (nb - 1.0));
  w.p = student_t_two_sided_p(w.t, w.df);
  const double pooled = std::sqrt(((na - 1.0) * va + (nb - 1.0) * vb) / (na + nb - 2.0));
  const double correction = 1.0 - 3.0 / (4.0 * (na + nb) - 9.0);
  w.hedges_g = pooled > 0.0 ? diff / pooled * correction : 0.0;
  return w;
}

MannWhitneyTest mann_whitney_u(const std::vector<double>& a, const std::vector<double>& b) {
  MannWhitneyTest m;
  if (a.empty() || b.empty()) return m;
  m.defined = true;
  // Mid-ranks of the pooled sample (ties share their mean rank).
  std::vector<double> pooled(a);
  pooled.insert(pooled.end(), b.begin(), b.end());
  const size_t n = pooled.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return pooled[i] < pooled[j]; });
  std::vector<double> rank(n);
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && pooled[order[j + 1]] == pooled[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  const size_t na = a.size(), nb = b.size();
  auto u_of = [&](const std::vector<bool>& in_a) {
    double r = 0.0;
    for (size_t i = 0; i < n; ++i)
      if (in_a[i]) r += rank[i];
    return r - static_cast<double>(na * (na + 1)) / 2.0;
  };
  std::vector<bool> observed(n, false);
  std::fill(observed.begin(), observed.begin() + static_cast<long>(na), true);
  m.u = u_of(observed);
  m.rank_biserial = 2.0 * m.u / static_cast<double>(na * nb) - 1.0;
  const double centre = static_cast<double>(na * nb) / 2.0;
  double combinations = 1.0;  // C(n, na)
  for (size_t k = 1; k <= na; ++k)
    combinations = combinations * static_cast<double>(nb + k) / static_cast<double>(k);
  if (combinations > 2e5) {  // large groups: the normal approximation with continuity correction
    const double sd = std::sqrt(static_cast<double>(na * nb * (n + 1)) / 12.0);
    const double z = std::max(0.0, std::abs(m.u - centre) - 0.5) / sd;
    m.p = std::min(1.0, std::erfc(z / std::sqrt(2.0)));
    m.min_p = std::erfc((centre - 0.5) / sd / std::sqrt(2.0));
    return m;
  }
  // Exact distribution: every way to choose which na of the pooled values are "a".
  std::vector<double> gaps;  // |U - centre| of each arrangement
  std::vector<bool> pick(n, false);
  std::fill(pick.end() - static_cast<long>(na), pick.end(), true);
  do gaps.push_back(std::abs(u_of(pick) - centre));
  while (std::next_permutation(pick.begin(), pick.end()));
  const double observed_gap = std::abs(m.u - centre);
  const double widest = *std::max_element(gaps.begin(), gaps.end());
  auto share_at_least = [&](double gap) {
    const auto k =
        std::count_if(gaps.begin(), gaps.end(), [&](double g) { return g >= gap - 1e-9; });
    return static_cast<double>(k) / static_cast<double>(gaps.size());
  };
  m.p = share_at_least(observed_gap);
  m.min_p = share_at_least(widest);  // only the most extreme arrangements count
  return m;
}

}  // namespace squama
