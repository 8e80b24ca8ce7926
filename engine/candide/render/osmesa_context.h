#pragma once
// OsmesaContext: GL 3.3 core rendering into a memory buffer with Mesa's OSMesa (llvmpipe), so
// every picture can be made without a display. libOSMesa.so.8 is opened with dlopen here, on
// first use, with RTLD_LOCAL: its exported gl* symbols never reach the rest of the process.
#include <memory>
#include <vector>

#include "candide/render/gl_context.h"

namespace candide {

class OsmesaContext : public GlContext {
 public:
  // A context with an RGBA buffer of `size` (any size ≥ 1×1) and a 24-bit depth buffer; made
  // current before returning. Throws RenderError when libOSMesa is missing or refuses.
  explicit OsmesaContext(cv::Size size = cv::Size(1, 1));
  ~OsmesaContext() override;

  cv::Size size() const override { return size_; }
  // The default framebuffer as 8-bit BGR, GL row 0 first — the top row in the renderer's
  // top-down convention. (The renderer normally draws into its own off-screen target; this
  // is for callers drawing straight to the buffer.)
  // The context must be current.
  cv::Mat read_buffer() const;

 private:
  ProcLoader bind() override;
  void* context_ = nullptr;
  cv::Size size_;
  std::vector<unsigned char> rgba_;
};

// Pins Mesa to llvmpipe on one thread (GALLIUM_DRIVER, LP_NUM_THREADS), each only if the
// user has not set it: that is the configuration measured to give the same pixels on every
// run, in OSMesa and under Xvfb alike. Call before the first context is created.
void pin_deterministic_gl_driver();

}  // namespace candide
