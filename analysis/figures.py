"""Shared figure output for the analysis and paper_figures scripts."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save_figure(fig, png, tight: bool = True) -> None:
    """Writes a matplotlib figure as PNG (creating the folder) and releases it; tight: fit the
    layout to the labels first (a second or so on a figure of many panels; False keeps the
    figure's own subplots_adjust)."""
    png = Path(png)
    if tight:
        fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=120)
    plt.close(fig)
