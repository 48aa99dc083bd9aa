"""CMake states the layering: every project library links (directly or through the libraries it
links) each library whose folder its code includes. A library that included vortex/ but linked
only wake_core would build today by luck of the link order and break the first time it is linked
alone. The checker reads the CMakeLists.txt files and the #include lines, nothing built; a second
test shows it finds a missing link in a small tree of its own."""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# The folders whose CMakeLists.txt declare the libraries of the solver and the runner.
LIBRARY_FOLDERS = ("solvers", "experiments")
ADD_LIBRARY = re.compile(r"add_library\((\w+)\s+STATIC\s+([^)]*)\)", re.S)
LINK = re.compile(r"target_link_libraries\((\w+)\s+([^)]*)\)", re.S)
INCLUDE = re.compile(r'^#include "([a-z_]+)/([\w.]+)"', re.M)


def libraries(root: Path):
    """{library: (folder, [source paths])} and {library: {linked targets}} of root's CMake files."""
    libs, links = {}, {}
    for base in LIBRARY_FOLDERS:
        for cmake in sorted((root / base).rglob("CMakeLists.txt")):
            text = re.sub(r"#[^\n]*", "", cmake.read_text())
            for name, body in ADD_LIBRARY.findall(text):
                libs[name] = (cmake.parent, [cmake.parent / s for s in body.split() if s.endswith(".cpp")])
            for name, body in LINK.findall(text):
                links.setdefault(name, set()).update(w for w in body.split() if w not in ("PUBLIC", "PRIVATE"))
    return libs, links


def reachable(name: str, links: dict) -> set:
    seen, todo = set(), [name]
    while todo:
        n = todo.pop()
        for m in links.get(n, ()):
            if m not in seen:
                seen.add(m)
                todo.append(m)
    return seen


def included_folders(folder: Path, sources) -> set:
    """Folders named by the #include "folder/file" lines of `sources` and of the headers of
    `folder` they include, transitively within the folder."""
    out, todo, done = set(), list(sources), set()
    while todo:
        path = todo.pop()
        if path in done or not path.exists():
            continue
        done.add(path)
        for top, name in INCLUDE.findall(path.read_text()):
            out.add(top)
            if top == folder.name:
                todo.append(folder / name)
    return out


def violations(root: Path) -> list:
    """'lib includes top/ but does not link lib2' for every missing link."""
    libs, links = libraries(root)
    owners = {}
    for name, (folder, _) in libs.items():
        owners.setdefault(folder.name, set()).add(name)
    found = []
    for name, (folder, sources) in sorted(libs.items()):
        linked = reachable(name, links) | {name}
        for top in sorted(included_folders(folder, sources)):
            needed = owners.get(top)
            if needed and top != folder.name and not needed & linked:
                found.append(f"{name} includes {top}/ but does not link {' or '.join(sorted(needed))}")
    return found


def test_every_library_links_what_it_includes():
    libs, _ = libraries(ROOT)
    assert {"wake_core", "wake_vortex", "wake_turbulence", "wake_scene", "wake_runner"} <= set(libs)
    assert violations(ROOT) == []


def test_the_checker_finds_a_missing_link(tmp_path):
    for folder, lib, links, include in (("core", "t_core", "", ""), ("vortex", "t_vortex", "t_core", "core"),
                                        ("turbulence", "t_turbulence", "t_core", "vortex")):
        d = tmp_path / "solvers" / folder
        d.mkdir(parents=True)
        (d / "CMakeLists.txt").write_text(f"add_library({lib} STATIC a.cpp)\n"
                                          + (f"target_link_libraries({lib} PUBLIC {links})\n" if links else ""))
        (d / "a.cpp").write_text(f'#include "{folder}/a.h"\n')
        (d / "a.h").write_text(f'#include "{include}/a.h"\n' if include else "")
    assert violations(tmp_path) == ["t_turbulence includes vortex/ but does not link t_vortex"]
    cmake = tmp_path / "solvers" / "turbulence" / "CMakeLists.txt"
    cmake.write_text(cmake.read_text().replace("PUBLIC t_core", "PUBLIC t_vortex"))
    assert violations(tmp_path) == []


# The runner reaches the variants only through the registry (variants/) and what they declare on
# the state (core/: fields, frame attributes, scene sections); the generated wake/build_info.h is
# the build's, not the wake's.
VARIANT_FOLDERS = ("synthesis", "turbulence", "surface", "vortex")


def runner_includes_of_variants(root: Path) -> list:
    found = []
    for path in sorted((root / "experiments" / "runner").glob("*.[ch]*")):
        for top, name in INCLUDE.findall(path.read_text()):
            if top in VARIANT_FOLDERS and (top, name) != ("wake", "build_info.h"):
                found.append(f"{path.name} includes {top}/{name}")
    return found


def test_the_runner_names_no_variant_physics(tmp_path):
    assert runner_includes_of_variants(ROOT) == []
    runner = tmp_path / "experiments" / "runner"
    runner.mkdir(parents=True)
    (runner / "simulation.cpp").write_text('#include "wake/build_info.h"\n#include "synthesis/wake_state.h"\n')
    assert runner_includes_of_variants(tmp_path) == ["simulation.cpp includes synthesis/wake_state.h"]
