#include "ui/tool_window.hpp"

#include "ui/exit_codes.hpp"
#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"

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

void addScriptOptions(CLI::App& command, ScriptOptions& options, bool plots) {
  command.add_option("--frames", options.frames, "Draw this many frames, then exit (for scripts and tests)")
      ->check(CLI::Range(1, 1000000));
  command.add_option("--screenshot", options.screenshot, "Write a PNG of the window after the last frame");
  command.add_option("--set", options.sets, "NAME=VALUE: set a control before the first frame (repeatable)");
  if (plots) command.add_option("--plot-csv", options.plotCsv, "Write the plotted curves as CSV");
  command.add_flag("--print-view", options.printView, "Print the 3D view's rectangle and camera as JSON");
}

namespace {
// A screenshot is PNG data; a name that promises another format is a usage error, caught before
// the window opens.
const ScriptOptions& checked(const ScriptOptions& script) {
  if (!script.screenshot.empty() && lowercaseExtension(script.screenshot) != ".png") {
    throw UsageError(fmt::format("--screenshot {}: screenshots are PNG files; name it .png", script.screenshot));
  }
  return script;
}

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
    : script_(checked(script)), context_(size.x, size.y, title) {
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

gl::Framebuffer& SceneView::target(glm::ivec4 rect) {
  const glm::ivec2 size{std::max(rect.z, 1), std::max(rect.w, 1)};
  if (!target_ || target_->size() != size) target_ = std::make_unique<gl::Framebuffer>(size);
  target_->bind();
  return *target_;
}

void SceneView::draw(gl::Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV, ToneMapper mapper) {
  renderer.draw(camera, target(rect).size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  presenter_.drawImage(target_->colorTexture(), rect, exposureEV, mapper);
}

void SceneView::drawLightCounts(gl::Renderer& renderer, const Camera& camera, glm::ivec4 rect, float maxCount) {
  renderer.drawLightCounts(camera, target(rect).size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  presenter_.drawHeatMap(target_->colorTexture(), rect, maxCount);
}

void SceneView::drawPicture(const Image& picture, glm::ivec4 rect) {
  if (picture.width == 0 || picture.height == 0) return;
  // GL rows go bottom first; the picture's top row first.
  std::vector<float> rows(picture.rgba.size());
  const std::size_t rowFloats = static_cast<std::size_t>(picture.width) * 4;
  for (int y = 0; y < picture.height; ++y) {
    std::copy_n(picture.pixel(0, picture.height - 1 - y), rowFloats, rows.begin() + static_cast<std::ptrdiff_t>(y * rowFloats));
  }
  const gl::FloatTexture2D texture({picture.width, picture.height}, rows);
  const float scale = std::min(static_cast<float>(rect.z) / static_cast<float>(picture.width),
                               static_cast<float>(rect.w) / static_cast<float>(picture.height));
  const glm::ivec2 fitted{static_cast<int>(static_cast<float>(picture.width) * scale), static_cast<int>(static_cast<float>(picture.height) * scale)};
  presenter_.drawImage(texture.id(), {rect.x, rect.y + rect.w - fitted.y, fitted.x, fitted.y});
}

void beginSidePanel(const char* title, float width, glm::ivec2 window) {
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({width, static_cast<float>(window.y)});
  ImGui::Begin(title, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
}

glm::ivec4 viewRectRightOf(float panelWidth, glm::ivec2 window) {
  const int panel = static_cast<int>(panelWidth);
  return {panel, 0, std::max(window.x - panel, 1), window.y};
}

void showPackedLight(const PackedLight& p) {
  ImGui::Text("What the shader receives (uniform arrays):");
  ImGui::Text("lightPositions[0]      = (%.3g, %.3g, %.3g, %.3g)", p.position.x, p.position.y, p.position.z, p.position.w);
  ImGui::Text("lightColors[0]         = (%.3g, %.3g, %.3g, %.5g)", p.color.x, p.color.y, p.color.z, p.color.w);
  ImGui::Text("spotlightDirections[0] = (%.3g, %.3g, %.3g, %.5g)", p.spotDirection.x, p.spotDirection.y,
              p.spotDirection.z, p.spotDirection.w);
  ImGui::Text("lightAttenuations[0]   = (%.3g, %.3g, %.3g, %.3g)", p.attenuation.x, p.attenuation.y, p.attenuation.z,
              p.attenuation.w);
}

void printView(glm::ivec4 rect, glm::ivec2 window, const Camera& camera) {
  const auto v3 = [](glm::vec3 v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); };
  std::printf("{\"view\": [%d, %d, %d, %d], \"window\": [%d, %d], \"camera\": {\"type\": \"%s\", \"position\": %s, "
              "\"target\": %s, \"up\": %s, \"fovY\": %g, \"height\": %g, \"near\": %g, \"far\": %g}}\n",
              rect.x, rect.y, rect.z, rect.w, window.x, window.y,
              camera.type == Camera::Type::Perspective ? "perspective" : "orthographic", v3(camera.position).c_str(),
              v3(camera.target).c_str(), v3(camera.up).c_str(), static_cast<double>(camera.fovY),
              static_cast<double>(camera.height), static_cast<double>(camera.near), static_cast<double>(camera.far));
  std::fflush(stdout);
}

}  // namespace lightpack::ui
