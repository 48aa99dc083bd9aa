#!/usr/bin/env bash
# Extracts the Stanford bunny (bunny00.off: 37,706 vertices, 75,408 faces, closed) from the CGAL
# data archive that Debian's libcgal-demo package installs. Usage: fetch_bunny.sh DEST_DIR [ARCHIVE]
# Idempotent; exits 2 (with a message) if the archive is missing, so callers can skip bunny work.
set -euo pipefail

dest=${1:?usage: fetch_bunny.sh DEST_DIR [ARCHIVE]}
archive=${2:-/usr/share/doc/libcgal-dev/data.tar.gz}
member=data/meshes/bunny00.off

if [[ -s "$dest/bunny00.off" ]]; then
  exit 0
fi
if [[ ! -f "$archive" ]]; then
  echo "fetch_bunny: $archive not found (install the Debian package libcgal-demo)" >&2
  exit 2
fi
mkdir -p "$dest"
tar -xzf "$archive" -C "$dest" --strip-components=2 "$member"
echo "fetch_bunny: wrote $dest/bunny00.off"
