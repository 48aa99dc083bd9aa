// Checks of the files a run will write, made before the scene is built and before anything is
// written: a file that cannot be created is reported with its reason (not HDF5's "H5Fcreate
// failed" after minutes of building), and two roles that name one file (the checkpoint over the
// output, the output over its scene) are refused instead of overwriting each other.
#pragma once

#include <string>
#include <vector>

namespace wake {

// Why a file cannot be created or replaced at `path`, or "" if it can: an empty path, a folder in
// the way, a missing parent folder, a parent that is not a folder, no write permission.
std::string unwritableReason(const std::string& path);

struct PathRole {
  std::string role;  // how the user named it, e.g. "--out", "--checkpoint", "the scene file"
  std::string path;
  bool written;  // false for inputs (the scene, the checkpoint resumed from)
};

// "ROLE A 'a' and ROLE B 'b' are the same file" for the first pair naming one file of which at
// least one is written, or "". Paths are compared resolved (absolute, "..", symlinks, hard links).
std::string pathCollision(const std::vector<PathRole>& paths);

}  // namespace wake
