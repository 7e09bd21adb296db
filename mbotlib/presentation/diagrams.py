"""Block diagrams for the book's architecture figures (Figs 5.1, 5.3, 5.4) and the control
block diagrams of Chapter 4 (Figs 4.1, 4.2, 4.5, 4.6, 4.11), in matplotlib.

The drive model of Fig. 4.2 and the loops of Figs 4.6 and 4.11 are drawn from the model
objects the book computes with (:class:`mbotlib.drive.Drive`, python-control transfer
functions), so that a picture cannot disagree with the code.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import control as ct
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

from ..drive import Drive


@dataclass(frozen=True)
class Block:
    """A labelled box centred at ``(x, y)`` in diagram units."""

    x: float
    y: float
    label: str
    width: float = 2.2
    height: float = 0.9
    color: str = "#e8eef7"


#: A link between blocks: ``(from, to, label)``, or ``(from, to, label, via)`` routed through
#: the points ``via`` (diagram units), e.g. a feedback path below the forward path.
Link = tuple[str, str, str] | tuple[str, str, str, Sequence[tuple[float, float]]]
INK = "#33415c"


def _edge_point(block: Block, toward: tuple[float, float]) -> tuple[float, float]:
    """Where a line from the centre of ``block`` towards ``toward`` leaves its box (through the
    middle of the side that faces it)."""
    dx, dy = toward[0] - block.x, toward[1] - block.y
    if abs(dx) * block.height >= abs(dy) * block.width:
        return (block.x + (block.width / 2) * (1 if dx > 0 else -1), block.y)
    return (block.x, block.y + (block.height / 2) * (1 if dy > 0 else -1))


def draw_blocks(blocks: dict[str, Block], links: Sequence[Link],
                ax: Axes | None = None, title: str = "") -> Axes:
    """Draw ``blocks`` and arrows between their edges (see :data:`Link`); a block labelled
    ``"Σ"`` is drawn as a summing junction (a circle)."""
    if ax is None:
        _, ax = plt.subplots(figsize=(9, 5))
    for block in blocks.values():
        if block.label == "Σ":
            ax.add_patch(plt.Circle((block.x, block.y), block.width / 2, facecolor="white",
                                    edgecolor=INK, linewidth=1.0))
        else:
            ax.add_patch(FancyBboxPatch((block.x - block.width / 2, block.y - block.height / 2),
                                        block.width, block.height, boxstyle="round,pad=0.05",
                                        facecolor=block.color, edgecolor=INK, linewidth=1.0))
        ax.text(block.x, block.y, block.label, ha="center", va="center", fontsize=8)
    for link in links:
        start, end, label = link[:3]
        via = list(link[3]) if len(link) > 3 else []  # type: ignore[misc]
        a, b = blocks[start], blocks[end]
        p = _edge_point(a, via[0] if via else (b.x, b.y))
        q = _edge_point(b, via[-1] if via else (a.x, a.y))
        points = [p, *via, q]
        for u, v in zip(points[:-2], points[1:-1], strict=True):
            ax.plot([u[0], v[0]], [u[1], v[1]], color=INK, linewidth=1.0)
        ax.add_patch(FancyArrowPatch(points[-2], q, arrowstyle="-|>", mutation_scale=10,
                                     color=INK, linewidth=1.0, shrinkA=0, shrinkB=0))
        if label:
            # the label sits on the longest segment
            u, v = max(zip(points[:-1], points[1:], strict=True),
                       key=lambda s: np.hypot(s[1][0] - s[0][0], s[1][1] - s[0][1]))
            ax.text((u[0] + v[0]) / 2, (u[1] + v[1]) / 2 + 0.06, label, fontsize=7,
                    ha="center", va="bottom", color="#7f1d1d",
                    bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.5})
    corners = [(b.x + sx * b.width / 2, b.y + sy * b.height / 2)
               for b in blocks.values() for sx in (-1, 1) for sy in (-1, 1)]
    corners += [point for link in links if len(link) > 3 for point in link[3]]  # type: ignore[misc]
    xs, ys = zip(*corners, strict=True)
    ax.set_xlim(min(xs) - 0.6, max(xs) + 0.6)
    ax.set_ylim(min(ys) - 0.4, max(ys) + 0.4)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        ax.set_title(title)
    return ax


# --- Chapter 4: the control block diagrams ---------------------------------------------------

def _sum(x: float, y: float) -> Block:
    return Block(x, y, "Σ", width=0.5, height=0.5)


def _number(value: float, digits: int) -> str:
    """``7.266e5`` rather than ``7.266e+05``."""
    text = f"{value:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}e{int(exponent)}"
    return text


def _poly(coefficients: np.ndarray, variable: str, digits: int) -> str:
    coefficients = np.trim_zeros(np.atleast_1d(np.squeeze(coefficients)), "f")
    order = coefficients.size - 1
    terms = []
    for k, c in enumerate(coefficients):
        power = order - k
        if c == 0:
            continue
        value = _number(abs(c), digits)
        if power and value == "1":
            value = ""
        elif power:
            value += " "
        term = value + ("" if power == 0 else variable if power == 1 else f"{variable}²")
        terms.append(("- " if c < 0 else "+ ") + term)
    text = " ".join(terms) or "0"
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def tf_text(sys: ct.TransferFunction, digits: int = 4, factored: bool = False) -> str:
    """A SISO transfer function of order at most 2 as one line of text, in powers of ``s``
    (or ``z``) with coefficients to ``digits`` significant figures; ``factored`` writes it
    as gain, zeros and poles, ``K (s - z) / (s - p)``."""
    variable = "z" if sys.isdtime(strict=True) else "s"
    num, den = np.atleast_1d(np.squeeze(sys.num[0][0])), np.atleast_1d(np.squeeze(sys.den[0][0]))
    if factored:
        zeros, poles = np.roots(num), np.roots(den)
        gain = num[0] / den[0]

        def factors(roots: np.ndarray) -> str:
            return " ".join(f"({variable} {'+' if r.real < 0 else '-'} "
                            f"{_number(abs(r.real), digits)})"
                            for r in sorted(roots, key=lambda r: r.real))

        text = _number(gain, digits) + (" " + factors(zeros) if zeros.size else "")
        return text + (f" / {factors(poles)}" if poles.size else "")
    num_text = _poly(num / den[0], variable, digits)
    den_text = _poly(den / den[0], variable, digits)
    if den_text == "1":
        return num_text
    return (f"({num_text})" if " " in num_text else num_text) + f" / ({den_text})"


def control_outline(ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.1: trajectory generator, controller, PWM power amplifier, DC motor, sensor."""
    blocks = {
        "traj": Block(0, 2, "trajectory generator\n(§2.9)"),
        "ctrl": Block(3.2, 2, "joint controller"),
        "amp": Block(6.4, 2, "power amplifier\nPWM, gain k_a"),
        "motor": Block(9.6, 2, "geared DC motor\n(the plant)"),
        "sensor": Block(6.4, 0.3, "position sensor"),
    }
    links: list[Link] = [("traj", "ctrl", "θ, θ̇, θ̈"), ("ctrl", "amp", "v_in"),
                         ("amp", "motor", "v_a"), ("motor", "sensor", "θ", [(9.6, 0.3)]),
                         ("sensor", "ctrl", "θ measured", [(3.2, 0.3)])]
    return draw_blocks(blocks, links, ax, title)


def drive_model(drive: Drive, amplifier_gain: float = 1.0, ax: Axes | None = None,
                title: str = "") -> Axes:
    """Fig. 4.2: the drive of Eq. (64)–(86) with an integrator for the angle, every gain taken
    from ``drive`` (the parameters the book computes with)."""
    p = drive.params
    blocks = {
        "amp": Block(0, 2, f"k_a = {amplifier_gain:g}", width=1.3),
        "sum_v": _sum(1.5, 2),
        "elec": Block(4.5, 2, f"1 / (L_a s + R_a)\nL_a = {p.L_a * 1e6:.3g} µH\n"
                              f"R_a = {p.R_a:.3g} Ω", width=2.9, height=1.2),
        "torque": Block(7.7, 2, f"k_m\n{_number(p.k_m, 4)} V·s", width=1.7, height=1.2),
        "mech": Block(11.1, 2, f"1 / (J_t s + B_t)\nJ_t = {_number(drive.J_t, 4)} kg·m²\n"
                              f"B_t = {_number(drive.B_t, 3)} N·m·s", width=3.3, height=1.2),
        "gear": Block(14.6, 2, f"1 / K_r\nK_r = {p.K_r:g}", width=1.7, height=1.2),
        "int": Block(16.75, 2, "1 / s", width=1.0),
        "emf": Block(7.7, 0.2, f"k_m (back-EMF)\n{_number(p.k_m, 4)} V·s", width=2.6, height=0.9),
    }
    links: list[Link] = [("amp", "sum_v", ""), ("sum_v", "elec", "v_a − v_b"),
             ("elec", "torque", "I_a"), ("torque", "mech", "τ_m"), ("mech", "gear", "ω_m"),
             ("gear", "int", "ω"),
             ("mech", "emf", "", [(13.25, 2.0), (13.25, 0.2)]),
             ("emf", "sum_v", "−v_b", [(1.5, 0.2)])]
    ax = draw_blocks(blocks, links, ax, title)
    _terminal(ax, (-1.5, 2), (-0.65, 2), "v_in", "left")
    _terminal(ax, (17.25, 2), (18.1, 2), "θ", "right")
    return ax


def _terminal(ax: Axes, start: tuple[float, float], end: tuple[float, float], label: str,
              side: str) -> None:
    """An input or output arrow of a diagram, labelled at its free end."""
    ax.annotate("", xy=end, xytext=start,
                arrowprops={"arrowstyle": "-|>", "color": INK, "linewidth": 1.0})
    x, y = (start if side == "left" else end)
    ax.text(x, y + 0.12, label, fontsize=8, ha="left" if side == "left" else "right",
            va="bottom")
    left, right = ax.get_xlim()
    ax.set_xlim(min(left, start[0] - 0.2), max(right, end[0] + 0.2))


def dynamic_compensation(ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.5: the cascade with a computed-torque feed-forward from the trajectory through
    the recursive Newton–Euler inverse dynamics (Eq. (36)); not implemented in the thesis."""
    blocks = {
        "traj": Block(0, 2.2, "trajectory\ngenerator"),
        "sum_p": _sum(2.1, 2.2),
        "pos": Block(3.9, 2.2, "position\ncontroller C_2", width=2.0),
        "sum_w": _sum(5.9, 2.2),
        "vel": Block(7.6, 2.2, "velocity\ncontroller C_1", width=2.0),
        "sum_t": _sum(9.4, 2.2),
        "plant": Block(11.2, 2.2, "drive and link\n(Eq. (36), (84))", width=2.2),
        "rne": Block(7.6, 4.0, "inverse dynamics\n(recursive Newton–Euler)", width=3.2),
    }
    links: list[Link] = [("traj", "sum_p", "θ_d"), ("sum_p", "pos", ""), ("pos", "sum_w", "ω_cmd"),
             ("sum_w", "vel", ""), ("vel", "sum_t", ""), ("sum_t", "plant", ""),
             ("traj", "rne", "θ_d, θ̇_d, θ̈_d", [(0, 4.0)]),
             ("rne", "sum_t", "τ_ff", [(9.4, 4.0)]),
             ("plant", "sum_w", "−ω", [(12.7, 2.2), (12.7, 0.9), (5.9, 0.9)]),
             ("plant", "sum_p", "−θ", [(13.1, 2.2), (13.1, 0.3), (2.1, 0.3)])]
    return draw_blocks(blocks, links, ax, title)


def velocity_loop(controller: ct.TransferFunction, plant: ct.TransferFunction,
                  ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.6: the velocity loop, ``controller`` (C_1, Eq. (96)) around ``plant`` (G_ω)."""
    blocks = {
        "sum": _sum(1.2, 2),
        "ctrl": Block(4.0, 2, "C_1(s) =\n" + tf_text(controller, factored=True), width=3.4),
        "plant": Block(8.4, 2, "G_ω(s) =\n" + tf_text(plant), width=4.2),
    }
    links: list[Link] = [("sum", "ctrl", ""), ("ctrl", "plant", "v_a"),
             ("plant", "sum", "−ω", [(11.0, 2.0), (11.0, 0.7), (1.2, 0.7)])]
    ax = draw_blocks(blocks, links, ax, title)
    _terminal(ax, (-0.4, 2), (0.95, 2), "ω_ref", "left")
    _terminal(ax, (10.5, 2), (11.9, 2), "ω", "right")
    return ax


def position_loop(controller: ct.TransferFunction, inner: ct.TransferFunction,
                  ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.11: the position loop, ``controller`` (C_2, Eq. (98)) around the closed velocity
    loop ``inner`` and an integrator (together G_θ, Eq. (97))."""
    blocks = {
        "sum": _sum(1.2, 2),
        "ctrl": Block(3.2, 2, "C_2(s) =\n" + tf_text(controller, digits=5), width=2.0),
        "inner": Block(6.9, 2, "closed velocity loop (Fig. 4.6)\n" + tf_text(inner),
                       width=4.6, height=1.1),
        "int": Block(10.3, 2, "1 / s", width=1.0),
    }
    links: list[Link] = [("sum", "ctrl", ""), ("ctrl", "inner", "ω_cmd"), ("inner", "int", "ω"),
             ("int", "sum", "−θ", [(11.4, 2.0), (11.4, 0.6), (1.2, 0.6)])]
    ax = draw_blocks(blocks, links, ax, title)
    _terminal(ax, (-0.4, 2), (0.95, 2), "θ_ref", "left")
    _terminal(ax, (10.8, 2), (12.1, 2), "θ", "right")
    return ax
