// Strict reading of one JSON object of a scene file: every key read is checked for type and
// range, every key never read is an error (with the closest known key as a suggestion), and the
// values actually used, defaults included, are collected so the output can record them all.
#pragma once

#include <istream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/parameter_range.h"
#include "core/vec3.h"

namespace wake {

// Deeper than any scene needs (they nest 4-5 levels); a bound, because copying and comparing a
// JSON value recurse once per level and a document nested 150,000 deep overflows the stack.
constexpr int kMaxSceneDepth = 64;

// Parses a scene document (comments allowed). Throws SceneError for invalid JSON (key '<file>'),
// a number beyond double range, a key given twice in one object (naming the key: the JSON
// standard leaves the meaning open and nlohmann keeps the last one silently) and nesting deeper
// than kMaxSceneDepth (naming the key where it happens).
nlohmann::json parseSceneDocument(std::istream& in, const std::string& file);
nlohmann::json parseSceneDocument(const std::string& text, const std::string& file);

// Throws SceneError (key '<top>') if `document` nests deeper than kMaxSceneDepth; walks it
// without recursion, so it is safe on any document built in memory.
void requireSceneDepth(const nlohmann::json& document, const std::string& file);

// Edit distance, for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);

class JsonReader {
 public:
  // `object` and `resolved` must outlive the reader. `path` is the dotted key of the object
  // ("" at the top); the values used are written into `resolved` under the same keys.
  JsonReader(const nlohmann::json& object, std::string path, std::string file,
             nlohmann::json& resolved);

  double number(const std::string& key, double fallback, Range range = {});
  double requiredNumber(const std::string& key, Range range = {});
  long long integer(const std::string& key, long long fallback, Range range = {});
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  // An array of strings, each one of `allowed`.
  std::vector<std::string> choiceList(const std::string& key,
                                      const std::vector<std::string>& fallback,
                                      const std::vector<std::string>& allowed);
  Vec3 vec3(const std::string& key, const Vec3& fallback);
  Vec3 requiredVec3(const std::string& key);

  bool has(const std::string& key) const { return object_.contains(key); }
  // Whether the document gives `key`, under its own name or an old one (acceptOldName).
  bool gives(const std::string& key) const;
  // A key renamed: a document that still gives `old_key` is read as if it gave `new_key` (its
  // value recorded under the new name), with a note in `notices` naming both; giving both is
  // an error. Call before reading `new_key`.
  void acceptOldName(const std::string& old_key, const std::string& new_key,
                     std::vector<std::string>& notices);
  // Marks key as known and returns its sub-object (or an empty object if absent).
  JsonReader child(const std::string& key);
  // Marks key as known and returns the array (empty if absent); each element is an object.
  std::vector<JsonReader> childArray(const std::string& key);

  // Throws SceneError on the first key that was never asked for.
  void rejectUnknownKeys() const;
  // "; 'k' is not a known key (misspelt?)" for the unknown key here nearest to `key`, or "".
  std::string misspeltAs(const std::string& key) const;

  std::string keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  const std::string& file() const { return file_; }

 private:
  const nlohmann::json* lookup(const std::string& key);

  const nlohmann::json& object_;
  std::string path_;
  std::string file_;
  std::vector<std::string> known_;
  std::vector<std::pair<std::string, std::string>> old_names_;  // (new key, old key)
  nlohmann::json* resolved_;
};

}  // namespace wake
