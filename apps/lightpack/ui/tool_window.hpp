// The small layer the windowed tools share (explorers, viewer): a GLFW window with Dear ImGui,
// the scripting options that let tests and docs drive them with no person, and a 3D view that
// shows a lightpack renderer's linear image sRGB-encoded.
#pragma once

#include "lightpack/gl/context.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/presenter.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/packing.hpp"
#include "ui/settings.hpp"

#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lightpack::ui {

/// --frames, --screenshot, --set, --plot-csv, --print-view.
struct ScriptOptions {
  int frames = 0;                 ///< stop after this many frames (0: until the window closes)
  std::string screenshot;         ///< PNG of the window after the last frame
  std::vector<std::string> sets;  ///< NAME=VALUE, applied before the first frame
  std::string plotCsv;            ///< the plotted curve as CSV (explorers)
  bool printView = false;         ///< print the 3D view's rectangle and camera as JSON (tests)
};
void addScriptOptions(CLI::App& command, ScriptOptions& options, bool plots);

/// A window with an OpenGL 3.3 core context and Dear ImGui (GLFW and OpenGL 3 backends).
class ToolWindow {
 public:
  ToolWindow(const std::string& title, glm::ivec2 size, const ScriptOptions& script);
  ~ToolWindow();
  ToolWindow(const ToolWindow&) = delete;
  ToolWindow& operator=(const ToolWindow&) = delete;

  /// Waits for events (or polls them while input is settling) and starts an ImGui frame; false
  /// when the tool should stop (window closed, or --frames reached). An idle window sleeps
  /// until the next input instead of redrawing: kSettleFrames after the last input (ImGui needs
  /// a frame or two to lay out what the input changed), then it blocks in glfwWaitEvents;
  /// while a text field has focus it wakes twice a second, for the blinking cursor.
  bool beginFrame();
  /// Draws ImGui, takes the screenshot after the last scripted frame, swaps.
  void endFrame();

  glm::ivec2 framebufferSize() const;
  GLFWwindow* window() const { return context_.window(); }
  int frame() const { return frame_; }
  /// Asks to close; `onClose` may veto it (the viewer asks about unsaved changes).
  bool closeRequested() const;
  void cancelClose();
  /// Called on any input (the GLFW callbacks); the window keeps drawing until the UI settles.
  void noteInput() { inputSeen_ = true; }

 private:
  static constexpr int kSettleFrames = 3;
  void waitForEvents();

  ScriptOptions script_;  // first: checked before the window opens
  gl::WindowContext context_;
  int frame_ = -1;
  int settling_ = kSettleFrames;  // frames still to draw before the window may sleep
  bool inputSeen_ = false;        // set by the GLFW callbacks since the last frame
};

/// Shows a renderer's image in a rectangle of the window (x, y, width, height in framebuffer
/// pixels, origin bottom-left), clamped and sRGB-encoded like a PNG from `lightpack render`.
class SceneView {
 public:
  /// The renderer's picture, exposed by 2^exposureEV and tone-mapped as a PNG would be.
  void draw(gl::Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV = 0,
            ToneMapper mapper = ToneMapper::None);
  /// The light-count debug view as a heat map: black 0, red `maxCount` lights or more.
  void drawLightCounts(gl::Renderer& renderer, const Camera& camera, glm::ivec4 rect, float maxCount);
  /// A picture made on the CPU (linear RGB), fitted into `rect` with its aspect kept.
  void drawPicture(const Image& picture, glm::ivec4 rect);

 private:
  gl::Framebuffer& target(glm::ivec4 rect);
  std::unique_ptr<gl::Framebuffer> target_;
  gl::ImagePresenter presenter_;
};

/// {"view": [x, y, w, h], "window": [w, h], "camera": {...}}: for tests that probe pixels.
void printView(glm::ivec4 rect, glm::ivec2 window, const Camera& camera);

/// Begins the tools' fixed control panel: an ImGui window at the left edge, full height (pair it
/// with ImGui::End()).
void beginSidePanel(const char* title, float width, glm::ivec2 window);

/// The window right of a control panel `panelWidth` pixels wide: where the tools' 3D view goes.
glm::ivec4 viewRectRightOf(float panelWidth, glm::ivec2 window);

/// The four vec4 of the uniform arrays the shader receives for `light`, as ImGui text.
void showPackedLight(const PackedLight& light);

}  // namespace lightpack::ui
