"""The main job's report: one page that gathers what scripts/run_default.sh wrote into a results
folder, with the command behind every table and figure.

    /usr/bin/python3 -m paper_figures.report RESULTS_DIR

writes RESULTS_DIR/report.html (self-contained: the figures are embedded as data URIs, so the file
can be mailed or opened anywhere) and RESULTS_DIR/report.md (the same text, figures linked by
their file names beside it). Nothing is computed here: the page reads the Markdown tables and PNG
figures the main job's analysis steps wrote, and the attributes of its HDF5 runs (code_version,
scene, command line). A table or figure that is not in the folder is named in its section, with
the command that writes it, instead of stopping the report.
"""
from __future__ import annotations

import argparse
import base64
import html
import json
import re
import subprocess
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

# The main job's scenes, in its order; runs of other scenes in the folder follow them.
DEFAULT_SCENES = ("cylinder_static_quick", "bunny_quick", "cylinder_moving_quick")
PY = "/usr/bin/python3"
REPO = Path(__file__).resolve().parent.parent


@dataclass
class Section:
    """A part of the report: the files it shows and the command (from the repository root) that
    wrote them. Table and image entries are (caption, file name in the results folder)."""
    anchor: str
    title: str
    text: str
    command: str
    tables: list = field(default_factory=list)
    images: list = field(default_factory=list)


@dataclass
class Run:
    """The attributes wake-run writes at the root of each HDF5 file (empty strings when absent)."""
    file: str
    scene: str = ""
    variant: str = ""
    status: str = ""
    threads: str = ""
    code_version: str = ""
    command_line: str = ""
    scene_file: str = ""
    liquid: str = ""
    boundary: str = ""
    scene_json: str = ""
    steps: str = ""
    seconds: str = ""  # wall-clock s of the run's steps and output, from its step table
    error: str = ""


def read_run(path: Path) -> Run:
    """One run's root attributes and its resolved scene; a file that cannot be opened (still being
    written, damaged) gives a Run with `error` set."""
    run = Run(path.name)
    try:
        with h5py.File(path, "r") as f:
            a = f.attrs
            get = (lambda k: _text(a[k]) if k in a else "")
            run.scene, run.variant, run.status = get("scene_name"), get("variant"), get("status")
            run.threads, run.code_version = get("threads"), get("code_version")
            run.command_line, run.scene_file = get("command_line"), get("scene_file")
            run.liquid, run.boundary = get("initial_liquid_count"), get("boundary_count")
            if "parameters" in f and "scene_json" in f["parameters"].attrs:
                run.scene_json = _text(f["parameters"].attrs["scene_json"])
            run.steps, run.seconds = _step_time(f)
    except (OSError, KeyError) as e:
        run.error = str(e).splitlines()[0] if str(e) else type(e).__name__
    return run


def _step_time(f) -> tuple[str, str]:
    """(steps, seconds): the number of step rows and the sum of their total_ms and output_ms over
    1000 (the wall-clock time of stepping and writing, without the build of the scene)."""
    steps = f.get("steps")
    if steps is None or "total_ms" not in steps:
        return "", ""
    ms = float(np.sum(steps["total_ms"][()]))
    if "output_ms" in steps:
        ms += float(np.sum(steps["output_ms"][()]))
    return str(len(steps["total_ms"])), f"{ms / 1000.0:.1f}"


def _text(v) -> str:
    return v.decode() if isinstance(v, bytes) else str(v)


def read_runs(results: Path) -> list[Run]:
    """Every *.h5 of the folder, the main job's scenes first."""
    runs = [read_run(p) for p in sorted(results.glob("*.h5"))]
    order = {s: i for i, s in enumerate(DEFAULT_SCENES)}
    return sorted(runs, key=lambda r: (order.get(r.scene, len(order)), r.scene, r.file))


def scenes_of(runs: list[Run]) -> list[str]:
    seen = []
    for r in runs:
        if r.scene and r.scene not in seen:
            seen.append(r.scene)
    return seen or list(DEFAULT_SCENES)


def sections(results: Path, runs: list[Run]) -> list[Section]:
    """The report's sections, each with the command of scripts/run_default.sh that writes its files."""
    r = str(results)
    run_files = " ".join(f"{r}/{s}_*.h5" for s in DEFAULT_SCENES)
    out = [
        Section("table1", "Table 1: time per step by stage (bunny)",
                "Median ms per step of each stage after the warm-up steps, on the bunny scene, beside the "
                "paper's Table 1, with each variant's cost over WCSPH here and in the paper.",
                f"{PY} -m paper_figures.table1 {r} --scene bunny_quick --out {r}/table1",
                tables=[("Table 1", "table1.md")]),
        Section("fig4", "Figure 4: static cylinder",
                "The liquid surface (marching cubes of the colour field) and the wake elements, one column "
                "per variant; below it the near-wake close-up (surface elevation from above, omega_z at "
                "mid-depth, in the body's frame).",
                f"{PY} -m paper_figures.fig4_static_cylinder --results {r} --out {r}/fig4_static_cylinder.png",
                images=[("Figure 4", "fig4_static_cylinder.png"),
                        ("Figure 4, near-wake close-up", "fig4_static_cylinder_near_wake.png")]),
        Section("fig5", "Figure 5: bunny", "As Figure 4, for the bunny.",
                f"{PY} -m paper_figures.fig5_bunny --results {r} --out {r}/fig5_bunny.png",
                images=[("Figure 5", "fig5_bunny.png"), ("Figure 5, near-wake close-up", "fig5_bunny_near_wake.png")]),
        Section("fig6", "Figure 6: moving cylinder", "As Figure 4, for the towed cylinder.",
                f"{PY} -m paper_figures.fig6_moving_cylinder --results {r} --out {r}/fig6_moving_cylinder.png",
                images=[("Figure 6", "fig6_moving_cylinder.png"),
                        ("Figure 6, near-wake close-up", "fig6_moving_cylinder_near_wake.png")]),
        Section("fig7", "Figure 7: time per step", "Time per step of each variant in the three scenes, "
                "stacked by stage.",
                f"{PY} -m paper_figures.fig7_performance {r} --size quick --png {r}/fig7_quick.png",
                images=[("Figure 7", "fig7_quick.png")]),
    ]
    for scene in scenes_of(runs):
        prefix = f"wake_summary_{scene}"
        out.append(Section(
            f"wake-{scene}", f"Near wake, ranking and wake metrics: {scene}",
            "The ranking (near-wake v'_rms against the measured cylinder wake, surface detail, cost), the "
            "near-wake probes and the centreline mean flow with their intervals, and the wake metrics in "
            "Cv per variant (second-half means; the figure shows every frame). analysis/wake_ranking.py, "
            "analysis/near_wake.py and analysis/wake_summary.py say how each number is made.",
            f"{PY} -m analysis.wake_summary {r} --scene {scene} --out {r}/{prefix}",
            tables=[("Ranking", f"{prefix}_ranking.md"), ("Near wake", f"{prefix}_near_wake.md"),
                    ("Centreline mean flow", f"{prefix}_near_wake_mean_flow.md"),
                    ("Wake metrics in Cv", f"{prefix}.md")],
            images=[("Near-wake probes", f"{prefix}_near_wake.png"), ("Wake metrics per frame", f"{prefix}.png")]))
    out += [
        Section("timings", "Time per step by stage, every run", "The same medians as Table 1, for every run.",
                f"{PY} -m analysis.stage_table {run_files} --out {r}/timings",
                tables=[("Timings", "timings.md")]),
        Section("step-times", "Step times", "Wall-clock time of every step of every run.",
                f"{PY} -m analysis.plot_step_times {run_files} --png {r}/step_times.png",
                images=[("Step times", "step_times.png")]),
        Section("last-frames", "Last frames", "The last frame of each run.",
                f"{PY} -m analysis.plot_frame RUN.h5 --frame -1 --png RUN_last_frame.png  (for each run)",
                images=[(Path(run.file).stem, Path(run.file).stem + "_last_frame.png") for run in runs]),
    ]
    return out


def code_versions(runs: list[Run]) -> list[str]:
    return sorted({r.code_version for r in runs if r.code_version})


def analysis_version() -> str:
    """git describe of the tree the report is made from (the analysis code), or 'unknown'."""
    try:
        p = subprocess.run(["git", "-C", str(REPO), "describe", "--always", "--dirty"],
                           capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return p.stdout.strip() or "unknown"


def runs_table(runs: list[Run]) -> tuple[list, list]:
    head = ["run", "scene", "variant", "status", "threads", "steps", "step time, s", "code_version",
            "command line"]
    rows = [[r.file, r.scene, r.variant, r.status or r.error, r.threads, r.steps, r.seconds, r.code_version,
             r.command_line] for r in runs]
    return head, rows


def scenes_table(runs: list[Run]) -> tuple[list, list, dict]:
    """One row per scene and scene -> (run file, resolved scene JSON)."""
    head = ["scene", "scene file", "liquid particles", "boundary particles", "runs"]
    rows, resolved = [], {}
    for scene in scenes_of(runs):
        mine = [r for r in runs if r.scene == scene]
        if not mine:
            continue
        # The plain WCSPH run stands for the scene when there is one (the others may carry --set).
        first = next((r for r in mine if r.file == f"{scene}_wcsph.h5"), mine[0])
        rows.append([scene, first.scene_file, first.liquid, first.boundary, str(len(mine))])
        if first.scene_json:
            try:
                resolved[scene] = (first.file, json.dumps(json.loads(first.scene_json), indent=2))
            except ValueError:
                resolved[scene] = (first.file, first.scene_json)
    return head, rows, resolved


# --- Markdown tables -> HTML ------------------------------------------------------------------

def _cells(line: str) -> list[str]:
    s = line.strip()
    if s.startswith("|"):
        s = s[1:]
    if s.endswith("|"):
        s = s[:-1]
    return [c.strip() for c in s.split("|")]


def _inline(text: str) -> str:
    """Escapes text and turns `code` spans into <code>."""
    parts = re.split(r"`([^`]*)`", text)
    return "".join(html.escape(p) if i % 2 == 0 else f"<code>{html.escape(p)}</code>"
                   for i, p in enumerate(parts))


SEPARATOR = re.compile(r"\|?(\s*:?-{3,}:?\s*\|)*\s*:?-{3,}:?\s*\|?")


def markdown_to_html(md: str) -> str:
    """The Markdown the analysis steps write: pipe tables, and plain lines as paragraphs."""
    out, block = [], []

    def flush_table():
        if not block:
            return
        rows = [_cells(x) for x in block if not SEPARATOR.fullmatch(x.strip())]
        if rows:
            out.append("<table>\n<thead><tr>" + "".join(f"<th>{_inline(c)}</th>" for c in rows[0])
                       + "</tr></thead>\n<tbody>\n"
                       + "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in row) + "</tr>\n"
                                 for row in rows[1:])
                       + "</tbody>\n</table>")
        block.clear()

    for line in md.splitlines():
        if line.strip().startswith("|"):
            block.append(line)
            continue
        flush_table()
        if line.strip():
            out.append(f"<p>{_inline(line.strip())}</p>")
    flush_table()
    return "\n".join(out)


def html_table(head: list, rows: list) -> str:
    return markdown_to_html(md_table(head, rows))


def md_table(head: list, rows: list) -> str:
    def cell(v):
        return str(v).replace("|", "\\|").replace("\n", " ") or "-"

    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return "\n".join(lines + ["| " + " | ".join(cell(v) for v in row) + " |" for row in rows])


# --- the two renderings -----------------------------------------------------------------------

CSS = """body{font-family:sans-serif;max-width:1150px;margin:1em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:.5em 0 1em;font-size:13px}
th,td{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top;overflow-wrap:anywhere}
th{background:#eee}
pre{background:#f4f4f4;padding:.5em;white-space:pre-wrap;word-break:break-all;font-size:12px}
img{max-width:100%;border:1px solid #ddd}
figure{margin:.5em 0 1.5em}
.missing{color:#a00}
details{margin:.3em 0}"""


def _missing_text(name: str) -> str:
    return f"Not in the results folder: {name} (written by the command above)."


def _header(results: Path, runs: list[Run], secs: list[Section]) -> tuple[list, list]:
    """Title, code versions, the report's own command and the contents, as (HTML, Markdown) lines."""
    versions = code_versions(runs)
    version_text = ", ".join(versions) if versions else "not recorded (no readable run in the folder)"
    if len(versions) > 1:
        version_text += " (the runs were made by more than one code version: see the runs table)"
    analysis = analysis_version()
    made_by = f"{PY} -m paper_figures.report {results}"
    intro = ("What the main job (scripts/run_default.sh) wrote into this folder. Every command is run "
             "from the repository root; each section names the command that wrote its tables and "
             "figures, and the runs table at the end gives the wake-run command behind every run.")
    title = f"Wake harness report: {results.name}"
    h = [f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         f"<title>{html.escape(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>",
         f"<h1>{html.escape(title)}</h1>", f"<p>{html.escape(intro)}</p>",
         "<ul>"
         f"<li>Results folder: <code>{html.escape(str(results))}</code></li>"
         f"<li>Code version of the runs (HDF5 attribute <code>code_version</code>): {html.escape(version_text)}</li>"
         f"<li>Analysis code the report was made from: {html.escape(analysis)}</li>"
         f"<li>This report: <code>{html.escape(made_by)}</code></li></ul>"]
    m = [f"# {title}", "", intro, "",
         f"- Results folder: `{results}`",
         f"- Code version of the runs (HDF5 attribute `code_version`): {version_text}",
         f"- Analysis code the report was made from: {analysis}",
         f"- This report: `{made_by}`", ""]
    toc = [(s.anchor, s.title) for s in secs] + [("runs", "Runs and scenes")]
    h.append("<h2>Contents</h2><ol>" + "".join(f"<li><a href=\"#{a}\">{html.escape(t)}</a></li>" for a, t in toc)
             + "</ol>")
    m += ["## Contents", ""] + [f"{i + 1}. [{t}](#{a})" for i, (a, t) in enumerate(toc)] + [""]
    return h, m


def _section(results: Path, s: Section) -> tuple[list, list]:
    """One section: its text, its command, its tables and its figures (or what is missing)."""
    h = [f"<h2 id=\"{s.anchor}\">{html.escape(s.title)}</h2>", f"<p>{_inline(s.text)}</p>",
         f"<p>Written by:</p><pre>{html.escape(s.command)}</pre>"]
    m = [f"<a id=\"{s.anchor}\"></a>", "", f"## {s.title}", "", s.text, "", "Written by:", "", "```",
         s.command, "```", ""]
    for caption, name in s.tables:
        p = results / name
        h.append(f"<h3>{html.escape(caption)}</h3>")
        m += [f"### {caption}", ""]
        if p.is_file():
            text = p.read_text()
            h += [f"<p>From <code>{html.escape(name)}</code>:</p>", markdown_to_html(text)]
            m += [f"From `{name}`:", "", text.rstrip(), ""]
        else:
            h.append(f"<p class=\"missing\">{html.escape(_missing_text(name))}</p>")
            m += [_missing_text(name), ""]
    for caption, name in s.images:
        p = results / name
        if p.is_file():
            data = base64.b64encode(p.read_bytes()).decode("ascii")
            h.append(f"<figure><img src=\"data:image/png;base64,{data}\" alt=\"{html.escape(caption)}\">"
                     f"<figcaption>{html.escape(caption)} (<code>{html.escape(name)}</code>)</figcaption></figure>")
            m += [f"![{caption}]({name})", "", f"*{caption}* (`{name}`)", ""]
        else:
            h.append(f"<p class=\"missing\">{html.escape(caption)}: {html.escape(_missing_text(name))}</p>")
            m += [f"{caption}: {_missing_text(name)}", ""]
    return h, m


def _runs_section(runs: list[Run]) -> tuple[list, list]:
    """Every run with its code version and command line; every scene with its resolved values."""
    h = ["<h2 id=\"runs\">Runs and scenes</h2>"]
    m = ["<a id=\"runs\"></a>", "", "## Runs and scenes", ""]
    if not runs:
        return h + ["<p class=\"missing\">No HDF5 run in the results folder.</p>"], \
            m + ["No HDF5 run in the results folder.", ""]
    head, rows = runs_table(runs)
    s_head, s_rows, resolved = scenes_table(runs)
    total = sum(float(r.seconds) for r in runs if r.seconds)
    note = (f"Step time: the sum of a run's wall-clock step and output times (its step table's total_ms and "
            f"output_ms), without building the scene; {total:.0f} s over the {len(runs)} runs.")
    h += ["<h3>Runs</h3>", f"<p>{html.escape(note)}</p>", html_table(head, rows), "<h3>Scenes</h3>",
          html_table(s_head, s_rows)]
    m += ["### Runs", "", note, "", md_table(head, rows), "", "### Scenes", "", md_table(s_head, s_rows), ""]
    for scene, (file, text) in resolved.items():
        h.append(f"<details><summary>Resolved scene <code>{html.escape(scene)}</code> (every value used, "
                 f"defaults included; from <code>{html.escape(file)}</code>)</summary>"
                 f"<pre>{html.escape(text)}</pre></details>")
        m += [f"<details><summary>Resolved scene {scene} (every value used, defaults included; from {file})"
              "</summary>", "", "```json", text, "```", "", "</details>", ""]
    return h, m


def render(results: Path) -> tuple[str, str]:
    """(HTML, Markdown) of the report of `results`."""
    results = Path(results)
    runs = read_runs(results)
    secs = sections(results, runs)
    h, m = _header(results, runs, secs)
    for part in [_section(results, s) for s in secs] + [_runs_section(runs)]:
        h += part[0]
        m += part[1]
    h.append("</body>\n</html>\n")
    return "\n".join(h), "\n".join(m) + "\n"


def write(results: Path) -> tuple[Path, Path]:
    """Writes results/report.html and results/report.md; returns their paths."""
    results = Path(results).resolve()
    page, md = render(results)
    html_path, md_path = results / "report.html", results / "report.md"
    html_path.write_text(page, encoding="utf-8")
    md_path.write_text(md, encoding="utf-8")
    return html_path, md_path


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", type=Path, help="the main job's results folder")
    a = ap.parse_args(argv)
    if not a.results.is_dir():
        ap.error(f"{a.results} is not a folder")
    for p in write(a.results):
        print(f"report: {p}")


if __name__ == "__main__":
    main()
