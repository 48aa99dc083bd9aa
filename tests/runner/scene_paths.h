// Where the tests find the project's scene files (WAKE_SCENE_DIR, set by each test directory's
// CMakeLists.txt), and a shipped scene read as a JSON document for a test to edit before
// parseScene.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace wake::test {

inline std::string scenePath(const std::string& name) {
  return std::string(WAKE_SCENE_DIR) + "/" + name + ".json";
}

inline nlohmann::json sceneDocument(const std::string& name) {
  std::ifstream in(scenePath(name));
  if (!in) throw std::runtime_error("cannot open scene " + scenePath(name));
  return nlohmann::json::parse(in);
}

}  // namespace wake::test
