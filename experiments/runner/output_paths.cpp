#include "runner/output_paths.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace wake {
namespace fs = std::filesystem;

namespace {

std::string permissionReason(const fs::path& p, const char* what) {
  if (access(p.c_str(), W_OK) == 0) return "";
  return std::string(what) + " '" + p.string() + "' is not writable (" + std::strerror(errno) + ")";
}

// The resolved form of a path that need not exist yet.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::path(path).lexically_normal() : p;
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) return true;
  return resolved(a) == resolved(b);
}

// "'path' rest": built by appends, as g++ 12 warns falsely (-Wrestrict) on operator+ chains.
std::string quoted(const std::string& before, const std::string& path, const char* rest) {
  return std::string(before).append("'").append(path).append("' ").append(rest);
}

}  // namespace

std::string unwritableReason(const std::string& path) {
  if (path.empty()) return "the path is empty";
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) return quoted("", path, "is a folder");
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::exists(parent, ec)) return quoted("the folder ", parent.string(), "does not exist");
  if (!fs::is_directory(parent, ec)) return quoted("", parent.string(), "is not a folder");
  if (fs::exists(p, ec)) return permissionReason(p, "the file");
  return permissionReason(parent, "the folder");
}

std::string pathCollision(const std::vector<PathRole>& paths) {
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      const PathRole &a = paths[i], &b = paths[j];
      if ((a.written || b.written) && sameFile(a.path, b.path))
        return a.role + " '" + a.path + "' and " + b.role + " '" + b.path + "' are the same file";
    }
  return "";
}

}  // namespace wake
