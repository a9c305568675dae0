// SPDX-License-Identifier: MIT
#include "gl_context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "ocast/error.hpp"

namespace ocast::render {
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
    default: return "EGL error 0x" + [&] { char b[16]; std::snprintf(b, sizeof b, "%x", e); return std::string(b); }();
  }
}

[[noreturn]] void fail(const std::string& what) {
  throw Error(Exit::gl, "no OpenGL 4.5 context: " + what +
                            " (headless rendering needs EGL: Mesa's libegl-mesa0 for llvmpipe, or the NVIDIA driver)");
}

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

}  // namespace

std::unique_ptr<GlContext> GlContext::headless() {
  std::unique_ptr<GlContext> c(new GlContext());
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_ext) fail("eglQueryString failed: " + egl_error_name(eglGetError()) + ", no usable EGL library");
  EGLDisplay dpy = EGL_NO_DISPLAY;
  // NVIDIA (and other drivers with EGL devices): the first device.
  if (has_extension(client_ext, "EGL_EXT_platform_device") && has_extension(client_ext, "EGL_EXT_device_enumeration") &&
      !std::getenv("OCAST_EGL_SURFACELESS")) {
    EGLDeviceEXT devices[8];
    EGLint n = 0;
    if (eglQueryDevicesEXT(8, devices, &n) && n > 0) {
      for (EGLint i = 0; i < n && dpy == EGL_NO_DISPLAY; ++i) {
        const char* dev_ext = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        // Mesa lists a software device too; prefer a real one, fall back to surfaceless below.
        if (dev_ext && has_extension(dev_ext, "EGL_MESA_device_software")) continue;
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        EGLint major, minor;
        if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) {
          dpy = d;
          c->platform_ = "EGL device " + std::to_string(i);
        }
      }
    }
  }
  if (dpy == EGL_NO_DISPLAY && has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major, minor;
    if (d == EGL_NO_DISPLAY) fail("eglGetPlatformDisplay(surfaceless) failed: " + egl_error_name(eglGetError()));
    if (!eglInitialize(d, &major, &minor)) fail("eglInitialize(surfaceless) failed: " + egl_error_name(eglGetError()));
    dpy = d;
    c->platform_ = "EGL surfaceless";
  }
  if (dpy == EGL_NO_DISPLAY)
    fail(*client_ext ? "no EGL device or surfaceless platform (EGL client extensions: " + std::string(client_ext) + ")"
                     : std::string("no EGL driver answered (libglvnd found no vendor library)"));
  c->display_ = dpy;
  if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed: " + egl_error_name(eglGetError()));
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  const bool no_config = has_extension(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &configs) || configs == 0) {
    if (!no_config) fail("eglChooseConfig found no OpenGL config: " + egl_error_name(eglGetError()));
    config = EGL_NO_CONFIG_KHR;
  }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 4.5 core) failed: " + egl_error_name(eglGetError()));
  c->context_ = ctx;
  if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
    fail("eglMakeCurrent without a surface failed: " + egl_error_name(eglGetError()));
  return c;
}

std::unique_ptr<GlContext> GlContext::window(int width, int height, const std::string& title) {
  if (!glfwInit()) fail("glfwInit failed (no display? set DISPLAY or render headless without --window)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!w) {
    const char* why = nullptr;
    glfwGetError(&why);
    glfwTerminate();
    fail(std::string("glfwCreateWindow(OpenGL 4.5 core) failed: ") + (why ? why : "unknown"));
  }
  glfwMakeContextCurrent(w);
  glfwSwapInterval(0);
  std::unique_ptr<GlContext> c(new GlContext());
  c->window_ = w;
  c->platform_ = "GLFW window";
  return c;
}

GlContext::~GlContext() {
  // Neither glfwTerminate nor eglTerminate: both make Mesa unload its driver before the process
  // exits, after which LeakSanitizer reports two of the driver's own allocations as lost.
  if (window_) glfwDestroyWindow(window_);
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
  }
}

std::string GlContext::description() const {
  auto s = [](GLenum e) { const GLubyte* p = glGetString(e); return p ? std::string(reinterpret_cast<const char*>(p)) : "?"; };
  return s(GL_VENDOR) + " | " + s(GL_RENDERER) + " | " + s(GL_VERSION);
}

std::string GlContext::renderer_name() const {
  const GLubyte* p = glGetString(GL_RENDERER);
  return p ? std::string(reinterpret_cast<const char*>(p)) : "?";
}

}  // namespace ocast::render
