// libFuzzer target: arbitrary bytes as a scene file. Rejecting them is fine (invalid JSON, or a
// SceneError naming the key); anything else (another exception, a crash, undefined behaviour,
// a leak under the sanitizers) is a bug in the scene loader.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>

#include "runner/scene_config.h"
#include "runner/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // As loadSceneFile reads a file: comments allowed; no exceptions, a parse error discards.
  const nlohmann::json doc = nlohmann::json::parse(data, data + size, nullptr,
                                                   /*allow_exceptions=*/false,
                                                   /*ignore_comments=*/true);
  if (doc.is_discarded()) return 0;
  try {
    const wake::SceneConfig scene = wake::parseScene(doc, "fuzz.json");
    (void)scene;
  } catch (const wake::SceneError&) {
    // Bad input, reported as such: the expected outcome for most inputs.
  }
  return 0;
}
