"""Maps of a run's network (sumolib geometry, matplotlib): where the humps are, and how the
volume and the speed on each edge changed against the baseline.

A map shows the humped area with a margin around it (the whole network without humps), at a
size that follows the area's shape: a corridor gives a wide, low map, not a square of white.
Each edge is drawn :data:`EDGE_WIDTH_PT` wide along its shape, shifted to its right by a little
more than half that width, so the two directions of a two-way street show side by side
(right-hand traffic, as SUMO's networks are built by default). Changes use a diverging colour
map centred on zero, with a colour bar as tall as the map. Humps are short black ticks across
their lane (the street's colour shows on both sides), each labelled with its id, the ids'
common prefix named once in the caption; a scale bar gives distances, the axes the network's
own coordinates (as netedit shows them).
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")  # files only; no display on servers and CI
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib import patheffects  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import CenteredNorm  # noqa: E402
from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar  # noqa: E402

if TYPE_CHECKING:  # annotations only
    import sumolib
    from matplotlib.figure import Figure

    from .humps import Hump

EDGE_WIDTH_PT = 4.0
"""Drawn width of one direction of an edge [pt]: wide enough to read its colour in print."""

DIRECTION_SHIFT = 0.6
"""Shift of each edge's line to its right, in drawn edge widths: the two directions of a
street side by side with a thin gap between them."""

MAP_WIDTH_IN = 7.5
"""Width of the map frame [in]; its height follows the shape of the area shown."""

ASPECT_RANGE = (0.3, 1.25)
"""Smallest and largest height/width of the map frame: a straight corridor still shows its
side streets, a north-south one still fits a page."""

MARGIN_SHARE = 0.1
MIN_MARGIN_M = 50.0
"""Margin around the humped edges: this share of the humped area's larger side, at least
MIN_MARGIN_M [m] (the next junctions and the streets traffic may move to)."""

LABEL_FONT_PT = 6.5
"""Font size of the hump labels [pt]: 45 labels in a residential quarter stay legible."""

CHANGES = {
    "change_vehicles": ("change in vehicles per edge [veh]", "RdBu_r"),
    "change_speed_kmh": ("change in mean speed [km/h]", "PuOr"),
}
"""Per-edge columns of ``network_edges.csv`` that maps show: colour bar label, colour map."""


@dataclass(frozen=True)
class MapFrame:
    """The area a map shows, in network coordinates [m]."""

    x0: float
    x1: float
    y0: float
    y1: float

    @property
    def aspect(self) -> float:
        """Height over width [-]."""
        return (self.y1 - self.y0) / (self.x1 - self.x0)

    @property
    def m_per_pt(self) -> float:
        """Metres on the ground per point on the page."""
        return (self.x1 - self.x0) / (72.0 * MAP_WIDTH_IN)

    @property
    def shift_m(self) -> float:
        """How far [m] each edge's line is shifted to its right (:data:`DIRECTION_SHIFT`)."""
        return DIRECTION_SHIFT * EDGE_WIDTH_PT * self.m_per_pt


def map_frame(net: sumolib.net.Net, humps: Sequence[Hump]) -> MapFrame:
    """The humped edges' bounding box with its margin (:data:`MARGIN_SHARE`), within the
    network's, widened on its short side to :data:`ASPECT_RANGE`; the network's box without
    humps."""
    (nx0, ny0), (nx1, ny1) = net.getBBoxXY()
    x0, y0, x1, y1 = nx0, ny0, nx1, ny1
    if humps:
        points = np.vstack(
            [
                np.asarray(net.getEdge(edge_id).getShape(), dtype=float)[:, :2]
                for edge_id in sorted({h.edge_id for h in humps})
            ]
        )
        (x0, y0), (x1, y1) = points.min(axis=0), points.max(axis=0)
        margin = max(MARGIN_SHARE * max(x1 - x0, y1 - y0), MIN_MARGIN_M)
        x0, y0 = max(x0 - margin, nx0), max(y0 - margin, ny0)
        x1, y1 = min(x1 + margin, nx1), min(y1 + margin, ny1)
    # room for the drawn width of the outermost edges
    pad = 0.03 * max(x1 - x0, y1 - y0, 1.0)
    x0, y0, x1, y1 = x0 - pad, y0 - pad, x1 + pad, y1 + pad
    low, high = ASPECT_RANGE
    width, height = x1 - x0, y1 - y0
    if height < low * width:
        grow = (low * width - height) / 2
        y0, y1 = y0 - grow, y1 + grow
    elif height > high * width:
        grow = (height / high - width) / 2
        x0, x1 = x0 - grow, x1 + grow
    return MapFrame(x0, x1, y0, y1)


def _offset(shape: Sequence[tuple[float, ...]], distance: float) -> np.ndarray:
    """``shape`` (x, y points) shifted ``distance`` to the right of its direction of travel:
    each point along the mean of the normals of the segments meeting there."""
    points = np.asarray([p[:2] for p in shape], dtype=float)
    if len(points) < 2:
        return points
    segments = np.diff(points, axis=0)
    lengths = np.hypot(segments[:, 0], segments[:, 1])
    lengths[lengths == 0] = 1.0
    right = np.column_stack([segments[:, 1], -segments[:, 0]]) / lengths[:, None]
    normals = np.vstack([right[:1], (right[:-1] + right[1:]) / 2, right[-1:]])
    return points + distance * normals


def edge_lines(net: sumolib.net.Net, shift_m: float) -> tuple[list[str], list[np.ndarray]]:
    """(edge ids, polylines [m]) of the network's normal edges, shifted ``shift_m`` to their
    right."""
    edges = net.getEdges(withInternal=False)
    return [e.getID() for e in edges], [_offset(e.getShape(), shift_m) for e in edges]


def hump_positions(
    net: sumolib.net.Net, humps: Sequence[Hump], shift_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """((x, y) [m], unit direction of travel) of each hump's middle on its lane, shifted
    ``shift_m`` to the right as its edge's line; (0, 2) arrays without humps."""
    from sumolib.geomhelper import positionAtShapeOffset, rotationAtShapeOffset

    points, directions = [], []
    for hump in humps:
        shape = [tuple(p) for p in _offset(net.getLane(hump.lane_id).getShape(), shift_m)]
        middle_m = hump.pos_m + hump.profile.length_m / 2
        points.append(positionAtShapeOffset(shape, middle_m))
        angle = rotationAtShapeOffset(shape, middle_m)
        if angle is None:  # past the shape's end: the direction of its last segment
            angle = math.atan2(shape[-1][1] - shape[-2][1], shape[-1][0] - shape[-2][0])
        directions.append((math.cos(angle), math.sin(angle)))
    return (
        np.asarray(points, dtype=float).reshape(-1, 2),
        np.asarray(directions, dtype=float).reshape(-1, 2),
    )


def hump_points(net: sumolib.net.Net, humps: Sequence[Hump]) -> np.ndarray:
    """(x, y) [m] of each hump's middle on its lane as :func:`map_figure` draws it (shifted
    as its edge's line on the map of these humps); an empty (0, 2) array without humps."""
    return hump_positions(net, humps, map_frame(net, humps).shift_m)[0]


def hump_labels(humps: Sequence[Hump]) -> tuple[list[str], str]:
    """(label per hump, the prefix left out of them): the ids without their common prefix up
    to its last non-digit (bologna-1, bologna-10: "1", "10", prefix "bologna-"), the full ids
    where that leaves them empty or not unique. A both-directions copy carries the label of
    its declared hump."""
    declared = [h.reverse_of or h.id for h in humps]
    prefix = os.path.commonprefix(sorted(set(declared))) if len(set(declared)) > 1 else ""
    prefix = re.sub(r"\d+$", "", prefix)
    labels = [d.removeprefix(prefix) for d in declared]
    if not prefix or not all(labels) or len(set(labels)) != len(set(declared)):
        return declared, ""
    return labels, prefix


def _nice_length_m(target_m: float) -> float:
    """The largest 1, 2 or 5 x 10^k [m] not above ``target_m``: a scale bar's length."""
    power = 10.0 ** math.floor(math.log10(max(target_m, 1e-9)))
    return max(step * power for step in (1.0, 2.0, 5.0) if step * power <= target_m)


def map_figure(
    net: sumolib.net.Net,
    humps: Sequence[Hump],
    edges: pd.DataFrame | None,
    column: str | None,
    title: str,
) -> Figure:
    """A figure of the humped area (:func:`map_frame`) with the humps and, given ``column``
    (one of :data:`CHANGES`), that column of the per-edge table ``edges``
    (``network_edges.csv``): every edge grey, edges with a finite value coloured on a
    diverging scale centred on zero (the grey shows around them: an edge that did not change
    is not lost in the white)."""
    frame = map_frame(net, humps)
    ids, lines = edge_lines(net, frame.shift_m)
    numbers = np.full(len(ids), np.nan)
    label, cmap = CHANGES.get(column or "", ("", "RdBu_r"))
    if edges is not None and column is not None:
        numbers = edges.set_index("edge_id")[column].reindex(ids).to_numpy(dtype=float)
    in_frame = np.array(
        [
            bool(
                np.any(
                    (line[:, 0] >= frame.x0)
                    & (line[:, 0] <= frame.x1)
                    & (line[:, 1] >= frame.y0)
                    & (line[:, 1] <= frame.y1)
                )
            )
            for line in lines
        ],
        dtype=bool,
    )
    shown = np.isfinite(numbers)
    labels, prefix = hump_labels(humps)
    caption = [
        "Humps: black ticks across their lane, labelled with their id"
        + (f" without the prefix '{prefix}'" if prefix else "")
        + "; a hump built in both directions carries one label."
    ] * bool(humps) + [
        "Each direction of a street is drawn on its right-hand side. Axes: network coordinates."
    ]

    # The frame in inches: the map at its own aspect, the colour bar beside it at its height.
    left_in, right_in = 0.75, (1.25 if shown.any() else 0.25)
    caption_in = 0.05 + 0.14 * len(caption)  # the caption's lines at the bottom
    bottom_in, top_in = caption_in + 0.55, 0.4  # then the scale bar's row and tick labels
    height_in = MAP_WIDTH_IN * frame.aspect
    fig_w, fig_h = left_in + MAP_WIDTH_IN + right_in, bottom_in + height_in + top_in
    fig = plt.figure(figsize=(fig_w, fig_h))
    ax = fig.add_axes((left_in / fig_w, bottom_in / fig_h, MAP_WIDTH_IN / fig_w, height_in / fig_h))
    ax.set_xlim(frame.x0, frame.x1)
    ax.set_ylim(frame.y0, frame.y1)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=8)
    ax.set_title(title, fontsize=10)

    ax.add_collection(
        LineCollection(lines, colors="0.78", linewidths=EDGE_WIDTH_PT, capstyle="butt", zorder=1)
    )
    if shown.any():
        scale = float(np.max(np.abs(numbers[shown & in_frame]), initial=0.0)) or 1.0
        coloured = LineCollection(
            [line for line, keep in zip(lines, shown) if keep],
            cmap=cmap,
            norm=CenteredNorm(0.0, scale),
            linewidths=0.7 * EDGE_WIDTH_PT,
            capstyle="butt",
            zorder=2,
        )
        coloured.set_array(numbers[shown])
        ax.add_collection(coloured)
        bar_ax = fig.add_axes(
            (
                (left_in + MAP_WIDTH_IN + 0.12) / fig_w,
                bottom_in / fig_h,
                0.15 / fig_w,
                height_in / fig_h,
            )
        )
        fig.colorbar(coloured, cax=bar_ax).set_label(label, fontsize=8)
        bar_ax.tick_params(labelsize=7)

    points, directions = hump_positions(net, humps, frame.shift_m)
    if len(points):
        across = np.column_stack([directions[:, 1], -directions[:, 0]])  # to the right
        half_m = 0.8 * EDGE_WIDTH_PT * frame.m_per_pt
        ticks = LineCollection(
            np.stack([points - half_m * across, points + half_m * across], axis=1),
            colors="k",
            linewidths=1.3,
            zorder=3,
        )
        ticks.set_path_effects([patheffects.withStroke(linewidth=2.5, foreground="white")])
        ax.add_collection(ticks)
        away_pt = 1.1 * EDGE_WIDTH_PT + 1.0
        for hump, text, point, right in zip(humps, labels, points, across):
            if hump.reverse_of is not None:
                continue  # one label for both directions, beside the declared one
            ax.annotate(
                text,
                point,
                xytext=tuple(away_pt * right),
                textcoords="offset points",
                fontsize=LABEL_FONT_PT,
                ha="left" if right[0] > 0.4 else "right" if right[0] < -0.4 else "center",
                va="bottom" if right[1] > 0.4 else "top" if right[1] < -0.4 else "center",
                annotation_clip=True,
                zorder=4,
                path_effects=[patheffects.withStroke(linewidth=2.0, foreground="white")],
            )

    # the scale bar under the map's right end, above the caption: it hides no street
    length_m = _nice_length_m((frame.x1 - frame.x0) / 5)
    scale_bar = AnchoredSizeBar(
        ax.transData,
        length_m,
        f"{length_m:g} m",
        loc="lower right",
        bbox_to_anchor=((left_in + MAP_WIDTH_IN) / fig_w, (caption_in + 0.05) / fig_h),
        bbox_transform=fig.transFigure,
        pad=0.1,
        borderpad=0.0,
        sep=2,
        frameon=False,
        size_vertical=2.0 * frame.m_per_pt,
        fontproperties={"size": 7.5},
    )
    ax.add_artist(scale_bar)
    fig.text(0.1 / fig_w, 0.05 / fig_h, "\n".join(caption), fontsize=7.5, va="bottom", color="0.25")
    return fig


def save_map(fig: Figure, target, dpi: int) -> None:
    """Write ``fig`` (a PNG file or buffer) cropped to what it draws, and close it."""
    fig.savefig(target, format="png", dpi=dpi, bbox_inches="tight", pad_inches=0.05)
    plt.close(fig)


def write_network_maps(
    out_dir: str | Path,
    net: sumolib.net.Net,
    humps: Sequence[Hump],
    edges: pd.DataFrame,
    name: str,
) -> list[Path]:
    """Write ``network_map.png`` (the humps), ``volume_change_map.png`` and
    ``speed_change_map.png`` (hump run minus baseline per edge) into ``out_dir``; returns
    the paths."""
    out_dir = Path(out_dir)
    declared = sum(h.reverse_of is None for h in humps)
    both = len(humps) - declared
    counted = f"{declared} humps" + (f", {both} of them in both directions" if both else "")
    figures = {
        "network_map.png": (None, f"{name}: {counted}"),
        "volume_change_map.png": ("change_vehicles", f"{name}: vehicles, humps - baseline"),
        "speed_change_map.png": ("change_speed_kmh", f"{name}: mean speed, humps - baseline"),
    }
    paths = []
    for file_name, (column, title) in figures.items():
        paths.append(out_dir / file_name)
        save_map(map_figure(net, humps, edges, column, title), paths[-1], dpi=130)
    return paths


def result_map_figure(result_dir: str | Path, column: str, title: str) -> Figure:
    """The map of ``column`` (:data:`CHANGES`) of a finished run's result directory (its
    ``run.json`` names the network and hump files, ``network_edges.csv`` holds the values):
    for the study report."""
    from .humps import load_net, read_hump_files

    result_dir = Path(result_dir)
    resolved = json.loads((result_dir / "run.json").read_text())["resolved"]
    net = load_net(resolved["net"])
    humps = read_hump_files(resolved["humps_files"], net)
    edges = pd.read_csv(result_dir / "network_edges.csv", dtype={"edge_id": str})
    return map_figure(net, humps, edges, column, title)
