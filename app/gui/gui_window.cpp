#include "app/gui/gui_window.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <cstring>
#include <string>

#include "app/gui/image.h"
#include "engine/util/user_error.h"

namespace squama::gui {

namespace {

std::string glfw_error;

void on_glfw_error(int, const char* description) { glfw_error = description; }

Image read_framebuffer(GLFWwindow* window) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  std::vector<std::uint8_t> bottom_up(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  Image img{w, h, std::vector<std::uint8_t>(bottom_up.size())};
  const size_t row = static_cast<size_t>(w) * 4;
  for (int y = 0; y < h; ++y) std::memcpy(&img.rgba[y * row], &bottom_up[(h - 1 - y) * row], row);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace

void run_gui_window(Workbench& wb, const WindowOptions& o) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw UserError("cannot open a window (no display?): " + glfw_error);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "squama", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw UserError("cannot create an OpenGL window: " + glfw_error);
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL2_Init();
  for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
    glfwPollEvents();
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_workbench(wb);
    ImGui::Render();
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    glViewport(0, 0, w, h);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    bool last = o.max_frames > 0 && frame + 1 >= o.max_frames;
    if (last && !o.screenshot.empty()) write_png(read_framebuffer(window), o.screenshot);
    glfwSwapBuffers(window);
    if (last) break;
  }
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

}  // namespace squama::gui
