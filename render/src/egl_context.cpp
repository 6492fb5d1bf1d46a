// An OpenGL 3.3 core context without a window.
//
// 1. Mesa's surfaceless platform (EGL_MESA_platform_surfaceless through eglGetPlatformDisplayEXT):
//    no display server and no device node needed; llvmpipe renders into our FBOs.
// 2. Otherwise EGL_DEFAULT_DISPLAY with a 16x16 pbuffer made current (older or non-Mesa EGL).
// When both fail the error says plainly that no EGL device is available, with each step's reason.
#define EGL_NO_X11 1
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

#include "hyposcope/render/offscreen.hpp"

namespace hyposcope::render {
namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "EGL error 0x" + std::to_string(e);
  }
}

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

constexpr EGLint kContextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};

}  // namespace

struct EglContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
  EglPlatform platform = EglPlatform::Surfaceless;
  std::string description;

  ~Impl() {
    if (display == EGL_NO_DISPLAY) return;
    if (eglGetCurrentContext() == context) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    // No eglTerminate: the display handle is shared by every context of the process, and
    // terminating it would pull the rug from under other renderers.
  }
};

namespace {

struct ContextParts {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

// Fills out from an initialised display; returns an empty string on success, else the reason.
std::string makeContext(EGLDisplay d, bool surfaceless, ContextParts& out) {
  if (!eglBindAPI(EGL_OPENGL_API)) return "eglBindAPI(EGL_OPENGL_API): " + eglErrorName(eglGetError());
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
                                  EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                  EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(d, configAttribs, &config, 1, &count) || count == 0) {
    const bool noConfigOk = surfaceless && hasExtension(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
    if (!noConfigOk) return "no EGL config with OpenGL and RGBA8";
    config = EGL_NO_CONFIG_KHR;
  }
  EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, kContextAttribs);
  if (ctx == EGL_NO_CONTEXT) return "eglCreateContext(OpenGL 3.3 core): " + eglErrorName(eglGetError());
  EGLSurface surf = EGL_NO_SURFACE;
  if (!surfaceless) {
    const EGLint pbufferAttribs[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
    surf = eglCreatePbufferSurface(d, config, pbufferAttribs);
    if (surf == EGL_NO_SURFACE) {
      const std::string why = "eglCreatePbufferSurface: " + eglErrorName(eglGetError());
      eglDestroyContext(d, ctx);
      return why;
    }
  }
  if (!eglMakeCurrent(d, surf, surf, ctx)) {
    const std::string why = "eglMakeCurrent: " + eglErrorName(eglGetError());
    eglDestroyContext(d, ctx);
    if (surf != EGL_NO_SURFACE) eglDestroySurface(d, surf);
    return why;
  }
  out = {d, ctx, surf};
  return {};
}

}  // namespace

EglContext::EglContext(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EglContext::EglContext(EglContext&&) noexcept = default;
EglContext& EglContext::operator=(EglContext&&) noexcept = default;
EglContext::~EglContext() = default;

Result<EglContext> EglContext::create() {
  auto impl = std::make_unique<Impl>();
  std::string reasons;
  ContextParts parts;
  EGLint major = 0, minor = 0;

  // 1. Surfaceless Mesa.
  const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!hasExtension(clientExt, "EGL_MESA_platform_surfaceless") || !getPlatformDisplay) {
    reasons += "surfaceless: EGL_MESA_platform_surfaceless not offered";
  } else {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) {
      reasons += "surfaceless: eglInitialize: " + eglErrorName(eglGetError());
    } else if (std::string why = makeContext(d, true, parts); !why.empty()) {
      reasons += "surfaceless: " + why;
    } else {
      impl->platform = EglPlatform::Surfaceless;
    }
  }
  // 2. Default display with a pbuffer.
  if (parts.context == EGL_NO_CONTEXT) {
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) {
      reasons += "; default display: eglInitialize: " + eglErrorName(eglGetError());
    } else if (std::string why = makeContext(d, false, parts); !why.empty()) {
      reasons += "; default display: " + why;
    } else {
      impl->platform = EglPlatform::DefaultPbuffer;
    }
  }
  if (parts.context == EGL_NO_CONTEXT) {
    return makeError(ErrorKind::Unsupported, "no EGL device is available for an OpenGL 3.3 core context (" + reasons + ")");
  }
  impl->display = parts.display;
  impl->context = parts.context;
  impl->surface = parts.surface;
  const char* vendor = eglQueryString(impl->display, EGL_VENDOR);
  impl->description = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " (" +
                      (vendor ? vendor : "unknown vendor") + "), " +
                      (impl->platform == EglPlatform::Surfaceless ? "surfaceless" : "default display + pbuffer");
  return EglContext(std::move(impl));
}

Result<void> EglContext::makeCurrent() const {
  if (eglGetCurrentContext() == impl_->context) return {};
  eglBindAPI(EGL_OPENGL_API);  // the rendering API is per thread
  if (!eglMakeCurrent(impl_->display, impl_->surface, impl_->surface, impl_->context)) {
    return makeError(ErrorKind::Unsupported, "eglMakeCurrent: " + eglErrorName(eglGetError()));
  }
  return {};
}

EglPlatform EglContext::platform() const { return impl_->platform; }
std::string EglContext::description() const { return impl_->description; }

}  // namespace hyposcope::render
