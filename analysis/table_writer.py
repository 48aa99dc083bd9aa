"""One table written three ways (Markdown, CSV, LaTeX) for the timing tables and Table 1."""
from __future__ import annotations

import csv
import math
from pathlib import Path


def fmt(v, digits: int = 2) -> str:
    """Floats with `digits` decimals, NaN as "-" (a stage the method does not have)."""
    if isinstance(v, float):
        return "-" if math.isnan(v) else f"{v:.{digits}f}"
    return str(v)


def write_tables(headers, rows, prefix: Path) -> str:
    """Writes prefix.md, prefix.csv and prefix.tex; returns the Markdown text."""
    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    md = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    md += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in rows]
    prefix.with_suffix(".md").write_text("\n".join(md) + "\n")
    with open(prefix.with_suffix(".csv"), "w", newline="") as f:
        csv.writer(f).writerows([list(headers)] + [list(r) for r in rows])
    tex = ["\\begin{tabular}{ll" + "r" * (len(headers) - 2) + "}", " & ".join(headers) + " \\\\", "\\hline"]
    tex += [" & ".join(fmt(v).replace("_", "\\_") for v in row) + " \\\\" for row in rows]
    prefix.with_suffix(".tex").write_text("\n".join(tex + ["\\end{tabular}"]) + "\n")
    return "\n".join(md)
