"""Progress bars for long calls (conversion, refit, polar subdivision).

`progress=True` on a long call draws a tqdm bar on stderr; a callable is
called as before. The bar shows the library's own fractions, one bar per
conversion stage (field, embed, front, dual, validate, report), each going
from 0 to 1; a stage that repeats (embed, front and dual run once per part
and refit round) starts its bar again.
"""

from __future__ import annotations

from typing import Callable, List, Optional, Tuple

__all__ = ["StageProgress", "stage_progress"]


def _tqdm():
    try:
        from tqdm.auto import tqdm
    except ImportError:  # pragma: no cover - tqdm is a declared dependency
        raise ImportError("progress=True needs tqdm: pip install tqdm") from None
    return tqdm


class StageProgress:
    """What a long call reports to: `callback(stage, fraction)` draws a bar
    per stage when `draw` is set, forwards to a user callable when one was
    given (its true result cancels), and records every (stage, fraction) in
    `record`. Use it as a context manager so the last bar is closed."""

    def __init__(self, user: Optional[Callable[[str, float], Optional[bool]]] = None,
                 draw: bool = False) -> None:
        self._user = user
        self._draw = draw
        self._bar = None
        self._stage: Optional[str] = None
        self.record: List[Tuple[str, float]] = []

    @property
    def callback(self) -> Optional[Callable[[str, float], Optional[bool]]]:
        """The callable to pass to the C call, or None when nothing listens."""
        if self._user is None and not self._draw:
            return None
        return self

    def __call__(self, stage: str, fraction: float) -> bool:
        self.record.append((stage, float(fraction)))
        if self._draw:
            if stage != self._stage:
                self._close_bar()
                self._stage = stage
                self._bar = _tqdm()(total=1000, desc=stage, unit="‰", leave=False,
                                    bar_format="{desc:>9}: {percentage:3.0f}%|{bar}| {elapsed}")
            target = int(round(1000 * min(max(fraction, 0.0), 1.0)))
            if target > self._bar.n:
                self._bar.update(target - self._bar.n)
        if self._user is not None:
            return bool(self._user(stage, fraction))
        return False

    def _close_bar(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None

    def __enter__(self) -> "StageProgress":
        return self

    def __exit__(self, *exc_info) -> None:
        self._close_bar()


def stage_progress(progress) -> StageProgress:
    """A StageProgress for a long call's `progress` argument: None/False
    (nothing), True (a tqdm bar) or a callable progress(stage, fraction)."""
    if progress is None or progress is False:
        return StageProgress()
    if progress is True:
        return StageProgress(draw=True)
    if not callable(progress):
        raise TypeError(f"progress must be None or callable (or True for a bar), not {type(progress).__name__}")
    return StageProgress(user=progress)
