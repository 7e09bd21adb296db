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
from .plotting import COLUMN_WIDTH, MIN_FONT_PT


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
#: An input or output arrow of a diagram, ``(start, end, label, "input" | "output")``, labelled
#: at its free end: the start of an input, the end of an output.
Terminal = tuple[tuple[float, float], tuple[float, float], str, str]
INK = "#33415c"
#: Inches per diagram unit of a diagram drawn in its own figure: at FONT_PT a 2.2-unit box holds
#: a line of about 20 characters, and a diagram 11.8 units wide fills the book's column.
SCALE = 0.55
FONT_PT = MIN_FONT_PT
MARGIN = 0.3


def _edge_point(block: Block, toward: tuple[float, float]) -> tuple[float, float]:
    """Where a line from the centre of ``block`` towards ``toward`` leaves its box (through the
    middle of the side that faces it)."""
    dx, dy = toward[0] - block.x, toward[1] - block.y
    if abs(dx) * block.height >= abs(dy) * block.width:
        return (block.x + (block.width / 2) * (1 if dx > 0 else -1), block.y)
    return (block.x, block.y + (block.height / 2) * (1 if dy > 0 else -1))


def _extent(blocks: dict[str, Block], links: Sequence[Link],
            terminals: Sequence[Terminal]) -> tuple[float, float, float, float]:
    corners = [(b.x + sx * b.width / 2, b.y + sy * b.height / 2)
               for b in blocks.values() for sx in (-1, 1) for sy in (-1, 1)]
    corners += [point for link in links if len(link) > 3 for point in link[3]]  # type: ignore[misc]
    corners += [point for terminal in terminals for point in terminal[:2]]
    xs, ys = zip(*corners, strict=True)
    return min(xs) - MARGIN, max(xs) + MARGIN, min(ys) - MARGIN, max(ys) + MARGIN + 0.2


def draw_blocks(blocks: dict[str, Block], links: Sequence[Link], ax: Axes | None = None,
                title: str = "", terminals: Sequence[Terminal] = ()) -> Axes:
    """Draw ``blocks``, arrows between their edges (see :data:`Link`) and the diagram's
    ``terminals``; a block labelled ``"Σ"`` is drawn as a summing junction (a circle).

    Without ``ax``, the diagram gets a figure of its own at ``SCALE`` inches per unit, which
    must fit the book's column (a ``ValueError`` says by how much it does not)."""
    x0, x1, y0, y1 = _extent(blocks, links, terminals)
    if ax is None:
        width = (x1 - x0) * SCALE
        if width > COLUMN_WIDTH:
            raise ValueError(f"the diagram is {x1 - x0:.2f} units wide: {width:.2f} in, more "
                             f"than the column's {COLUMN_WIDTH} in; lay it out in rows")
        _, ax = plt.subplots(figsize=(width, (y1 - y0) * SCALE))
    for block in blocks.values():
        if block.label == "Σ":
            ax.add_patch(plt.Circle((block.x, block.y), block.width / 2, facecolor="white",
                                    edgecolor=INK, linewidth=1.0))
        else:
            ax.add_patch(FancyBboxPatch((block.x - block.width / 2, block.y - block.height / 2),
                                        block.width, block.height, boxstyle="round,pad=0.05",
                                        facecolor=block.color, edgecolor=INK, linewidth=1.0))
        ax.text(block.x, block.y, block.label, ha="center", va="center", fontsize=FONT_PT)
    for link in links:
        _draw_link(ax, blocks, link)
    for terminal in terminals:
        _terminal(ax, terminal)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.axis("off")
    if title:
        ax.set_title(title)
    return ax


def _draw_link(ax: Axes, blocks: dict[str, Block], link: Link) -> None:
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
        ax.text((u[0] + v[0]) / 2, (u[1] + v[1]) / 2 + 0.06, label, fontsize=FONT_PT,
                ha="center", va="bottom", color="#7f1d1d",
                bbox={"facecolor": "white", "edgecolor": "none", "pad": 0.5})


def _terminal(ax: Axes, terminal: Terminal) -> None:
    """An input or output arrow, labelled above its free end (see :data:`Terminal`)."""
    start, end, label, kind = terminal
    ax.annotate("", xy=end, xytext=start,
                arrowprops={"arrowstyle": "-|>", "color": INK, "linewidth": 1.0})
    free, other = (start, end) if kind == "input" else (end, start)
    ax.text(free[0], free[1] + 0.12, label, fontsize=FONT_PT, va="bottom",
            ha="left" if other[0] > free[0] else "right")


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


_SUPERSCRIPTS = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")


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
        term = value + ("" if power == 0 else variable if power == 1
                        else variable + str(power).translate(_SUPERSCRIPTS))
        terms.append(("- " if c < 0 else "+ ") + term)
    text = " ".join(terms) or "0"
    return text[2:] if text.startswith("+ ") else "-" + text[2:]


def tf_text(sys: ct.TransferFunction, digits: int = 4, factored: bool = False) -> str:
    """A SISO transfer function as one line of text, in powers of ``s``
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
        "traj": Block(1.0, 2, "trajectory\ngenerator (§2.9)", width=2.0),
        "ctrl": Block(3.85, 2, "joint\ncontroller", width=1.5),
        "amp": Block(6.7, 2, "power amplifier\nPWM, gain k_a", width=2.0),
        "motor": Block(9.8, 2, "geared DC motor\n(the plant)", width=2.0),
        "sensor": Block(6.7, 0.3, "position sensor", width=2.0),
    }
    links: list[Link] = [("traj", "ctrl", "θ, θ̇, θ̈"), ("ctrl", "amp", "v_in"),
                         ("amp", "motor", "v_a"), ("motor", "sensor", "θ", [(9.8, 0.3)]),
                         ("sensor", "ctrl", "θ measured", [(3.85, 0.3)])]
    return draw_blocks(blocks, links, ax, title)


def drive_model(drive: Drive, amplifier_gain: float = 1.0, ax: Axes | None = None,
                title: str = "") -> Axes:
    """Fig. 4.2: the drive of Eq. (64)–(86) with an integrator for the angle, every gain taken
    from ``drive`` (the parameters the book computes with).  Two rows: the electrical part
    from left to right, the mechanical part back from right to left, the back-EMF between."""
    p = drive.params
    top, middle, bottom = 3.6, 2.45, 1.2
    blocks = {
        "amp": Block(1.45, top, f"k_a = {amplifier_gain:g}", width=1.2),
        "sum_v": _sum(2.9, top),
        "elec": Block(5.45, top, f"1 / (L_a s + R_a)\nL_a = {p.L_a * 1e6:.3g} µH\n"
                                f"R_a = {p.R_a:.3g} Ω", width=2.2, height=1.1),
        "torque": Block(8.4, top, f"k_m\n{_number(p.k_m, 4)} V·s", width=1.6, height=1.1),
        "mech": Block(8.6, bottom, f"1 / (J_t s + B_t)\nJ_t = {_number(drive.J_t, 4)} kg·m²\n"
                                   f"B_t = {_number(drive.B_t, 3)} N·m·s", width=2.5, height=1.1),
        "gear": Block(5.4, bottom, f"1 / K_r\nK_r = {p.K_r:g}", width=1.6, height=1.1),
        "int": Block(3.2, bottom, "1 / s", width=0.9),
        "emf": Block(5.2, middle, f"k_m (back-EMF)\n{_number(p.k_m, 4)} V·s", width=2.4,
                     height=0.8),
    }
    links: list[Link] = [("amp", "sum_v", ""), ("sum_v", "elec", "v_a − v_b"),
             ("elec", "torque", "I_a"), ("torque", "mech", "τ_m", [(10.4, top), (10.4, bottom)]),
             ("mech", "gear", "ω_m"), ("gear", "int", "ω"),
             ("mech", "emf", "", [(6.9, bottom), (6.9, middle)]),
             ("emf", "sum_v", "−v_b", [(2.9, middle)])]
    terminals: list[Terminal] = [((0.0, top), (0.85, top), "v_in", "input"),
                                 ((2.75, bottom), (1.4, bottom), "θ", "output")]
    return draw_blocks(blocks, links, ax, title, terminals)


def dynamic_compensation(ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.5: the cascade with a computed-torque feed-forward from the trajectory through
    the recursive Newton–Euler inverse dynamics (Eq. (36)); not implemented in the thesis."""
    blocks = {
        "traj": Block(0.9, 4.0, "trajectory\ngenerator", width=1.8),
        "sum_p": _sum(0.9, 2.2),
        "pos": Block(2.55, 2.2, "position\ncontroller C_2", width=1.7),
        "sum_w": _sum(4.6, 2.2),
        "vel": Block(6.3, 2.2, "velocity\ncontroller C_1", width=1.7),
        "sum_t": _sum(7.95, 2.2),
        "plant": Block(9.45, 2.2, "drive and link\n(Eq. (36), (84))", width=1.9),
        "rne": Block(5.6, 4.0, "inverse dynamics\n(recursive\nNewton–Euler)", width=2.6,
                     height=1.1),
    }
    links: list[Link] = [("traj", "sum_p", "θ_d"), ("sum_p", "pos", ""),
             ("pos", "sum_w", "ω_cmd"), ("sum_w", "vel", ""), ("vel", "sum_t", ""),
             ("sum_t", "plant", ""), ("traj", "rne", "θ_d, θ̇_d, θ̈_d"),
             ("rne", "sum_t", "τ_ff", [(7.95, 4.0)]),
             ("plant", "sum_w", "−ω", [(10.7, 2.2), (10.7, 0.9), (4.6, 0.9)]),
             ("plant", "sum_p", "−θ", [(11.0, 2.2), (11.0, 0.3), (0.9, 0.3)])]
    return draw_blocks(blocks, links, ax, title)


def velocity_loop(controller: ct.TransferFunction, plant: ct.TransferFunction,
                  ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.6: the velocity loop, ``controller`` (C_1, Eq. (96)) around ``plant`` (G_ω)."""
    blocks = {
        "sum": _sum(1.25, 2),
        "ctrl": Block(3.45, 2, "C_1(s) =\n" + tf_text(controller, factored=True), width=2.7),
        "plant": Block(7.55, 2, "G_ω(s) =\n" + tf_text(plant), width=4.2),
    }
    links: list[Link] = [("sum", "ctrl", ""), ("ctrl", "plant", "v_a"),
             ("plant", "sum", "−ω", [(10.1, 2.0), (10.1, 0.7), (1.25, 0.7)])]
    terminals: list[Terminal] = [((0.0, 2), (1.0, 2), "ω_ref", "input"),
                                 ((9.65, 2), (10.7, 2), "ω", "output")]
    return draw_blocks(blocks, links, ax, title, terminals)


def position_loop(controller: ct.TransferFunction, inner: ct.TransferFunction,
                  ax: Axes | None = None, title: str = "") -> Axes:
    """Fig. 4.11: the position loop, ``controller`` (C_2, Eq. (98)) around the closed velocity
    loop ``inner`` and an integrator (together G_θ, Eq. (97))."""
    blocks = {
        "sum": _sum(1.2, 2),
        "ctrl": Block(2.6, 2, "C_2(s) =\n" + tf_text(controller, digits=5), width=1.3),
        "inner": Block(6.6, 2, "closed velocity loop (Fig. 4.6)\n"
                       + tf_text(inner).replace(") / (", ") /\n("), width=4.7, height=1.2),
        "int": Block(9.7, 2, "1 / s", width=0.8),
    }
    links: list[Link] = [("sum", "ctrl", ""), ("ctrl", "inner", "ω_cmd"), ("inner", "int", "ω"),
             ("int", "sum", "−θ", [(10.5, 2.0), (10.5, 0.6), (1.2, 0.6)])]
    terminals: list[Terminal] = [((0.0, 2), (0.95, 2), "θ_ref", "input"),
                                 ((10.1, 2), (10.9, 2), "θ", "output")]
    return draw_blocks(blocks, links, ax, title, terminals)
