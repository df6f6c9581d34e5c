#include "app/gui/scene_draw.h"

#include <cmath>
#include <vector>

namespace squama::gui {

namespace {

struct Mapper {
  const scene::View& view;
  ImVec2 origin;
  ImVec2 operator()(Vec2 w) const {
    Vec2 p = view.to_pixel(w);
    return {origin.x + static_cast<float>(p.x), origin.y + static_cast<float>(p.y)};
  }
};

void draw_polyline(ImDrawList& list, const scene::Polyline& l, const Mapper& map) {
  if (l.points.size() < 2) return;
  std::vector<ImVec2> pts;
  pts.reserve(l.points.size());
  for (Vec2 p : l.points) pts.push_back(map(p));
  if (l.fill.a > 0 && l.points.size() >= 3)
    list.AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()), to_imgui(l.fill));
  list.AddPolyline(pts.data(), static_cast<int>(pts.size()), to_imgui(l.color),
                   l.closed ? ImDrawFlags_Closed : ImDrawFlags_None, l.width_px);
}

void draw_box(ImDrawList& list, const scene::Box& b, const Mapper& map) {
  ImVec2 corners[4];
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i)
    corners[i] = map(b.center + rotate(Vec2{sx[i] * b.half_extent.x, sy[i] * b.half_extent.y}, b.theta));
  list.AddConvexPolyFilled(corners, 4, to_imgui(b.fill));
  if (b.outline_px > 0) list.AddPolyline(corners, 4, to_imgui(b.outline), ImDrawFlags_Closed, b.outline_px);
}

void draw_arrow(ImDrawList& list, const scene::Arrow& a, const Mapper& map) {
  ImVec2 p = map(a.from), q = map(a.to);
  float dx = q.x - p.x, dy = q.y - p.y, len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-3f) return;
  float ux = dx / len, uy = dy / len, head = std::min(a.head_px, 0.6f * len);
  ImVec2 base{q.x - ux * head, q.y - uy * head};
  list.AddLine(p, base, to_imgui(a.color), a.width_px);
  ImVec2 left{base.x - uy * 0.5f * head, base.y + ux * 0.5f * head};
  ImVec2 right{base.x + uy * 0.5f * head, base.y - ux * 0.5f * head};
  list.AddTriangleFilled(q, left, right, to_imgui(a.color));
}

void draw_label(ImDrawList& list, const scene::Label& l, const Mapper& map) {
  ImFont* font = ImGui::GetFont();
  ImVec2 size = font->CalcTextSizeA(l.size_px, 1e9f, 0.0f, l.text.c_str());
  ImVec2 at = map(l.at);
  float x = l.align == scene::Align::left     ? at.x
            : l.align == scene::Align::center ? at.x - 0.5f * size.x
                                              : at.x - size.x;
  list.AddText(font, l.size_px, {std::round(x), std::round(at.y - 0.5f * size.y)}, to_imgui(l.color),
               l.text.c_str());
}

}  // namespace

ImU32 to_imgui(scene::Color c) { return IM_COL32(c.r, c.g, c.b, c.a); }

void draw_scene(ImDrawList& list, const scene::Scene& s, const scene::View& view, ImVec2 origin) {
  ImVec2 end{origin.x + static_cast<float>(view.width), origin.y + static_cast<float>(view.height)};
  list.PushClipRect(origin, end, true);
  list.AddRectFilled(origin, end, to_imgui(s.background));
  Mapper map{view, origin};
  for (const auto& l : s.polylines) draw_polyline(list, l, map);
  if (!s.triangles.empty()) {
    // 3 vertices per facet (no AA fringe): keeps big meshes within 16-bit indices.
    const ImDrawListFlags flags = list.Flags;
    list.Flags &= ~ImDrawListFlags_AntiAliasedFill;
    for (const auto& t : s.triangles) list.AddTriangleFilled(map(t.a), map(t.b), map(t.c), to_imgui(t.fill));
    list.Flags = flags;
  }
  for (const auto& b : s.boxes) draw_box(list, b, map);
  for (const auto& c : s.circles) {
    float r = static_cast<float>(c.radius * view.scale);
    if (c.fill.a > 0) list.AddCircleFilled(map(c.center), r, to_imgui(c.fill), 0);
    if (c.outline_px > 0 && c.outline.a > 0) list.AddCircle(map(c.center), r, to_imgui(c.outline), 0, c.outline_px);
  }
  for (const auto& a : s.arrows) draw_arrow(list, a, map);
  for (const auto& l : s.labels) draw_label(list, l, map);
  list.PopClipRect();
}

}  // namespace squama::gui
