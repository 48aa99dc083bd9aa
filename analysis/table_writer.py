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


def write_tables(headers, rows, prefix: Path, csv_table=None) -> str:
    """Writes prefix.md, prefix.csv and prefix.tex; returns the Markdown text. csv_table, if
    given, is the (headers, rows) the CSV holds instead (e.g. numbers where the others show text
    such as "0.30 +- 0.04")."""
    prefix = Path(prefix)
    prefix.parent.mkdir(parents=True, exist_ok=True)
    md = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    md += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in rows]
    prefix.with_suffix(".md").write_text("\n".join(md) + "\n")
    with open(prefix.with_suffix(".csv"), "w", newline="") as f:
        head, body = (headers, rows) if csv_table is None else csv_table
        csv.writer(f).writerows([list(head)] + [list(r) for r in body])
    tex = ["\\begin{tabular}{ll" + "r" * (len(headers) - 2) + "}", " & ".join(headers) + " \\\\", "\\hline"]
    tex += [" & ".join(fmt(v).replace("_", "\\_") for v in row) + " \\\\" for row in rows]
    prefix.with_suffix(".tex").write_text("\n".join(tex + ["\\end{tabular}"]) + "\n")
    return "\n".join(md)
