#include "backend.hpp"

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <cstring>

namespace hyposcope::viewer {

struct Backend::Impl {
  GLFWwindow* window = nullptr;
  std::vector<std::string> dropped;
  std::string glDescription;
  ~Impl() {
    if (window == nullptr) return;
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
  }
};

namespace {

std::string lastGlfwError() {
  const char* what = nullptr;
  const int code = glfwGetError(&what);
  return code == GLFW_NO_ERROR ? std::string("no detail") : std::string(what ? what : "unknown");
}

void onDrop(GLFWwindow* w, int count, const char** paths) {
  auto* impl = static_cast<Backend::Impl*>(glfwGetWindowUserPointer(w));
  for (int i = 0; impl != nullptr && i < count; ++i) impl->dropped.emplace_back(paths[i]);
}

}  // namespace

Result<Backend> Backend::create(const BackendOptions& options) {
  if (glfwInit() != GLFW_TRUE) {
    return makeError(ErrorKind::Unsupported, "cannot start GLFW (is there a display? set DISPLAY, or run under xvfb-run): " +
                                                 lastGlfwError());
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  auto impl = std::make_unique<Impl>();
  impl->window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (impl->window == nullptr) {
    const std::string why = lastGlfwError();
    glfwTerminate();
    return makeError(ErrorKind::Unsupported, "cannot open a window with an OpenGL 3.3 core context: " + why);
  }
  glfwMakeContextCurrent(impl->window);
  glfwSwapInterval(options.vsync ? 1 : 0);
  glfwSetWindowUserPointer(impl->window, impl.get());
  glfwSetDropCallback(impl->window, onDrop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // window places come from the tiled layout, not from a file
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(impl->window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  impl->glDescription = std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
  return Backend(std::move(impl));
}

Backend::Backend(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Backend::Backend(Backend&&) noexcept = default;
Backend& Backend::operator=(Backend&&) noexcept = default;
Backend::~Backend() = default;

bool Backend::shouldClose() const { return glfwWindowShouldClose(impl_->window) != 0; }
void Backend::requestClose() { glfwSetWindowShouldClose(impl_->window, GLFW_TRUE); }

void Backend::frame(double waitSeconds, const std::function<void()>& build, const std::function<void()>& afterRender) {
  if (waitSeconds > 0.0) {
    glfwWaitEventsTimeout(waitSeconds);
  } else {
    glfwPollEvents();
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  build();
  ImGui::Render();
  int w = 0, h = 0;
  glfwGetFramebufferSize(impl_->window, &w, &h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  // The windows' own background: the map window draws none (window_map.cpp).
  const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
  glClearColor(bg.x, bg.y, bg.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (afterRender) afterRender();
  glfwSwapBuffers(impl_->window);
}

void Backend::setTitle(const std::string& title) { glfwSetWindowTitle(impl_->window, title.c_str()); }
void Backend::setSize(int width, int height) { glfwSetWindowSize(impl_->window, width, height); }

render::FramebufferSize Backend::framebufferSize() const {
  render::FramebufferSize s;
  glfwGetFramebufferSize(impl_->window, &s.width, &s.height);
  return s;
}

std::vector<std::string> Backend::takeDroppedPaths() { return std::exchange(impl_->dropped, {}); }

RgbaImage Backend::readBackBuffer() const {
  const auto size = framebufferSize();
  RgbaImage img;
  img.width = size.width;
  img.height = size.height;
  img.pixels.resize(static_cast<std::size_t>(size.width) * size.height * 4);
  std::vector<std::uint8_t> rows(img.pixels.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(size.width) * 4;
  for (int y = 0; y < size.height; ++y) {
    std::memcpy(img.pixels.data() + stride * y, rows.data() + stride * (size.height - 1 - y), stride);
  }
  return img;
}

std::string Backend::glDescription() const { return impl_->glDescription; }

}  // namespace hyposcope::viewer
