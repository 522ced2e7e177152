"""Build humpsim's checked-in SUMO networks from plain nodes/edges XML.

Run ``python networks/build_networks.py`` (or call :func:`build_corridor` /
:func:`build_grid` / :func:`build_city` / :func:`build_bypass` /
:func:`build_residential`). Each builder writes
``<name>.nod.xml`` and ``<name>.edg.xml`` in code and converts them with netconvert into
``<name>.net.xml``; all three files are checked in, and rebuilding gives byte-identical
files.

Networks and naming
-------------------
Every street is two-way with one 3.2 m lane per direction at 50 km/h (13.89 m/s).
Nodes keep their input coordinates (no offset normalisation), in metres.

corridor
    A 1 km local street along the x axis from junction ``J0`` (x = 0) to ``J4``
    (x = 1000 m), crossed by side streets at ``J1``, ``J2``, ``J3``
    (x = 230, 490, 760 m). The segment lengths differ (230, 260, 270, 240 m) so
    that an edge mix-up shows in results instead of cancelling out.

    - Eastbound ``E0``..``E3``, west to east: ``Ei`` runs ``J<i>`` -> ``J<i+1>``.
    - Westbound ``-E0``..``-E3``: ``-Ei`` is the opposite direction of ``Ei``
      (``J<i+1>`` -> ``J<i>``), so westbound travel is ``-E3 -E2 -E1 -E0``.
    - Side streets, 100 m arms north and south of ``J1``..``J3``, ending in
      nodes ``J<k>N`` / ``J<k>S``: ``N<k>`` runs from ``J<k>N`` towards the
      corridor, ``S<k>`` from ``J<k>S`` towards it; ``-N<k>`` and ``-S<k>``
      lead away from the corridor.
    - Priority junctions: the corridor (priority 2) has right of way over the
      side streets (priority 1).

grid
    A 4 x 4 residential grid with 150 m blocks. Nodes are named like netgenerate's
    grid, column letter west to east and row number south to north: ``A0`` at
    (0, 0) to ``D3`` at (450, 450). The edge from node ``a`` to node ``b`` is
    ``ab`` (``A0B0``); its opposite is ``ba`` (``B0A0``). Priority junctions:
    streets along x (priority 2) have right of way over streets along y
    (priority 1), so the right of way is set by us, not by netconvert's tie-break.

city
    A 10 x 10 street grid with 160 m blocks (1440 m x 1440 m), for benchmarks: named like
    grid, ``A0`` at (0, 0) to ``J9`` at (1440, 1440), edges ``ab`` / ``ba`` (360 edges).
    Rows and columns 1, 4 and 7 are arterials, the others residential streets, all of
    them one lane per direction at 50 km/h. Every junction has a set right of way, from
    high to low: arterial along x (priority 4), arterial along y (3), residential along x
    (2), residential along y (1).

residential
    A residential grid for dispersed route choice: three streets along x, South Street
    (y = 0), Middle Street (y = 110 m, where the humps go) and North Street (y = 240 m),
    crossed by Avenues A to D (x = 0, 150, 300, 450 m); each street along x runs on 150 m
    beyond the grid to the west (``W0``, ``W1``, ``W2``) and the east (``E0``, ``E1``,
    ``E2``), where through traffic enters and leaves (named as streets of their own, e.g.
    "Middle Street west approach"). Grid nodes are named like netgenerate's
    (``A0`` to ``D2``), edges by their nodes (``W1A1``, ``A1B1``, ...), opposites reversed.
    The streets along x (priority 2) have right of way over the avenues (priority 1). The
    only network here with street names (SUMO's edge ``name``), so that the run's outputs
    speak of streets.

bypass
    A humped main street with a parallel alternative, for route choice. ``W`` (x = -150 m)
    to ``A`` (x = 0), the main street ``A`` -> ``B`` (x = 600 m) and on to ``E``
    (x = 750 m) along y = 0; the parallel street leaves the main street at ``A``, runs
    north to ``PA`` (y = 40 m), east to ``PB`` and back south to ``B``: 80 m longer than
    the main street between ``A`` and ``B``. Edges are named by their nodes (``AB``,
    ``APA``, ``PAPB``, ``PBB``), opposites reversed (``BA``, ...); side streets ``NA`` and
    ``NB`` run 100 m north from ``PA`` and ``PB`` (dead ends ``N1``, ``N2``) so that local
    traffic can start on the parallel street. The main street (priority 2) has right of way
    over the parallel street (priority 1).

Whatever the names, the opposite direction of an edge is the edge from its to-node
back to its from-node; the naming is a convenience on top of that.
"""

import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

import sumo  # noqa: F401  sets SUMO_HOME to the wheel, so netconvert finds its XSDs
import sumolib

NETWORKS_DIR = Path(__file__).resolve().parent

# 50 km/h on the grid too, rather than 30 km/h: humps go where drivers would otherwise
# keep to the urban 50 km/h limit, and one limit keeps the two networks comparable.
SPEED_MS = 13.89
"""Speed limit of every street [m/s] (50 km/h)."""

CORRIDOR_JUNCTION_X_M = (0.0, 230.0, 490.0, 760.0, 1000.0)
"""x of the corridor's junctions ``J0``..``J4`` [m]."""

SIDE_STREET_LENGTH_M = 100.0
"""Length of each side-street arm [m]."""

GRID_SIZE = 4
"""Junctions per grid row and column."""

GRID_BLOCK_M = 150.0
"""Distance between neighbouring grid junctions [m]."""

CITY_SIZE = 10
"""Junctions per city row and column."""

CITY_BLOCK_M = 160.0
"""Distance between neighbouring city junctions [m]."""

CITY_ARTERIALS = (1, 4, 7)
"""Indices of the city's rows (along x) and columns (along y) that are arterials."""

RESIDENTIAL_STREETS_Y_M = {"South Street": 0.0, "Middle Street": 110.0, "North Street": 240.0}
"""The residential grid's streets along x and their y [m] (rows 0, 1, 2)."""

RESIDENTIAL_AVENUES_X_M = {"Avenue A": 0.0, "Avenue B": 150.0, "Avenue C": 300.0, "Avenue D": 450.0}
"""The residential grid's cross streets and their x [m] (columns A to D)."""

RESIDENTIAL_APPROACH_M = 150.0
"""Length of each street along x beyond the grid, west and east [m]."""

BYPASS_NODES_M = {
    "W": (-150.0, 0.0),
    "A": (0.0, 0.0),
    "B": (600.0, 0.0),
    "E": (750.0, 0.0),
    "PA": (0.0, 40.0),
    "PB": (600.0, 40.0),
    "N1": (0.0, 140.0),
    "N2": (600.0, 140.0),
}
"""Nodes of the bypass network and their (x, y) [m]: main street W - A - B - E along y = 0,
parallel street A - PA - PB - B 40 m north of it, dead-end side streets to N1 and N2."""

BYPASS_STREETS = (
    ("W", "A", "main"),
    ("A", "B", "main"),
    ("B", "E", "main"),
    ("A", "PA", "parallel"),
    ("PA", "PB", "parallel"),
    ("PB", "B", "parallel"),
    ("N1", "PA", "side"),
    ("N2", "PB", "side"),
)
"""Two-way streets of the bypass network (from node, to node, kind)."""

NETCONVERT_OPTIONS = (
    "--no-turnarounds",
    "true",  # no U-turns at junctions or dead ends
    "--offset.disable-normalization",
    "true",  # x along the corridor = distance from J0
    "--output.street-names",
    "false",
    "--tls.guess",
    "false",  # unsignalised local streets
)

_PRIORITY_MAIN = 2
_PRIORITY_MINOR = 1
_PRIORITY_ARTERIAL_X = 4
_PRIORITY_ARTERIAL_Y = 3


def _write_plain(path, root, schema, elements):
    """Write a plain-XML file with the SUMO schema header and one element per line."""
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<!-- generated by networks/build_networks.py: edit the script, not this file -->",
        f'<{root} xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
        f'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{schema}">',
    ]
    for tag, attrs in elements:
        text = " ".join(f'{key}="{value}"' for key, value in attrs.items())
        lines.append(f"    <{tag} {text}/>")
    lines.append(f"</{root}>")
    Path(path).write_text("\n".join(lines) + "\n", encoding="utf-8")


def _node(node_id, x_m, y_m):
    return "node", {"id": node_id, "x": f"{x_m:.2f}", "y": f"{y_m:.2f}", "type": "priority"}


def _edge(edge_id, from_node, to_node, priority, street=None):
    return "edge", {
        "id": edge_id,
        "from": from_node,
        "to": to_node,
        "priority": priority,
        "numLanes": 1,
        "speed": f"{SPEED_MS:.2f}",
    } | ({} if street is None else {"name": street})


def _netconvert(out_dir, name, nodes, edges, options=NETCONVERT_OPTIONS):
    """Write ``name``.nod.xml/.edg.xml into ``out_dir`` and convert them to ``name``.net.xml."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    nod, edg, net = f"{name}.nod.xml", f"{name}.edg.xml", f"{name}.net.xml"
    _write_plain(out_dir / nod, "nodes", "nodes_file.xsd", nodes)
    _write_plain(out_dir / edg, "edges", "edges_file.xsd", edges)
    # Relative paths from out_dir keep the configuration comment in the output identical
    # wherever the networks are built.
    result = subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "--node-files",
            nod,
            "--edge-files",
            edg,
            "--output-file",
            net,
            *options,
        ],
        cwd=out_dir,
        capture_output=True,
        text=True,
        env=os.environ,
    )
    if result.returncode != 0 or result.stderr:
        message = f"netconvert on {out_dir / nod}:\n{result.stderr}"
        if result.returncode != 0:
            raise RuntimeError(message)
        print(message, file=sys.stderr)
    # netconvert has no option to omit the time stamp from its header comment; drop it
    # so that a rebuild leaves the checked-in file unchanged.
    path = out_dir / net
    text = path.read_text(encoding="utf-8")
    path.write_text(
        re.sub(r"<!-- generated on \S+ by", "<!-- generated by", text, count=1), encoding="utf-8"
    )
    return path


def build_corridor(out_dir=NETWORKS_DIR):
    """Build the 1 km corridor with three side-street crossings.

    Parameters
    ----------
    out_dir : path-like
        Directory for ``corridor.nod.xml``, ``corridor.edg.xml`` and ``corridor.net.xml``.

    Returns
    -------
    pathlib.Path
        The written ``corridor.net.xml``.
    """
    nodes = [_node(f"J{i}", x, 0.0) for i, x in enumerate(CORRIDOR_JUNCTION_X_M)]
    edges = []
    for i in range(len(CORRIDOR_JUNCTION_X_M) - 1):
        edges.append(_edge(f"E{i}", f"J{i}", f"J{i + 1}", _PRIORITY_MAIN))
        edges.append(_edge(f"-E{i}", f"J{i + 1}", f"J{i}", _PRIORITY_MAIN))
    for k in range(1, len(CORRIDOR_JUNCTION_X_M) - 1):
        x = CORRIDOR_JUNCTION_X_M[k]
        for side, y in (("N", SIDE_STREET_LENGTH_M), ("S", -SIDE_STREET_LENGTH_M)):
            end = f"J{k}{side}"
            nodes.append(_node(end, x, y))
            edges.append(_edge(f"{side}{k}", end, f"J{k}", _PRIORITY_MINOR))
            edges.append(_edge(f"-{side}{k}", f"J{k}", end, _PRIORITY_MINOR))
    return _netconvert(out_dir, "corridor", nodes, edges)


def _grid_name(col, row):
    """Node name like netgenerate's grids: column letter, row number (``A0``)."""
    return f"{chr(ord('A') + col)}{row}"


def build_grid(out_dir=NETWORKS_DIR):
    """Build the 4 x 4 residential grid with 150 m blocks.

    Parameters
    ----------
    out_dir : path-like
        Directory for ``grid.nod.xml``, ``grid.edg.xml`` and ``grid.net.xml``.

    Returns
    -------
    pathlib.Path
        The written ``grid.net.xml``.
    """
    name = _grid_name
    nodes, edges = [], []
    for col in range(GRID_SIZE):
        for row in range(GRID_SIZE):
            nodes.append(_node(name(col, row), col * GRID_BLOCK_M, row * GRID_BLOCK_M))
    for row in range(GRID_SIZE):
        for col in range(GRID_SIZE - 1):
            a, b = name(col, row), name(col + 1, row)
            edges.append(_edge(a + b, a, b, _PRIORITY_MAIN))
            edges.append(_edge(b + a, b, a, _PRIORITY_MAIN))
    for col in range(GRID_SIZE):
        for row in range(GRID_SIZE - 1):
            a, b = name(col, row), name(col, row + 1)
            edges.append(_edge(a + b, a, b, _PRIORITY_MINOR))
            edges.append(_edge(b + a, b, a, _PRIORITY_MINOR))
    return _netconvert(out_dir, "grid", nodes, edges)


def build_city(out_dir=NETWORKS_DIR):
    """Build the 10 x 10 city grid with 160 m blocks and arterials on rows/columns 1, 4, 7.

    Parameters
    ----------
    out_dir : path-like
        Directory for ``city.nod.xml``, ``city.edg.xml`` and ``city.net.xml``.

    Returns
    -------
    pathlib.Path
        The written ``city.net.xml``.
    """
    name = _grid_name
    nodes, edges = [], []
    for col in range(CITY_SIZE):
        for row in range(CITY_SIZE):
            nodes.append(_node(name(col, row), col * CITY_BLOCK_M, row * CITY_BLOCK_M))
    for row in range(CITY_SIZE):
        priority = _PRIORITY_ARTERIAL_X if row in CITY_ARTERIALS else _PRIORITY_MAIN
        for col in range(CITY_SIZE - 1):
            a, b = name(col, row), name(col + 1, row)
            edges.append(_edge(a + b, a, b, priority))
            edges.append(_edge(b + a, b, a, priority))
    for col in range(CITY_SIZE):
        priority = _PRIORITY_ARTERIAL_Y if col in CITY_ARTERIALS else _PRIORITY_MINOR
        for row in range(CITY_SIZE - 1):
            a, b = name(col, row), name(col, row + 1)
            edges.append(_edge(a + b, a, b, priority))
            edges.append(_edge(b + a, b, a, priority))
    return _netconvert(out_dir, "city", nodes, edges)


def build_bypass(out_dir=NETWORKS_DIR):
    """Build the humped main street with its parallel alternative (route choice).

    Parameters
    ----------
    out_dir : path-like
        Directory for ``bypass.nod.xml``, ``bypass.edg.xml`` and ``bypass.net.xml``.

    Returns
    -------
    pathlib.Path
        The written ``bypass.net.xml``.
    """
    nodes = [_node(name, x, y) for name, (x, y) in BYPASS_NODES_M.items()]
    priority = {"main": _PRIORITY_MAIN, "parallel": _PRIORITY_MINOR, "side": _PRIORITY_MINOR}
    edges = []
    for a, b, kind in BYPASS_STREETS:
        edges.append(_edge(a + b, a, b, priority[kind]))
        edges.append(_edge(b + a, b, a, priority[kind]))
    return _netconvert(out_dir, "bypass", nodes, edges)


def build_residential(out_dir=NETWORKS_DIR):
    """Build the residential grid of three named streets along x and four avenues.

    Parameters
    ----------
    out_dir : path-like
        Directory for ``residential.nod.xml``, ``residential.edg.xml`` and
        ``residential.net.xml``.

    Returns
    -------
    pathlib.Path
        The written ``residential.net.xml``.
    """
    columns = list(RESIDENTIAL_AVENUES_X_M.values())
    nodes, edges = [], []
    for row, (street, y) in enumerate(RESIDENTIAL_STREETS_Y_M.items()):
        west, east = f"W{row}", f"E{row}"
        nodes.append(_node(west, columns[0] - RESIDENTIAL_APPROACH_M, y))
        nodes.append(_node(east, columns[-1] + RESIDENTIAL_APPROACH_M, y))
        along = [west] + [_grid_name(col, row) for col in range(len(columns))] + [east]
        for col, x in enumerate(columns):
            nodes.append(_node(_grid_name(col, row), x, y))
        for k, (a, b) in enumerate(zip(along, along[1:])):
            # the approaches are streets of their own: through traffic drives them whichever
            # street it takes across the grid
            name = f"{street} west approach" if k == 0 else street
            name = f"{street} east approach" if k == len(along) - 2 else name
            edges.append(_edge(a + b, a, b, _PRIORITY_MAIN, name))
            edges.append(_edge(b + a, b, a, _PRIORITY_MAIN, name))
    for col, avenue in enumerate(RESIDENTIAL_AVENUES_X_M):
        for row in range(len(RESIDENTIAL_STREETS_Y_M) - 1):
            a, b = _grid_name(col, row), _grid_name(col, row + 1)
            edges.append(_edge(a + b, a, b, _PRIORITY_MINOR, avenue))
            edges.append(_edge(b + a, b, a, _PRIORITY_MINOR, avenue))
    named = list(NETCONVERT_OPTIONS)
    named[named.index("--output.street-names") + 1] = "true"
    return _netconvert(out_dir, "residential", nodes, edges, tuple(named))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--out-dir",
        type=Path,
        default=NETWORKS_DIR,
        help="directory for the network files (default: next to this script)",
    )
    args = parser.parse_args(argv)
    for build in (build_corridor, build_grid, build_city, build_bypass, build_residential):
        print(build(args.out_dir))


if __name__ == "__main__":
    main()
