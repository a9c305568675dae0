// SPDX-License-Identifier: MIT
// An OpenGL 4.5 core context: headless through EGL (NVIDIA's device platform, else Mesa's
// surfaceless platform), or a GLFW window. The renderer draws into its own framebuffers in
// both cases, so there is one rendering path.
#pragma once
#include <memory>
#include <string>

struct GLFWwindow;

namespace ocast::render {

class GlContext {
 public:
  // Headless context. Error(Exit::gl) with the EGL call and error code when none can be made.
  static std::unique_ptr<GlContext> headless();
  // Window of the given size. Error(Exit::gl) when there is no display or no GL 4.5.
  static std::unique_ptr<GlContext> window(int width, int height, const std::string& title);
  ~GlContext();
  GLFWwindow* glfw_window() const { return window_; }
  // "vendor | renderer | version" of the current context.
  std::string description() const;
  // The renderer string alone ("llvmpipe (LLVM 15.0.6, 256 bits)", "NVIDIA H100 ..."), for chart titles.
  std::string renderer_name() const;
  const std::string& platform() const { return platform_; }

 private:
  GlContext() = default;
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  GLFWwindow* window_ = nullptr;
  std::string platform_;
};

}  // namespace ocast::render
