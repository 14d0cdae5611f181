// The windowed tools' window (explorers, viewer): GLFW with an OpenGL 3.3 core context and Dear
// ImGui, which sleeps while idle and follows the scripting options (script_options.hpp). The
// rest of the tools' shared layer: panels.hpp (layout, widgets); the 3D view is gl::SceneView.
#pragma once

#include "lightpack/gl/context.hpp"
#include "ui/script_options.hpp"

#include <glm/vec2.hpp>

#include <string>

namespace lightpack::ui {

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

}  // namespace lightpack::ui
