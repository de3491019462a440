"""Titles, legends and in-point marks shared by the run's pictures.

:func:`framed` puts a title banner above a picture and a legend strip below it (the picture
itself is unchanged, only moved down by the banner's height); :func:`mark_in_points` draws the
user's in-points; :func:`short_reason` cuts a selector's reason to a few words for a title.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

import numpy as np

IN_POINT_COLOR = (255, 255, 0)  # the user's clicks (RGB)
CONTACT_COLOR = (0, 255, 255)  # where the finger pads meet the part, and the parts they close on
BANNER_COLOR = (24, 24, 24)
TEXT_COLOR = (255, 255, 255)
FONT = 0  # cv2.FONT_HERSHEY_SIMPLEX


@dataclass
class Picture:
    """A finished picture: the RGB image, the banner height above the drawn frame (``top``) and
    the frame's enlargement factor ``k``: pixel (u, v) of the frame is at
    (u*k + (k-1)/2, top + v*k + (k-1)/2) in ``image``."""

    image: np.ndarray
    top: int = 0
    k: int = 1
    title: tuple[str, ...] = ()  # the banner's lines, as given (before wrapping)

    def at(self, uv: Sequence[float]) -> tuple[int, int]:
        """(x, y) in ``image`` of the frame's pixel (u, v)."""
        x = float(uv[0]) * self.k + (self.k - 1) / 2.0
        y = float(uv[1]) * self.k + (self.k - 1) / 2.0 + self.top
        return int(round(x)), int(round(y))


def short_reason(reason: str, limit: int = 90) -> str:
    """A selector's reason in a few words: without its "2D: "/"3D: " prefix and parentheses, up
    to the first "; " (or a ": " after at least four words), at most ``limit`` characters."""
    text = re.sub(r"^\s*[23]D:\s*", "", reason or "")
    while True:
        stripped = re.sub(r"\s*\([^()]*\)", "", text)
        if stripped == text:
            break
        text = stripped
    text = text.split("; ")[0]
    head, sep, _ = text.partition(": ")
    if sep and len(head.split()) >= 4:
        text = head
    text = " ".join(text.split())
    if len(text) > limit:
        text = text[:limit - 3].rsplit(" ", 1)[0] + "..."
    return text


def _text_size(text: str, scale: float, th: int) -> tuple[int, int, int]:
    import cv2

    (w, h), base = cv2.getTextSize(text, FONT, scale, th)
    return w, h, base


def wrap(text: str, width_px: int, scale: float, th: int) -> list[str]:
    """The text in lines no wider than ``width_px`` (a single long word keeps its own line)."""
    lines: list[str] = []
    line = ""
    for word in text.split():
        cand = f"{line} {word}".strip()
        if line and _text_size(cand, scale, th)[0] > width_px:
            lines.append(line)
            line = word
        else:
            line = cand
    if line:
        lines.append(line)
    return lines


def _font(width: int) -> tuple[float, int]:
    scale = float(np.clip(width / 1100.0, 0.42, 0.9))
    return scale, max(1, int(round(scale * 1.6)))


def _banner(lines: Sequence[str], width: int) -> np.ndarray:
    import cv2

    scale, th = _font(width)
    pad = max(4, int(8 * scale))
    wrapped = [(w, i == 0) for i, text in enumerate(lines) if text for w in wrap(text, width - 2 * pad, scale, th)]
    _, h, base = _text_size("Ag", scale, th)
    step = h + base + pad // 2
    img = np.full((pad * 2 + step * max(1, len(wrapped)), width, 3), BANNER_COLOR, np.uint8)
    for j, (text, bold) in enumerate(wrapped):
        y = pad + h + j * step
        cv2.putText(img, text, (pad, y), FONT, scale, TEXT_COLOR, th + (1 if bold else 0), cv2.LINE_AA)
    return img


# a legend item: (kind, colour, text), kind one of "swatch", "dot", "line", "arrow", "dash"
LegendItem = tuple[str, tuple[int, int, int], str]


def _legend(items: Sequence[LegendItem], width: int) -> np.ndarray:
    import cv2

    scale, th = _font(width)
    scale *= 0.9
    pad = max(4, int(8 * scale))
    _, h, base = _text_size("Ag", scale, th)
    step = h + base + pad
    icon = h + 6
    placed: list[tuple[int, int, LegendItem]] = []
    x, row = pad, 0
    for item in items:
        need = icon + 6 + _text_size(item[2], scale, th)[0] + 2 * pad
        if x > pad and x + need > width:
            x, row = pad, row + 1
        placed.append((x, row, item))
        x += need
    img = np.full((pad + step * (row + 1), width, 3), BANNER_COLOR, np.uint8)
    for x, r, (kind, color, text) in placed:
        y0 = pad // 2 + r * step + (step - icon) // 2
        cy, cx = y0 + icon // 2, x + icon // 2
        if kind == "swatch":
            cv2.rectangle(img, (x, y0), (x + icon, y0 + icon), color, -1)
        elif kind == "dot":
            cv2.circle(img, (cx, cy), icon // 2, (0, 0, 0), -1, cv2.LINE_AA)
            cv2.circle(img, (cx, cy), max(2, icon // 2 - 2), color, -1, cv2.LINE_AA)
        elif kind == "arrow":
            cv2.arrowedLine(img, (x, cy), (x + icon, cy), color, th + 1, cv2.LINE_AA, tipLength=0.45)
        elif kind == "dash":
            for a in range(x, x + icon, 6):
                cv2.line(img, (a, cy), (min(a + 3, x + icon), cy), color, th + 1, cv2.LINE_AA)
        else:  # line with finger ticks
            cv2.line(img, (x, cy), (x + icon, cy), color, th + 1, cv2.LINE_AA)
            for e in (x, x + icon):
                cv2.line(img, (e, y0 + 2), (e, y0 + icon - 2), color, th + 1, cv2.LINE_AA)
        cv2.putText(img, text, (x + icon + 6, y0 + icon // 2 + h // 2), FONT, scale, TEXT_COLOR, th, cv2.LINE_AA)
    return img


def framed(img: np.ndarray, title_lines: Sequence[str], legend: Sequence[LegendItem] = (), k: int = 1) -> Picture:
    """The picture with a title banner above (first line bold) and the legend below."""
    width = img.shape[1]
    top = _banner(title_lines, width)
    parts = [top, np.ascontiguousarray(img, dtype=np.uint8)]
    if legend:
        parts.append(_legend(legend, width))
    return Picture(image=np.vstack(parts), top=top.shape[0], k=k, title=tuple(t for t in title_lines if t))


def in_point_radius(img: np.ndarray) -> int:
    return max(3, int(round(min(img.shape[:2]) / 120.0)))


def mark_in_points(img: np.ndarray, in_points: Sequence[Sequence[float]], k: int = 1) -> None:
    """Each in-point as a filled dot of :data:`IN_POINT_COLOR` in a black ring (in place; the
    points are the frame's pixels, drawn on a k-times canvas)."""
    import cv2

    r = in_point_radius(img)
    for u, v in in_points:
        c = (int(round(float(u) * k + (k - 1) / 2.0)), int(round(float(v) * k + (k - 1) / 2.0)))
        cv2.circle(img, c, r + max(1, r // 3), (0, 0, 0), -1, cv2.LINE_AA)
        cv2.circle(img, c, r, IN_POINT_COLOR, -1)


def object_task(observation) -> str:  # noqa: ANN001 - an Observation
    """The title's first line: "<object> / <task>"."""
    return f"{observation.object_name or 'object'} / {observation.task or 'task'}"


def decomposition_words(selected) -> str:  # noqa: ANN001 - a SelectedDecomposition or None
    """The chosen decomposition and why, in a few words (for a title)."""
    if selected is None:
        return ""
    gamma = "" if selected.gamma is None else f", gamma {selected.gamma:g}"
    return (f"chosen: {selected.source.upper()} decomposition ({selected.n_parts} parts{gamma}): "
            f"{short_reason(selected.reason)}")
