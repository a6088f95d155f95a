#include "engine/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <sstream>
#include <vector>

#include "engine/core/error.h"
#include "engine/render/gl_api.h"
#include "engine/render/malloc_tuning.h"

namespace periskin::render {
namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: {
      std::ostringstream s;
      s << "EGL error 0x" << std::hex << e;
      return s.str();
    }
  }
}

bool has_extension(const char* list, const std::string& name) {
  if (!list) return false;
  std::istringstream in(list);
  std::string word;
  while (in >> word) {
    if (word == name) return true;
  }
  return false;
}

}  // namespace

struct EglContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string platform;
  std::string renderer;
  std::string version;

  // Initializes `d` and creates a 3.3 core context on it; on failure returns why.
  std::string try_display(EGLDisplay d, const std::string& name) {
    if (d == EGL_NO_DISPLAY) return "no display (" + egl_error_name(eglGetError()) + ")";
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
      return "eglInitialize failed (" + egl_error_name(eglGetError()) + ")";
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
      return "no desktop OpenGL API (" + egl_error_name(eglGetError()) + ")";
    }
    const char* dext = eglQueryString(d, EGL_EXTENSIONS);
    EGLConfig config = nullptr;
    if (!has_extension(dext, "EGL_KHR_no_config_context") &&
        !has_extension(dext, "EGL_MESA_configless_context")) {
      const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT, EGL_NONE};
      EGLint n = 0;
      if (!eglChooseConfig(d, attrs, &config, 1, &n) || n < 1) {
          return "no OpenGL config";
      }
    }
    const EGLint ctx_attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, ctx_attrs);
    if (c == EGL_NO_CONTEXT) {
      const std::string why = egl_error_name(eglGetError());
      return "no OpenGL 3.3 core context (" + why + ")";
    }
    if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
      const std::string why = egl_error_name(eglGetError());
      eglDestroyContext(d, c);
      return "cannot make the context current without a surface (" + why + ")";
    }
    display = d;
    context = c;
    platform = name;
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    renderer = r ? r : "?";
    version = v ? v : "?";
    return "";
  }

  std::string try_surfaceless() {
    const char* cext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(cext, "EGL_MESA_platform_surfaceless")) {
      return "EGL_MESA_platform_surfaceless not offered by libEGL (no Mesa EGL vendor: "
             "install libegl-mesa0 and libgl1-mesa-dri)";
    }
    return try_display(
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
        "surfaceless");
  }

  std::string try_device(int index) {
    const char* cext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(cext, "EGL_EXT_platform_device")) {
      return "EGL_EXT_platform_device not offered by libEGL";
    }
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!query_devices) return "eglQueryDevicesEXT missing";
    EGLint n = 0;
    if (!query_devices(0, nullptr, &n) || n <= 0) return "no EGL devices";
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(n));
    query_devices(n, devices.data(), &n);
    if (index < 0 || index >= n) {
      return "device " + std::to_string(index) + " requested (PERISKIN_EGL_DEVICE), but there " +
             (n == 1 ? "is 1 device" : "are " + std::to_string(n) + " devices");
    }
    return try_display(eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr),
                       "device");
  }
};

EglContext::EglContext(const EglOptions& options) : impl_(std::make_unique<Impl>()) {
  if (options.tune_malloc) tune_malloc_for_llvmpipe();
  std::string platform = options.platform;
  if (platform.empty()) {
    const char* env = std::getenv("PERISKIN_EGL_PLATFORM");
    platform = env && *env ? env : "auto";
  }
  if (platform != "auto" && platform != "surfaceless" && platform != "device") {
    throw core::InputError("PERISKIN_EGL_PLATFORM: expected auto, surfaceless or device, got '" +
                           platform + "'");
  }
  int device = options.device;
  if (device < 0) {
    const char* env = std::getenv("PERISKIN_EGL_DEVICE");
    device = 0;
    if (env && *env) {
      char* end = nullptr;
      const long v = std::strtol(env, &end, 10);
      if (*end != '\0' || v < 0 || v > 1000) {
        throw core::InputError(std::string("PERISKIN_EGL_DEVICE: expected a device index, got '") +
                               env + "'");
      }
      device = static_cast<int>(v);
    }
  }
  std::vector<std::pair<std::string, std::string>> failures;
  if (platform == "auto" || platform == "surfaceless") {
    const std::string why = impl_->try_surfaceless();
    if (why.empty()) return;
    failures.emplace_back("surfaceless", why);
  }
  if (platform == "auto" || platform == "device") {
    const std::string why = impl_->try_device(device);
    if (why.empty()) return;
    failures.emplace_back("device", why);
  }
  std::string msg = "no headless OpenGL 3.3 context from EGL:";
  for (const auto& [name, why] : failures) msg += " " + name + " platform: " + why + ";";
  msg += " rendering needs libEGL with Mesa (libegl-mesa0, libgl1-mesa-dri) or a GPU driver "
         "with EGL device support";
  throw core::Error(msg);
}

EglContext::~EglContext() {
  if (impl_->display != EGL_NO_DISPLAY) {
    eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (impl_->context != EGL_NO_CONTEXT) eglDestroyContext(impl_->display, impl_->context);
    // The display is not terminated: EGL displays are shared per process and another
    // EglContext may still use it (eglTerminate would destroy its context too).
  }
}

void EglContext::make_current() const {
  if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context)) {
    throw core::Error("EGL: cannot make the context current (" + egl_error_name(eglGetError()) +
                      ")");
  }
}

const std::string& EglContext::platform() const { return impl_->platform; }
const std::string& EglContext::gl_renderer() const { return impl_->renderer; }
const std::string& EglContext::gl_version() const { return impl_->version; }
bool EglContext::is_software() const {
  return impl_->renderer.find("llvmpipe") != std::string::npos ||
         impl_->renderer.find("softpipe") != std::string::npos;
}

}  // namespace periskin::render
