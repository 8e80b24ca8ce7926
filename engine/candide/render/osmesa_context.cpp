#include "candide/render/osmesa_context.h"

#include <dlfcn.h>

#include <cstdlib>

#include <glad/gl.h>

#include <opencv2/imgproc.hpp>
#include <type_traits>

namespace candide {

namespace {
// From Mesa's GL/osmesa.h, declared here rather than included: that header pulls in the
// system GL/gl.h (which clashes with glad) and its functions would have to be linked.
constexpr int kOsmesaFormat = 0x22, kOsmesaRgba = 0x1908, kOsmesaDepthBits = 0x30,
              kOsmesaStencilBits = 0x31, kOsmesaProfile = 0x33, kOsmesaCoreProfile = 0x34,
              kOsmesaMajor = 0x36, kOsmesaMinor = 0x37, kOsmesaYUp = 0x11;
constexpr unsigned kGlUnsignedByte = 0x1401;

using GlProc = void (*)();
struct OsmesaApi {
  void* (*create_context_attribs)(const int* attribs, void* share) = nullptr;
  void (*destroy_context)(void* ctx) = nullptr;
  unsigned char (*make_current)(void* ctx, void* buffer, unsigned type, int width, int height) = nullptr;
  void (*pixel_store)(int pname, int value) = nullptr;
  GlProc (*get_proc_address)(const char* name) = nullptr;
};

// Opened once per process and never closed: Mesa does not support being unloaded.
const OsmesaApi& osmesa_api() {
  static const OsmesaApi api = [] {
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib)
      throw RenderError(std::string("Headless rendering needs libOSMesa.so.8 (Debian package libosmesa6): ") +
                        dlerror() + ".");
    OsmesaApi a;
    auto need = [lib](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
      if (!fn) throw RenderError(std::string("libOSMesa.so.8 lacks ") + name + ", so it is too old for GL 3.3 core.");
    };
    need(a.create_context_attribs, "OSMesaCreateContextAttribs");
    need(a.destroy_context, "OSMesaDestroyContext");
    need(a.make_current, "OSMesaMakeCurrent");
    need(a.pixel_store, "OSMesaPixelStore");
    need(a.get_proc_address, "OSMesaGetProcAddress");
    return a;
  }();
  return api;
}

const OsmesaApi* g_api_for_loader = nullptr;
GlProc load_proc(const char* name) { return g_api_for_loader->get_proc_address(name); }
}  // namespace

OsmesaContext::OsmesaContext(cv::Size size) : size_(size) {
  if (size.width < 1 || size.height < 1) throw RenderError("An OSMesa buffer needs a size of at least 1×1.");
  const OsmesaApi& api = osmesa_api();
  const int attribs[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 24, kOsmesaStencilBits, 8,
                         kOsmesaProfile, kOsmesaCoreProfile, kOsmesaMajor, 3, kOsmesaMinor, 3, 0};
  context_ = api.create_context_attribs(attribs, nullptr);
  if (!context_) throw RenderError("OSMesa refused a GL 3.3 core context (is the driver llvmpipe?).");
  rgba_.assign(static_cast<size_t>(size.area()) * 4, 0);
  make_current();
}

OsmesaContext::~OsmesaContext() {
  forget_loaded();
  if (context_) osmesa_api().destroy_context(context_);
}

GlContext::ProcLoader OsmesaContext::bind() {
  const OsmesaApi& api = osmesa_api();
  if (!api.make_current(context_, rgba_.data(), kGlUnsignedByte, size_.width, size_.height))
    throw RenderError("OSMesa could not make its context current.");
  // OSMESA_Y_UP stays 1 (the default): buffer row 0 is GL row 0, which is the image's top
  // row in the renderer's convention (it draws image rows top-down, see image.vert).
  api.pixel_store(kOsmesaYUp, 1);
  g_api_for_loader = &api;
  return &load_proc;
}

void pin_deterministic_gl_driver() {
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  setenv("LP_NUM_THREADS", "1", 0);
}

cv::Mat OsmesaContext::read_buffer() const {
  glFinish();  // OSMesa fills the caller's buffer when rendering is flushed
  cv::Mat rgba(size_, CV_8UC4, const_cast<unsigned char*>(rgba_.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

}  // namespace candide
