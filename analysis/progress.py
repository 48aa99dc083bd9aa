"""Progress of the long analysis steps on stderr, the way the runner shows its own
(experiments/runner/progress_line.cpp): on a terminal one line rewritten in place at most every
0.2 s; elsewhere (a log file) nothing but a line per finished item, so logs stay short."""
from __future__ import annotations

import sys
import time


class ProgressLine:
    def __init__(self, label: str, stream=None, interval: float = 0.2):
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.live = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.interval = interval
        self.start = self.last = time.monotonic()
        self.width = 0

    def update(self, text: str) -> None:
        """Shows `text` (on a terminal only, and not more often than every `interval` s)."""
        now = time.monotonic()
        if not self.live or now - self.last < self.interval:
            return
        self.last = now
        line = f"\r{self.label}: {text}  {now - self.start:.0f} s"
        self.stream.write(line + " " * max(0, self.width - len(line)))
        self.width = len(line)
        self.stream.flush()

    def done(self, text: str) -> None:
        """A line that stays: `text` with the time since the start."""
        line = f"{self.label}: {text} ({time.monotonic() - self.start:.1f} s)"
        prefix = "\r" if self.live else ""
        self.stream.write(prefix + line + " " * max(0, self.width - len(line)) + "\n")
        self.width = 0
        self.stream.flush()
