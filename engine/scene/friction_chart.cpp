#include "engine/scene/friction_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/scene/palette.h"
#include "engine/util/angles.h"

namespace squama::scene {

namespace {

Vec2 polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }

Polyline profile_line(const FrictionProfile& mu, double d, Color c, float width) {
  Polyline l{{}, c, width, true};
  for (int k = 0; k < kProfilePoints; ++k) l.points.push_back(radar_point(mu[k], k, d));
  return l;
}

void add_legend(Scene& s, Vec2 at, double step, float size) {
  struct Entry {
    Color color;
    const char* text;
  };
  const Entry entries[] = {{palette::raw_profile, "raw mu_k"},
                           {palette::effective_profile, "effective"},
                           {palette::limit_set, "limit set -F"},
                           {palette::scale_axis, "scale axis"}};
  for (const Entry& e : entries) {
    s.polylines.push_back({{at, at + Vec2{0.6 * step, 0}}, e.color, 3.0f});
    s.labels.push_back({at + Vec2{0.75 * step, 0}, e.text, palette::ink, Align::left, size});
    at = at - Vec2{0, 0.55 * step};
  }
}

}  // namespace

Vec2 radar_point(double mu, int k, double d) { return polar(mu, k * kPi / 4 + d); }

Scene friction_chart_scene(const ScaleType& scale, double d, const std::string& title) {
  Scene s;
  s.title = title.empty() ? fmt::format("{} at {:.1f} deg", scale.id, rad_to_deg(d)) : title;
  const FrictionProfile eff = effective_profile(scale.polygon);
  double top = *std::max_element(scale.mu.begin(), scale.mu.end());
  double ring_step = top > 1.0 ? 0.5 : 0.25;
  double outer = std::max(ring_step, std::ceil(top / ring_step - 1e-9) * ring_step);
  for (double r = ring_step; r <= outer + 1e-9; r += ring_step) {
    Polyline ring{{}, palette::grid, 1.0f, true};
    for (int i = 0; i < 72; ++i) ring.points.push_back(polar(r, i * kPi / 36));
    s.polylines.push_back(std::move(ring));
    s.labels.push_back({polar(r, kPi / 8) + Vec2{0.01, 0}, fmt::format("{:g}", r),
                        palette::faint_text, Align::left, 13.0f});
  }
  for (int k = 0; k < kProfilePoints; ++k)
    s.polylines.push_back({{{0, 0}, radar_point(outer, k, d)}, palette::grid, 1.0f});

  Polyline limit{{}, palette::limit_set, 1.5f, true, palette::limit_set_fill};
  for (int j = 0; j < scale.polygon.count; ++j)
    limit.points.push_back(rotate(-scale.polygon.vertex[j], d));
  s.polylines.push_back(std::move(limit));
  s.polylines.push_back(profile_line(eff, d, palette::effective_profile, 4.0f));
  s.polylines.push_back(profile_line(scale.mu, d, palette::raw_profile, 1.5f));
  for (int k = 0; k < kProfilePoints; ++k)
    s.circles.push_back({radar_point(scale.mu[k], k, d), 0.025 * outer, palette::raw_profile,
                         palette::raw_profile, 1.0f});

  s.arrows.push_back({{0, 0}, {1.15 * outer, 0}, palette::ink, 1.5f, 8.0f});
  s.labels.push_back({{1.17 * outer, 0}, "+x", palette::ink, Align::left, 13.0f});
  s.arrows.push_back({{0, 0}, polar(0.8 * outer, d), palette::scale_axis, 3.0f, 10.0f});

  double pad = 0.25 * outer;
  s.labels.push_back({{0, outer + pad}, s.title, palette::ink, Align::center, 15.0f});
  add_legend(s, {-outer - pad, -outer - 0.3 * pad}, 0.25 * outer, 13.0f);
  s.extent = {{-outer - 1.5 * pad, -outer - 1.6 * pad - 1.65 * 0.25 * outer},
              {outer + 1.5 * pad, outer + 1.5 * pad}};
  return s;
}

Scene friction_charts_scene(const Project& p, const ScaleLibrary& scales, int only_link) {
  Scene all;
  double x = 0;
  for (size_t i = 0; i < p.links.size(); ++i) {
    if (only_link >= 0 && static_cast<int>(i) != only_link) continue;
    const Link& l = p.links[i];
    double d = i < p.design.orientation.size() ? p.design.orientation[i] : 0.0;
    Scene one = friction_chart_scene(
        scales.at(l.scale), d, fmt::format("{}: {} at {:.1f} deg", l.name, l.scale, rad_to_deg(d)));
    double shift = x - one.extent.min.x;
    append(all, one, {shift, 0});
    x = shift + one.extent.max.x;
  }
  all.title = p.name.empty() ? "friction" : p.name + ": friction";
  return all;
}

}  // namespace squama::scene
