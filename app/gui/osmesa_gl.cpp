#include "app/gui/osmesa_gl.h"

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "engine/util/user_error.h"

namespace squama::gui {

// Every entry point we call, looked up in the loaded library (never linked).
#define SQUAMA_OSMESA_FUNCTIONS(X)                                                              \
  X(OSMesaCreateContextExt) X(OSMesaMakeCurrent) X(OSMesaDestroyContext) X(glViewport)        \
  X(glClearColor) X(glClear) X(glEnable) X(glDisable) X(glBlendFunc) X(glMatrixMode)           \
  X(glLoadIdentity) X(glOrtho) X(glEnableClientState) X(glVertexPointer) X(glTexCoordPointer) \
  X(glColorPointer) X(glBindTexture) X(glScissor) X(glDrawElements) X(glGenTextures)          \
  X(glDeleteTextures) X(glTexParameteri) X(glPixelStorei) X(glTexImage2D) X(glTexEnvi)         \
  X(glShadeModel) X(glFinish)

struct OsmesaContext::Impl {
  void* library = nullptr;
#define SQUAMA_DECLARE(name) decltype(&::name) name = nullptr;
  SQUAMA_OSMESA_FUNCTIONS(SQUAMA_DECLARE)
#undef SQUAMA_DECLARE
  OSMesaContext context = nullptr;
  int width = 0, height = 0;
  std::vector<std::uint8_t> buffer;
  GLuint font_texture = 0;

  void load() {
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      library = ::dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (library) break;
    }
    if (!library)
      throw UserError("offscreen rendering needs libOSMesa (Debian: libosmesa6): " +
                      std::string(::dlerror()));
#define SQUAMA_LOOKUP(name)                                                                  \
  name = reinterpret_cast<decltype(name)>(::dlsym(library, #name));                          \
  if (!name) throw UserError("libOSMesa lacks " #name);
    SQUAMA_OSMESA_FUNCTIONS(SQUAMA_LOOKUP)
#undef SQUAMA_LOOKUP
  }

  void draw(const ImDrawData& data) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glShadeModel(GL_SMOOTH);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    ImVec2 pos = data.DisplayPos, size = data.DisplaySize;
    glOrtho(pos.x, pos.x + size.x, pos.y + size.y, pos.y, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLenum index_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
    for (int n = 0; n < data.CmdListsCount; ++n) {
      const ImDrawList* list = data.CmdLists[n];
      const ImDrawVert* v = list->VtxBuffer.Data;
      const char* base = reinterpret_cast<const char*>(v);
      glVertexPointer(2, GL_FLOAT, sizeof(ImDrawVert), base + offsetof(ImDrawVert, pos));
      glTexCoordPointer(2, GL_FLOAT, sizeof(ImDrawVert), base + offsetof(ImDrawVert, uv));
      glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(ImDrawVert), base + offsetof(ImDrawVert, col));
      for (const ImDrawCmd& cmd : list->CmdBuffer) {
        if (cmd.UserCallback) continue;  // none are used here
        ImVec4 c = cmd.ClipRect;
        float x0 = c.x - pos.x, y0 = c.y - pos.y, x1 = c.z - pos.x, y1 = c.w - pos.y;
        if (x1 <= x0 || y1 <= y0) continue;
        glScissor(static_cast<GLint>(x0), static_cast<GLint>(height - y1),
                  static_cast<GLsizei>(x1 - x0), static_cast<GLsizei>(y1 - y0));
        glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(cmd.GetTexID())));
        glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), index_type,
                       list->IdxBuffer.Data + cmd.IdxOffset);
      }
    }
    glDisable(GL_SCISSOR_TEST);
  }
};

OsmesaContext::OsmesaContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.load();
  m.width = width;
  m.height = height;
  m.buffer.assign(static_cast<size_t>(width) * height * 4, 0);
  m.context = m.OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!m.context) throw UserError("OSMesa could not create an offscreen GL context");
  if (!m.OSMesaMakeCurrent(m.context, m.buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw UserError("OSMesa could not make its context current");
}

OsmesaContext::~OsmesaContext() {
  Impl& m = *impl_;
  if (m.context) {
    if (m.font_texture) m.glDeleteTextures(1, &m.font_texture);
    m.OSMesaDestroyContext(m.context);
  }
  // The library stays loaded: Mesa does not support being unloaded cleanly.
}

void OsmesaContext::upload_fonts(ImFontAtlas& atlas) {
  Impl& m = *impl_;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  atlas.GetTexDataAsRGBA32(&pixels, &w, &h);
  m.glGenTextures(1, &m.font_texture);
  m.glBindTexture(GL_TEXTURE_2D, m.font_texture);
  m.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  m.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  m.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  m.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  atlas.SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(m.font_texture)));
}

Image OsmesaContext::render(const ImDrawData& data, ImVec4 clear) {
  Impl& m = *impl_;
  m.glClearColor(clear.x, clear.y, clear.z, clear.w);
  m.glClear(GL_COLOR_BUFFER_BIT);
  m.draw(data);
  m.glFinish();
  Image img{m.width, m.height, std::vector<std::uint8_t>(m.buffer.size())};
  const size_t row = static_cast<size_t>(m.width) * 4;
  for (int y = 0; y < m.height; ++y)  // OSMesa's first row is the bottom one
    std::memcpy(&img.rgba[y * row], &m.buffer[(m.height - 1 - y) * row], row);
  for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

}  // namespace squama::gui
