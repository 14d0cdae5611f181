#include "ui/tool_window.hpp"

#include "ui/exit_codes.hpp"
#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/gl/gl_api.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <fmt/format.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace lightpack::ui {

namespace {
// Every kind of input marks the window as having seen some (ImGui's backend, installed after
// these, calls them before handling the event itself).
void noteInput(GLFWwindow* window) { static_cast<ToolWindow*>(glfwGetWindowUserPointer(window))->noteInput(); }
void watchInput(GLFWwindow* window) {
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { noteInput(w); });
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) { noteInput(w); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) { noteInput(w); });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int, int, int, int) { noteInput(w); });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned) { noteInput(w); });
  glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int) { noteInput(w); });
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int) { noteInput(w); });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { noteInput(w); });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { noteInput(w); });
  glfwSetWindowCloseCallback(window, [](GLFWwindow* w) { noteInput(w); });
}
}  // namespace

ToolWindow::ToolWindow(const std::string& title, glm::ivec2 size, const ScriptOptions& script)
    : script_(checkedScriptOptions(script)), context_(size.x, size.y, title) {
  glfwSwapInterval(script.frames > 0 ? 0 : 1);  // scripted runs go as fast as they can
  glfwSetWindowUserPointer(context_.window(), this);
  watchInput(context_.window());
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(context_.window(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

ToolWindow::~ToolWindow() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

bool ToolWindow::beginFrame() {
  ++frame_;
  if (script_.frames > 0 && frame_ >= script_.frames) return false;
  if (script_.frames == 0 && glfwWindowShouldClose(context_.window())) return false;
  waitForEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  return true;
}

void ToolWindow::waitForEvents() {
  if (script_.frames > 0 || settling_ > 0) {
    glfwPollEvents();  // scripted runs never wait; after input, draw until the UI settles
  } else if (ImGui::GetIO().WantTextInput) {
    glfwWaitEventsTimeout(0.5);
  } else {
    glfwWaitEvents();
  }
  if (inputSeen_) settling_ = kSettleFrames;
  else if (settling_ > 0) --settling_;
  inputSeen_ = false;
}

bool ToolWindow::closeRequested() const { return glfwWindowShouldClose(context_.window()); }
void ToolWindow::cancelClose() { glfwSetWindowShouldClose(context_.window(), GLFW_FALSE); }

glm::ivec2 ToolWindow::framebufferSize() const {
  glm::ivec2 size;
  glfwGetFramebufferSize(context_.window(), &size.x, &size.y);
  return size;
}

void ToolWindow::endFrame() {
  ImGui::Render();
  const glm::ivec2 size = framebufferSize();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, size.x, size.y);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (!script_.screenshot.empty() && script_.frames > 0 && frame_ == script_.frames - 1) {
    // The back buffer holds what the window shows, already 8-bit sRGB: store it as it is.
    std::vector<unsigned char> pixels(static_cast<std::size_t>(size.x) * size.y * 4);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    writeAtomically(script_.screenshot, [&](const std::filesystem::path& temporary) {
      stbi_flip_vertically_on_write(1);
      const bool ok = stbi_write_png(temporary.c_str(), size.x, size.y, 4, pixels.data(), size.x * 4);
      stbi_flip_vertically_on_write(0);
      return ok != 0;
    });
  }
  glfwSwapBuffers(context_.window());
}

}  // namespace lightpack::ui
