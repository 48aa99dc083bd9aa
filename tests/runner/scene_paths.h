// Where the tests find the project's scene files (set by tests/runner/CMakeLists.txt).
#pragma once

#include <string>

namespace wake::test {

inline std::string scenePath(const std::string& name) {
  return std::string(WAKE_SCENE_DIR) + "/" + name + ".json";
}

}  // namespace wake::test
