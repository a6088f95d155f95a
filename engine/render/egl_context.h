// EglContext: a headless OpenGL 3.3 core context over EGL, with no display server.
//
// Platforms, tried in this order unless told otherwise:
//   surfaceless  EGL_PLATFORM_SURFACELESS_MESA (Mesa: llvmpipe on a machine without a GPU,
//                or the GPU's Mesa driver);
//   device       EGL_PLATFORM_DEVICE_EXT on the first (or chosen) EGL device (NVIDIA and
//                other vendor drivers, Mesa's software device).
// The context has no window surface: render into framebuffer objects (RenderTarget).
// Environment (for tests, CI and machines with several GPUs):
//   PERISKIN_EGL_PLATFORM  auto (default) | surfaceless | device
//   PERISKIN_EGL_DEVICE    index of the EGL device for the device platform (default 0)
// When no platform gives a context, the constructor throws core::Error with one message
// that names every platform tried and why it failed (and which packages provide them).
//
// A context belongs to the thread that made it current; make_current() before GL calls when
// several contexts share a thread. Constructing one also applies tune_malloc_for_llvmpipe()
// (malloc_tuning.h) unless EglOptions::tune_malloc is false.
#pragma once

#include <memory>
#include <string>

namespace periskin::render {

struct EglOptions {
  /// "auto", "surfaceless" or "device"; empty: $PERISKIN_EGL_PLATFORM, else "auto".
  std::string platform;
  /// Device index for the device platform; < 0: $PERISKIN_EGL_DEVICE, else 0.
  int device = -1;
  bool tune_malloc = true;
};

class EglContext {
 public:
  explicit EglContext(const EglOptions& options = {});
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes this context current on the calling thread (no surface).
  void make_current() const;

  /// "surfaceless" or "device".
  const std::string& platform() const;
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& gl_renderer() const;
  /// GL_VERSION string.
  const std::string& gl_version() const;
  /// True for Mesa's software rasterizers (llvmpipe, softpipe).
  bool is_software() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin::render
