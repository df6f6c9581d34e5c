// The workbench draws its panels without a display (offscreen ImGui frame),
// and the real window opens under a virtual X server when one is available.
#include <stb_image.h>

#include <catch2/catch.hpp>

#include <cstdlib>

#include "app/gui/offscreen_renderer.h"
#include "app/gui/workbench.h"
#include "engine/edit/project_edit.h"
#include "engine/scene/palette.h"
#include "test_paths.h"

using namespace squama;
namespace fs = std::filesystem;

namespace {

const std::string kProject = test::project_path("three_link_square_rearward.toml").string();
const std::string kScales = (test::source_dir() / "scales").string();

size_t count_colour(const unsigned char* rgba, size_t pixels, scene::Color c) {
  size_t n = 0;
  for (size_t i = 0; i < pixels; ++i)
    if (std::abs(rgba[4 * i] - c.r) + std::abs(rgba[4 * i + 1] - c.g) +
            std::abs(rgba[4 * i + 2] - c.b) <=
        6)
      ++n;
  return n;
}

}  // namespace

TEST_CASE("gui: the workbench frame shows the rest pose and tracks validation of edits") {
  gui::Workbench wb = gui::open_workbench(kProject, kScales);
  CHECK(wb.error.empty());
  CHECK_FALSE(gui::dirty(wb));
  gui::OffscreenRenderer r(1200, 700);
  gui::Image img = r.render_ui([&] { gui::draw_workbench(wb); });
  // Three links of the simulation panel, in link colour, fill a visible area.
  CHECK(count_colour(img.rgba.data(), img.rgba.size() / 4, scene::palette::link_fill) > 1000);

  edit::add_link(wb.project, "rearward");  // attached to nothing
  r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(gui::dirty(wb));
  CHECK(wb.error.find("is connected to nothing") != std::string::npos);
  edit::add_joint(wb.project, 2, 3);
  r.render_ui([&] { gui::draw_workbench(wb); });
  CHECK(wb.error.empty());

  fs::path dir = test::temp_dir("gui_save");
  wb.save_path = (dir / "four.toml").string();
  gui::save(wb);
  CHECK_FALSE(gui::dirty(wb));
  auto check = test::run_squama("check '" + wb.save_path + "'");
  CHECK(check.exit_code == 0);
  CHECK(check.output.find("4 links, 3 joints") != std::string::npos);
}

TEST_CASE("gui: the GLFW window opens, draws and closes under xvfb-run") {
  // scripts/setup installs xvfb: its absence is a failure, not a skip.
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0)
    FAIL("xvfb-run not found (scripts/setup installs xvfb): the GLFW window cannot be tested");
  fs::path dir = test::temp_dir("gui_window");
  fs::path shot = dir / "window.png";
  // Under ASan, Mesa's GLX driver is dlclose'd before LeakSanitizer runs, so
  // its allocations (2 x 56 bytes) show as "<unknown module>" and cannot be
  // suppressed by name (tests/lsan.supp); leak checking stays on for all of
  // squama's own drawing code through the offscreen GUI tests.
  std::string env;
#if defined(__SANITIZE_ADDRESS__)
  env = "LSAN_OPTIONS=\"$LSAN_OPTIONS:detect_leaks=0\" ";
#endif
  std::string cmd = env + "xvfb-run -a -s '-screen 0 1280x800x24' '" +
                    test::squama_binary().string() + "' gui '" + kProject +
                    "' --width 1200 --height 700 --frames 3 --screenshot '" + shot.string() +
                    "' >'" + (dir / "log.txt").string() + "' 2>&1";
  int status = std::system(cmd.c_str());
  INFO(cmd);
  REQUIRE(status == 0);
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(shot.c_str(), &w, &h, &channels, 4);
  REQUIRE(data);
  CHECK(w == 1200);
  CHECK(h == 700);
  CHECK(count_colour(data, static_cast<size_t>(w) * h, scene::palette::link_fill) > 1000);
  stbi_image_free(data);
}
