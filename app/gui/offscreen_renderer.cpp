#include "app/gui/offscreen_renderer.h"

#include <fmt/format.h>
#include <imgui.h>

#include "app/gui/osmesa_gl.h"
#include "app/gui/scene_draw.h"
#include "engine/util/user_error.h"

namespace squama::gui {

struct OffscreenRenderer::Impl {
  int width = 0, height = 0;
  ImGuiContext* imgui = nullptr;
  std::unique_ptr<OsmesaContext> gl;
};

OffscreenRenderer::OffscreenRenderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw UserError(fmt::format("image size {}x{} must lie within 16..8192 pixels", width, height));
  impl_->width = width;
  impl_->height = height;
  impl_->gl = std::make_unique<OsmesaContext>(width, height);
  ImGuiContext* previous = ImGui::GetCurrentContext();
  impl_->imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(impl_->imgui);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = {static_cast<float>(width), static_cast<float>(height)};
  impl_->gl->upload_fonts(*io.Fonts);
  ImGui::SetCurrentContext(previous);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_->imgui) ImGui::DestroyContext(impl_->imgui);
}

int OffscreenRenderer::width() const { return impl_->width; }
int OffscreenRenderer::height() const { return impl_->height; }

Image OffscreenRenderer::render(const scene::Scene& s) {
  return render(s, scene::fit_view(s, impl_->width, impl_->height));
}

namespace {

Image frame(ImGuiContext* context, OsmesaContext& gl, ImVec4 clear, const std::function<void()>& draw) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context);
  ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  draw();
  ImGui::Render();
  Image img = gl.render(*ImGui::GetDrawData(), clear);
  ImGui::SetCurrentContext(previous);
  return img;
}

}  // namespace

Image OffscreenRenderer::render(const scene::Scene& s, const scene::View& view) {
  scene::Color bg = s.background;
  return frame(impl_->imgui, *impl_->gl, {bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f},
               [&] { draw_scene(*ImGui::GetBackgroundDrawList(), s, view, {0, 0}); });
}

Image OffscreenRenderer::render_ui(const std::function<void()>& draw) {
  return frame(impl_->imgui, *impl_->gl, {0.1f, 0.1f, 0.12f, 1.0f}, draw);
}

}  // namespace squama::gui
