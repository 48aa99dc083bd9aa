// Bad input: names the file, the key and what is allowed. The runner exits with code 2 on it.
#pragma once

#include <stdexcept>
#include <string>

namespace wake {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, const std::string& key, const std::string& problem)
      : std::runtime_error(file + ": key '" + key + "': " + problem), file_(file), key_(key) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

}  // namespace wake
