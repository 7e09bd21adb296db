"""Block diagrams for the book's architecture figures (Figs 5.1, 5.3, 5.4), in matplotlib."""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch


@dataclass(frozen=True)
class Block:
    """A labelled box centred at ``(x, y)`` in diagram units."""

    x: float
    y: float
    label: str
    width: float = 2.2
    height: float = 0.9
    color: str = "#e8eef7"


def draw_blocks(blocks: dict[str, Block], links: list[tuple[str, str, str]],
                ax: Axes | None = None, title: str = "") -> Axes:
    """Draw ``blocks`` and arrows ``(from, to, label)`` between their edges."""
    if ax is None:
        _, ax = plt.subplots(figsize=(9, 5))
    for block in blocks.values():
        ax.add_patch(FancyBboxPatch((block.x - block.width / 2, block.y - block.height / 2),
                                    block.width, block.height, boxstyle="round,pad=0.05",
                                    facecolor=block.color, edgecolor="#33415c", linewidth=1.0))
        ax.text(block.x, block.y, block.label, ha="center", va="center", fontsize=8)
    for start, end, label in links:
        a, b = blocks[start], blocks[end]
        dx, dy = b.x - a.x, b.y - a.y
        # leave and enter through the box edges facing each other
        if abs(dx) * a.height >= abs(dy) * a.width:
            p = (a.x + (a.width / 2) * (1 if dx > 0 else -1), a.y)
            q = (b.x - (b.width / 2) * (1 if dx > 0 else -1), b.y)
        else:
            p = (a.x, a.y + (a.height / 2) * (1 if dy > 0 else -1))
            q = (b.x, b.y - (b.height / 2) * (1 if dy > 0 else -1))
        ax.add_patch(FancyArrowPatch(p, q, arrowstyle="-|>", mutation_scale=10,
                                     color="#33415c", linewidth=1.0))
        if label:
            ax.text((p[0] + q[0]) / 2, (p[1] + q[1]) / 2, label, fontsize=7, ha="center",
                    va="bottom", color="#7f1d1d",
                    bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.5})
    xs = [b.x for b in blocks.values()]
    ys = [b.y for b in blocks.values()]
    ax.set_xlim(min(xs) - 1.6, max(xs) + 1.6)
    ax.set_ylim(min(ys) - 1.0, max(ys) + 1.0)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        ax.set_title(title)
    return ax
