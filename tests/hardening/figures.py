"""What a figure a paper can use must satisfy (issue 16, docs/reliability.md "Figures"), checked on
the figure object itself (not on the size of its file).

:func:`figure_problems` draws the figure (Agg) and lists what is wrong:

* every axis that shows tick labels is labelled, and a quantitative one (numbers on its ticks)
  carries its unit: a label ending in ``[unit]`` or ``(unit)`` -- ``[1]`` for a dimensionless
  quantity; a categorical axis (names on its ticks) needs a label, its ticks name the rows;
* the figure's title (its suptitle or an axes' title) names the body;
* no two texts overlap -- tick labels, axis labels, titles, the suptitle, colour-bar labels and
  annotations, each from its drawn bounding box (``get_window_extent`` after layout) -- and none
  is cut by the edge of the figure.  Two tick labels of the same axis may touch by a pixel
  (matplotlib's own spacing), not more.
"""

from __future__ import annotations

import itertools
import re

UNIT = re.compile(r"(\[[^\[\]]+\]|\([^()]+\))\s*$")
NUMBER = re.compile(r"^[\s−\-+0-9.,eE×^{}$\\a-z⁰¹²³⁴⁵⁶⁷⁸⁹⁻]*$")
TOUCH = 1.5  #: pixels two tick labels of one axis may share (antialiased glyph edges)


def _texts(fig):
    """(owner, role, Text) of every visible, non-empty text of ``fig``."""
    out = []
    if fig._suptitle is not None:
        out.append(("figure", "suptitle", fig._suptitle))
    for i, ax in enumerate(fig.axes):
        if not ax.get_visible() or not ax.axison:  # axis("off"): an empty panel of a corner plot
            continue
        for role, t in (("title", ax.title), ("title", ax._left_title), ("title", ax._right_title)):
            out.append((i, role, t))
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            out.append((i, f"{name}label", axis.label))
            for t in _drawn_ticklabels(axis):
                out.append((i, f"{name}tick", t))
            out.append((i, f"{name}offset", axis.get_offset_text()))  # the ×10⁻⁴ factor
        for t in ax.texts:
            out.append((i, "annotation", t))
    return [(o, r, t) for o, r, t in out if t.get_visible() and t.get_text().strip()]


def _drawn_ticklabels(axis):
    """The tick labels matplotlib draws (``get_ticklabels`` also lists those of ticks outside the
    view limits, which are not drawn): ``Axis._update_ticks``, what ``Axis.draw`` uses."""
    out = []
    for tick in axis._update_ticks():
        for label, on in ((tick.label1, tick.label1.get_visible()), (tick.label2, tick.label2.get_visible())):
            if on and label.get_text().strip():
                out.append(label)
    return out


def _shown_ticklabels(axis):
    return _drawn_ticklabels(axis)


def figure_problems(fig, body: str) -> list[str]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)  # Agg, as savefig of a png: the layout engine runs, the ticks are placed
    canvas.draw()
    problems = []
    titles = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    titles += [t.get_text() for ax in fig.axes for t in (ax.title, ax._left_title, ax._right_title)]
    if not any(body.casefold() in t.casefold() for t in titles):
        problems.append(f"no title names {body!r} (titles: {[t for t in titles if t]})")
    for i, ax in enumerate(fig.axes):
        if not ax.get_visible() or not ax.axison:  # axis("off"): an empty panel of a corner plot
            continue
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            ticks = _shown_ticklabels(axis)
            if not ticks:
                continue
            label = axis.label.get_text().strip()
            if not label:
                problems.append(f"axes {i}: the {name} axis shows tick labels but has no label")
                continue
            categorical = not all(NUMBER.match(t.get_text()) for t in ticks)
            if not categorical and not UNIT.search(label):
                problems.append(f"axes {i}: {name} label {label!r} gives no unit ([unit], (unit) or [1])")
    renderer = canvas.get_renderer()
    boxes = [(o, r, t, t.get_window_extent(renderer)) for o, r, t in _texts(fig)]
    w, h = canvas.get_width_height()
    for o, r, t, b in boxes:
        if b.x0 < -1 or b.y0 < -1 or b.x1 > w + 1 or b.y1 > h + 1:
            problems.append(f"{r} {t.get_text()!r} of axes {o} is cut by the edge of the figure")
    for (o1, r1, t1, b1), (o2, r2, t2, b2) in itertools.combinations(boxes, 2):
        dx = min(b1.x1, b2.x1) - max(b1.x0, b2.x0)
        dy = min(b1.y1, b2.y1) - max(b1.y0, b2.y0)
        slack = TOUCH if (o1 == o2 and r1 == r2 and r1.endswith("tick")) else 0.0
        if dx > slack and dy > slack:
            first, second = f"{r1} {t1.get_text()!r} (axes {o1})", f"{r2} {t2.get_text()!r} (axes {o2})"
            problems.append(f"{first} overlaps {second} by {dx:.0f}x{dy:.0f} px")
    return problems
