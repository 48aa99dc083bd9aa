// libFuzzer target: arbitrary bytes as a scene file. Rejecting them is fine (invalid JSON, a
// duplicate key, nesting too deep, or a SceneError naming the key); anything else (another
// exception, a crash, undefined behaviour, a leak under the sanitizers) is a bug in the scene
// loader.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/json_reader.h"
#include "scene/scene_config.h"
#include "scene/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // As loadSceneFile reads a file: the same checked parser, then the scene's validation.
  try {
    const nlohmann::json doc = wake::parseSceneDocument(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    const wake::SceneConfig scene = wake::parseScene(doc, "fuzz.json");
    (void)scene;
  } catch (const wake::SceneError&) {
    // Bad input, reported as such: the expected outcome for most inputs.
  }
  return 0;
}
