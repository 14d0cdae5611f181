#include "render_views.hpp"

#include "lightpack/error.hpp"
#include "lightpack/spelling.hpp"

#include <fmt/format.h>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace lightpack::cli {

std::string replacedAll(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size())) text.replace(at, key.size(), value);
  return text;
}

std::string cameraList(const std::vector<Camera>& cameras) {
  std::string out;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    out += fmt::format("{}{}{}", i ? ", " : "", i, cameras[i].name.empty() ? "" : " \"" + cameras[i].name + "\"");
  }
  return out;
}

namespace {

// A camera's name as part of a file name: what a path would read as a folder or more ("/",
// "..") becomes "_"; no name, or nothing left, is its index.
std::string fileNameOf(const Camera& camera, std::size_t index) {
  std::string name = camera.name;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.' && c != ' ') c = '_';
  }
  return name.empty() || name.find_first_not_of('.') == std::string::npos ? std::to_string(index) : name;
}

// The file's cameras, or the scene's one (a scene file, a glTF file framed for want of one).
std::vector<Camera> camerasOf(const Scene& scene) { return scene.cameras.empty() ? std::vector<Camera>{scene.camera} : scene.cameras; }

bool isIndex(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The cameras --camera names, by their index in the file.
std::vector<std::size_t> chosenCameras(const std::vector<Camera>& cameras, const std::string& wanted) {
  if (wanted.empty()) return {0};
  std::vector<std::size_t> all(cameras.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  if (wanted == "all") return all;
  const auto count = [&] { return fmt::format("the scene has {} camera{}: {}", cameras.size(), cameras.size() == 1 ? "" : "s", cameraList(cameras)); };
  if (isIndex(wanted)) {
    const std::size_t index = wanted.size() < 10 ? std::stoul(wanted) : cameras.size();  // 10 digits: beyond any file
    if (index >= cameras.size()) throw Error(fmt::format("--camera {}: {}", wanted, count()));
    return {index};
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    if (cameras[i].name == wanted) return {i};
    names.push_back(cameras[i].name);
  }
  const std::string near = closestName(wanted, names);
  throw Error(fmt::format("--camera {}: no camera has that name{}; {}", wanted, near.empty() ? "" : " (did you mean \"" + near + "\"?)", count()));
}

}  // namespace

Camera turned(const Camera& camera, int step, int steps) {
  const float angle = glm::two_pi<float>() * static_cast<float>(step) / static_cast<float>(steps);
  const glm::mat3 turn(glm::rotate(glm::mat4(1), angle, glm::vec3(0, 1, 0)));
  Camera out = camera;
  out.position = camera.target + turn * (camera.position - camera.target);
  out.up = turn * camera.up;
  return out;
}

std::vector<View> viewsOf(const Scene& scene, const ViewRequest& request) {
  const std::vector<Camera> cameras = camerasOf(scene);
  std::vector<View> views;
  for (const std::size_t i : chosenCameras(cameras, request.camera)) {
    const std::string name = fileNameOf(cameras[i], i);
    if (request.turntable <= 1) {
      views.push_back({cameras[i], static_cast<int>(views.size()), name});
      continue;
    }
    for (int step = 0; step < request.turntable; ++step) {
      if (request.step && *request.step != step) continue;
      const int index = request.step ? step : static_cast<int>(views.size());
      views.push_back({turned(cameras[i], step, request.turntable), index, name});
    }
  }
  return views;
}

std::string placeOf(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

bool namesViews(const std::string& pattern) {
  return pattern.find("{view}") != std::string::npos || pattern.find("{camera}") != std::string::npos;
}

std::string withView(const std::string& pattern, const View& view) {
  return replacedAll(replacedAll(pattern, "{view}", std::to_string(view.index)), "{camera}", view.cameraName);
}

}  // namespace lightpack::cli
