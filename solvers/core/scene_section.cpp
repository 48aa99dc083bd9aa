#include "core/scene_section.h"

#include <sstream>

namespace wake {
namespace {

// A Markdown table cell: a '|' in the text would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string choiceList(const std::vector<std::string>& choices) {
  std::string s;
  for (const std::string& c : choices) s.append(s.empty() ? "" : " | ").append("`" + c + "`");
  return s;
}

}  // namespace

std::string sectionReference(const std::vector<SceneSection>& sections) {
  using Kind = SectionParameter::Kind;
  std::ostringstream md;
  for (const SceneSection& s : sections) {
    md << "## " << s.name << "\n\n"
       << s.meaning << "\n\n"
       << "| key | type | range | default | unit | meaning | source |\n"
       << "|---|---|---|---|---|---|---|\n";
    for (const SectionParameter& p : s.parameters) {
      std::string type, range, fallback;
      switch (p.kind) {
        case Kind::kNumber:
        case Kind::kInteger:
          type = p.kind == Kind::kNumber ? "number" : "integer";
          range = p.range.describe();
          fallback = formatNumber(p.default_number);
          break;
        case Kind::kBoolean:
          type = "boolean";
          range = "`true` | `false`";
          fallback = p.default_boolean ? "`true`" : "`false`";
          break;
        case Kind::kChoice:
          type = "choice";
          range = choiceList(p.choices);
          fallback = "`" + p.default_choice + "`";
          break;
      }
      if (!p.derived_default.empty()) fallback = "derived: " + p.derived_default;
      std::string meaning = p.meaning;
      if (!p.old_name.empty())
        meaning += " (formerly `" + p.old_name +
                   "`, still read with a notice; both at once are "
                   "refused)";
      md << "| `" << p.name << "` | " << type << " | " << cell(range) << " | " << cell(fallback)
         << " | " << cell(p.unit) << " | " << cell(meaning) << " | " << cell(p.source) << " |\n";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace wake
