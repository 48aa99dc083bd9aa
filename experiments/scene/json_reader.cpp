#include "scene/json_reader.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

#include "scene/scene_error.h"

namespace wake {
namespace {

std::string typeName(const nlohmann::json& v) {
  return v.type_name();
}

// The parser callback that refuses duplicate keys and deep nesting while the document is read,
// before any deep value exists. It tracks the dotted path of the value being read for messages.
class DocumentChecker {
 public:
  explicit DocumentChecker(std::string file) : file_(std::move(file)) {}

  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        countElement();
        if (levels_.size() >= static_cast<std::size_t>(kMaxSceneDepth))
          throw SceneError(file_, path(),
                           "nests deeper than " + std::to_string(kMaxSceneDepth) +
                               " levels of objects and arrays (allowed: at most " +
                               std::to_string(kMaxSceneDepth) + ")");
        levels_.push_back({event == Event::array_start, 0, "", {}});
        break;
      case Event::object_end:
      case Event::array_end:
        levels_.pop_back();
        break;
      case Event::key: {
        Level& level = levels_.back();
        level.key = parsed.get<std::string>();
        if (!level.keys.insert(level.key).second)
          throw SceneError(file_, path(),
                           "is given twice in one object (allowed: each key once; the JSON "
                           "reader would keep only the last silently)");
        break;
      }
      case Event::value:
        countElement();
        break;
    }
    return true;
  }

 private:
  struct Level {
    bool array;
    std::size_t elements;  // arrays: elements started so far
    std::string key;       // objects: the key being read
    std::set<std::string> keys;
  };

  void countElement() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().elements;
  }
  // The dotted key of the value being read, as the scene messages name keys ("a.b[2].c").
  std::string path() const {
    std::string p;
    for (const Level& l : levels_) {
      if (l.array) {
        p.append("[").append(std::to_string(l.elements == 0 ? 0 : l.elements - 1)).append("]");
      } else if (!l.key.empty()) {
        p.append(p.empty() ? "" : ".").append(l.key);
      }
    }
    return p.empty() ? "<top>" : p;
  }

  std::string file_;
  std::vector<Level> levels_;
};

template <class Input>
nlohmann::json parseChecked(Input&& input, const std::string& file) {
  try {
    return nlohmann::json::parse(std::forward<Input>(input), DocumentChecker(file),
                                 /*allow_exceptions=*/true, /*ignore_comments=*/true);
  } catch (const nlohmann::json::parse_error& e) {
    throw SceneError(file, "<file>", std::string("is not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // e.g. out_of_range 406: a number beyond double range such as 1e400.
    throw SceneError(file, "<file>", std::string("is not usable JSON: ") + e.what());
  }
}

}  // namespace

nlohmann::json parseSceneDocument(std::istream& in, const std::string& file) {
  return parseChecked(in, file);
}

nlohmann::json parseSceneDocument(const std::string& text, const std::string& file) {
  return parseChecked(text, file);
}

void requireSceneDepth(const nlohmann::json& document, const std::string& file) {
  std::vector<std::pair<const nlohmann::json*, int>> pending = {{&document, 1}};
  while (!pending.empty()) {
    const auto [value, depth] = pending.back();
    pending.pop_back();
    if (!value->is_structured()) continue;
    if (depth > kMaxSceneDepth)
      throw SceneError(file, "<top>",
                       "nests deeper than " + std::to_string(kMaxSceneDepth) +
                           " levels of objects and arrays (allowed: at most " +
                           std::to_string(kMaxSceneDepth) + ")");
    for (const nlohmann::json& child : *value) pending.emplace_back(&child, depth + 1);
  }
}

namespace {

// "a", "b", "c" for messages.
std::string quotedList(const std::vector<std::string>& items) {
  std::string list;
  for (const std::string& a : items) {
    if (!list.empty()) list.append(", ");
    list.append("\"").append(a).append("\"");
  }
  return list;
}

}  // namespace

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

JsonReader::JsonReader(const nlohmann::json& object, std::string path, std::string file,
                       nlohmann::json& resolved)
    : object_(object), path_(std::move(path)), file_(std::move(file)), resolved_(&resolved) {
  if (!object_.is_object()) fail("", std::string("must be an object, got ") + typeName(object_));
  if (!resolved_->is_object()) *resolved_ = nlohmann::json::object();
}

void JsonReader::fail(const std::string& key, const std::string& problem) const {
  throw SceneError(file_, key.empty() ? (path_.empty() ? "<top>" : path_) : keyPath(key), problem);
}

const nlohmann::json* JsonReader::lookup(const std::string& key) {
  known_.push_back(key);
  auto it = object_.find(key);
  if (it != object_.end()) return &*it;
  for (const auto& [now, old] : old_names_)
    if (now == key) return &object_.at(old);
  return nullptr;
}

void JsonReader::acceptOldName(const std::string& old_key, const std::string& new_key,
                               std::vector<std::string>& notices) {
  if (!has(old_key)) return;
  if (has(new_key))
    fail(old_key, "is the old name of '" + keyPath(new_key) + "'; give only '" + new_key + "'");
  known_.push_back(old_key);
  old_names_.emplace_back(new_key, old_key);
  notices.push_back(file_ + ": key '" + keyPath(old_key) + "' is deprecated: it is now '" +
                    keyPath(new_key) + "' (same meaning and range); read as such");
}

bool JsonReader::gives(const std::string& key) const {
  if (has(key)) return true;
  for (const auto& [new_key, old_key] : old_names_)
    if (new_key == key && has(old_key)) return true;
  return false;
}

double JsonReader::number(const std::string& key, double fallback, Range range) {
  const nlohmann::json* v = lookup(key);
  double value = fallback;
  if (v) {
    if (!v->is_number())
      fail(key, "must be a number in " + range.describe() + ", got " + typeName(*v));
    value = v->get<double>();
  }
  if (!range.contains(value))
    fail(key, "must be in " + range.describe() + ", got " + formatNumber(value));
  (*resolved_)[key] = value;
  return value;
}

std::string JsonReader::misspeltAs(const std::string& key) const {
  // A missing required key is most often a misspelt one: name the unknown key nearest to it.
  std::string best;
  std::size_t best_distance = 4;
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    const std::size_t d = editDistance(it.key(), key);
    if (d < best_distance) best_distance = d, best = it.key();
  }
  return best.empty() ? "" : "; '" + best + "' is not a known key (misspelt?)";
}

double JsonReader::requiredNumber(const std::string& key, Range range) {
  if (!object_.contains(key))
    fail(key, "is required (a number in " + range.describe() + ")" + misspeltAs(key));
  return number(key, 0.0, range);
}

long long JsonReader::integer(const std::string& key, long long fallback, Range range) {
  const nlohmann::json* v = lookup(key);
  long long value = fallback;
  if (v) {
    if (!v->is_number_integer())
      fail(key, "must be an integer in " + range.describe() + ", got " + v->dump());
    value = v->get<long long>();
  }
  if (!range.contains(static_cast<double>(value)))
    fail(key, "must be an integer in " + range.describe() + ", got " + std::to_string(value));
  (*resolved_)[key] = value;
  return value;
}

bool JsonReader::boolean(const std::string& key, bool fallback) {
  const nlohmann::json* v = lookup(key);
  bool value = fallback;
  if (v) {
    if (!v->is_boolean()) fail(key, "must be true or false, got " + v->dump());
    value = v->get<bool>();
  }
  (*resolved_)[key] = value;
  return value;
}

std::string JsonReader::string(const std::string& key, const std::string& fallback) {
  const nlohmann::json* v = lookup(key);
  std::string value = fallback;
  if (v) {
    if (!v->is_string()) fail(key, "must be a string, got " + typeName(*v));
    value = v->get<std::string>();
  }
  (*resolved_)[key] = value;
  return value;
}

std::string JsonReader::choice(const std::string& key, const std::string& fallback,
                               const std::vector<std::string>& allowed) {
  std::string value = string(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    fail(key, "must be one of " + quotedList(allowed) + ", got \"" + value + "\"");
  }
  return value;
}

std::vector<std::string> JsonReader::choiceList(const std::string& key,
                                                const std::vector<std::string>& fallback,
                                                const std::vector<std::string>& allowed) {
  const nlohmann::json* v = lookup(key);
  std::vector<std::string> value = fallback;
  const std::string list = quotedList(allowed);
  if (v) {
    if (!v->is_array())
      fail(key, "must be an array of strings from " + list + ", got " + v->dump());
    value.clear();
    for (const auto& e : *v) {
      if (!e.is_string() ||
          std::find(allowed.begin(), allowed.end(), e.get<std::string>()) == allowed.end())
        fail(key, "entries must be one of " + list + ", got " + e.dump());
      value.push_back(e.get<std::string>());
    }
  }
  (*resolved_)[key] = value;
  return value;
}

Vec3 JsonReader::vec3(const std::string& key, const Vec3& fallback) {
  const nlohmann::json* v = lookup(key);
  Vec3 value = fallback;
  if (v) {
    const bool ok = v->is_array() && v->size() == 3 &&
                    std::all_of(v->begin(), v->end(), [](const auto& e) { return e.is_number(); });
    if (!ok) fail(key, "must be an array of 3 numbers, got " + v->dump());
    value = {(*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>()};
    if (!isFinite(value)) fail(key, "must be finite, got " + v->dump());
  }
  (*resolved_)[key] = {value.x, value.y, value.z};
  return value;
}

Vec3 JsonReader::requiredVec3(const std::string& key) {
  if (!object_.contains(key)) fail(key, "is required (an array of 3 numbers)" + misspeltAs(key));
  return vec3(key, {});
}

JsonReader JsonReader::child(const std::string& key) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  const nlohmann::json* v = lookup(key);
  if (v && !v->is_object()) fail(key, "must be an object, got " + typeName(*v));
  (*resolved_)[key] = nlohmann::json::object();
  return JsonReader(v ? *v : kEmpty, keyPath(key), file_, (*resolved_)[key]);
}

std::vector<JsonReader> JsonReader::childArray(const std::string& key) {
  const nlohmann::json* v = lookup(key);
  std::vector<JsonReader> out;
  if (!v) return out;
  if (!v->is_array()) fail(key, "must be an array of objects, got " + typeName(*v));
  // Sized before taking element addresses: the array must not reallocate afterwards.
  nlohmann::json& slots = (*resolved_)[key] = nlohmann::json::array();
  for (std::size_t i = 0; i < v->size(); ++i) slots.push_back(nlohmann::json::object());
  for (std::size_t i = 0; i < v->size(); ++i)
    out.emplace_back((*v)[i], keyPath(key) + "[" + std::to_string(i) + "]", file_, slots[i]);
  return out;
}

void JsonReader::rejectUnknownKeys() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    std::string best;
    std::size_t best_distance = 4;  // suggest only plausible misspellings
    for (const std::string& k : known_) {
      const std::size_t d = editDistance(it.key(), k);
      if (d < best_distance) best_distance = d, best = k;
    }
    std::string known;
    for (const std::string& k : known_) known += (known.empty() ? "" : ", ") + k;
    fail(it.key(), "is not a known key" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                       "; known keys here: " + known);
  }
}

}  // namespace wake
