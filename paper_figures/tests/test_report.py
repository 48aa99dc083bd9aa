"""The main job's report (paper_figures/report.py) from a small synthetic results folder: what it
shows, that every image is embedded and decodes, and that headless Chromium renders the page."""
from __future__ import annotations

import base64
import io
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from analysis.table_writer import write_tables  # noqa: E402
from paper_figures import report, table1  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
VERSION = "abc1234-test"
PRESENT_PNGS = ("fig4_static_cylinder.png", "fig7_quick.png", "wake_summary_cylinder_static_quick_near_wake.png")


def _png(path: Path, seed: int):
    """A small coloured figure, as the analysis steps save them."""
    rng = np.random.default_rng(seed)
    fig, ax = plt.subplots(figsize=(3, 2), dpi=60)
    ax.imshow(rng.random((12, 18)), cmap="viridis")
    ax.set_title(path.stem)
    fig.savefig(path)
    plt.close(fig)


@pytest.fixture
def results(tmp_path, make_scene_results):
    """Two scenes of the main job (wcsph and filament each), with code_version and command line
    set as wake-run sets them; Table 1 by its own script, a ranking and a near-wake table with
    intervals; three of the figures (Figures 5 and 6, the mean-flow table and others left out)."""
    folder = tmp_path / "results"
    folder.mkdir()
    for scene in ("cylinder_static_quick", "bunny_quick"):
        make_scene_results(folder, scene, ["wcsph", "filament"], frames=2)
        for v in ("wcsph", "filament"):
            with h5py.File(folder / f"{scene}_{v}.h5", "a") as f:
                f.attrs["code_version"] = VERSION
                f.attrs["scene_file"] = f"experiments/scenes/{scene}.json"
                f.attrs["command_line"] = f"wake-run experiments/scenes/{scene}.json --variant {v} --time 2"
    table1.write(table1.build_rows(folder, "bunny_quick", warmup=5), folder / "table1")
    prefix = folder / "wake_summary_cylinder_static_quick"
    write_tables(("variant", "near-wake score", "rank near wake"), [("wcsph", 0.08, 2), ("filament", 0.54, 1)],
                 prefix.with_name(prefix.name + "_ranking"))
    write_tables(("variant", "v'rms/U x/D=1"), [("wcsph", "0.048 +- 0.006"), ("filament", "0.197 +- 0.031")],
                 prefix.with_name(prefix.name + "_near_wake"))
    for i, name in enumerate(PRESENT_PNGS):
        _png(folder / name, i)
    return folder


def _images(page: str) -> list[str]:
    return re.findall(r"<img\b[^>]*\bsrc=\"([^\"]*)\"", page)


def test_report_holds_tables_commands_code_version_and_names_what_is_missing(results):
    html_path, md_path = report.write(results)
    assert html_path == results / "report.html" and md_path == results / "report.md"
    page, md = html_path.read_text(), md_path.read_text()
    for text in (page, md):
        assert VERSION in text  # the runs' code_version
        assert "wake-run experiments/scenes/bunny_quick.json --variant filament --time 2" in text
        assert f"-m paper_figures.table1 {results} --scene bunny_quick --out {results}/table1" in text
        assert f"-m analysis.wake_summary {results} --scene cylinder_static_quick" in text
        assert "0.197 +- 0.031" in text  # a near-wake interval, as its table holds it
        assert "Not in the results folder: fig5_bunny.png" in text
        assert "Not in the results folder: wake_summary_cylinder_static_quick_near_wake_mean_flow.md" in text
        assert "experiments/scenes/cylinder_static_quick.json" in text  # the scene
    assert "<td>here (filament)</td>" in page  # Table 1's rows became an HTML table
    assert "| WCSPH | here (wcsph) |" in md
    # 40 steps of 2 ms (wcsph's two stage columns of 1 ms each): 0.08 s of step time.
    assert "| bunny_quick_wcsph.h5 | bunny_quick | wcsph | completed | 2 | 40 | 0.1 |" in md


def test_every_image_of_the_page_is_embedded_and_decodes(results):
    page = report.write(results)[0].read_text()
    srcs = _images(page)
    assert len(srcs) == len(PRESENT_PNGS)
    shapes = sorted(mpimg.imread(results / n).shape for n in PRESENT_PNGS)
    decoded = []
    for src in srcs:
        assert src.startswith("data:image/png;base64,")
        decoded.append(mpimg.imread(io.BytesIO(base64.b64decode(src.split(",", 1)[1])), format="png").shape)
    assert sorted(decoded) == shapes
    # Self-contained: nothing fetched from elsewhere, links only within the page.
    assert not re.search(r"\bsrc=\"(?!data:)", page)
    assert all(h.startswith("#") for h in re.findall(r"\bhref=\"([^\"]*)\"", page))


def test_markdown_links_each_image_beside_it(results):
    md = report.write(results)[1].read_text()
    links = re.findall(r"!\[[^\]]*\]\(([^)]*)\)", md)
    assert sorted(links) == sorted(PRESENT_PNGS)
    assert all((results / link).is_file() and not Path(link).is_absolute() for link in links)


def test_an_unreadable_run_is_listed_with_its_error(results):
    (results / "broken_wcsph.h5").write_bytes(b"not an HDF5 file")
    page, md = report.render(results)
    assert "broken_wcsph.h5" in page and "broken_wcsph.h5" in md


def test_the_main_job_runs_every_command_the_report_names():
    script = (ROOT / "scripts" / "run_default.sh").read_text()
    assert "-m paper_figures.report" in script
    for s in report.sections(Path("R"), []):
        module = re.search(r"-m (\S+)", s.command).group(1)
        assert f"-m {module} " in script, s.command


def _chromium(*args, timeout=180):
    exe = shutil.which("chromium")
    if exe is None:
        pytest.skip("chromium is not installed (scripts/setup.sh installs it)")
    with tempfile.TemporaryDirectory() as profile:
        return subprocess.run([exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                               "--disable-background-networking", "--disable-component-update", "--disable-sync",
                               f"--user-data-dir={profile}", *args], capture_output=True, text=True,
                              timeout=timeout)


def test_the_page_renders_in_headless_chromium(results, tmp_path):
    page = report.write(results)[0]
    # A copy of the page that, once loaded, writes how many of its images the browser decoded.
    probe = tmp_path / "probe.html"
    probe.write_text(page.read_text().replace("</body>", (
        "<script>window.addEventListener('load', function () {"
        "var all = document.images, ok = 0;"
        "for (var i = 0; i < all.length; i++) if (all[i].complete && all[i].naturalWidth > 0) ok++;"
        "document.body.setAttribute('data-images', ok + '/' + all.length);});</script></body>")))
    dom = _chromium("--virtual-time-budget=10000", "--dump-dom", probe.as_uri())
    n = len(PRESENT_PNGS)
    assert f'data-images="{n}/{n}"' in dom.stdout, dom.stderr[-2000:]

    shot = tmp_path / "page.png"
    run = _chromium(f"--screenshot={shot}", "--window-size=1200,3000", page.as_uri())
    assert shot.is_file(), run.stderr[-2000:]
    img = mpimg.imread(shot)
    assert img.shape[:2] == (3000, 1200)
    rgb = np.round(img[:, :, :3] * 255).astype(np.uint8).reshape(-1, 3)
    assert len(np.unique(rgb, axis=0)) > 50  # text, table rules and the figures' colours
    assert (rgb.min(axis=1) < 200).mean() > 0.01  # not a white page
