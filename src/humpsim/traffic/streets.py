"""Streets of a real network as engineers choose them, and humps along each of them.

``humpsim place`` without ``--edges``: select edges by street name, road type, speed limit,
number of carriageway lanes and zone (:func:`select_edges`), leave out what buses use
(:func:`bus_edges`), build the chains of consecutive edges of each street
(:func:`street_chains`), pair the two directions of two-way streets and place one hump file for
the whole area (:func:`place_streets`), clear of junctions, pedestrian crossings and bus stops.

Conventions, as in :mod:`humpsim.traffic.humps`: metres, lane positions from the start of the
lane, humps on the carriageway (lanes passenger cars may use). A street is the edges sharing
one ``name`` attribute (sumolib ``Edge.getName()``; OpenStreetMap imports copy the way's
``name`` tag); a chain of unnamed edges is named by the junctions it runs between,
"(unnamed) 1 - 33" (:func:`street_label`). This module reads files and walks
the network; the one physical quantity, the speed between humps, comes from the driver model
(:func:`v85_between_humps_kmh`).

References
----------
.. [1] SUMO documentation, "netedit" selection files (``type:id`` per line) and "Public
   Transport" (``busStop``: ``lane``, ``startPos``, ``endPos``; negative positions count from
   the lane end), https://sumo.dlr.de/docs/Netedit/ and
   https://sumo.dlr.de/docs/Simulation/Public_Transport.html
"""

from __future__ import annotations

import dataclasses
import math
import xml.etree.ElementTree as ET
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, cast
from xml.etree.ElementTree import ParseError

from humpsim.profiles import Profile
from humpsim.traffic.humps import (
    DEFAULT_CLEARANCE_M,
    Hump,
    HumpFileError,
    carriageway_lanes,
    chain_starts_m,
    check_id_prefix,
    edge_chain,
    load_net,
    opposite_edges,
    place_humps,
    write_humps,
)

if TYPE_CHECKING:  # annotations only: humps imports sumolib (after `import sumo`) at run time
    import sumolib

    from humpsim.drivers import DriverModel

UNNAMED = "(unnamed)"
"""How tables name the street of edges without a ``name``, before the junctions it runs
between (:func:`street_label`)."""

SPEED_FACTOR_SD = 0.1
"""Spread [-] of drivers' desired speed around the limit: SUMO's default ``speedDev`` for
passenger cars, as in the calibration corridor of the driver model."""

PLAIN_NODE_MAX_TURN_DEG = 30.0
"""Largest turn [degrees] at a node that needs no hump clearance. An assumption: a hump on a
bend is crossed by vehicles that are also steering; 30 degrees is a gentle bend that drivers
take at street speed."""

SPEED_LIMIT_TOLERANCE_KMH = 0.005 * 3.6
"""How far [km/h] a lane's speed limit may exceed ``max_speed_kmh`` and still match: netconvert
writes limits in m/s rounded to 0.01 (its default ``--precision 2``), so 50 km/h is stored as
13.89 m/s = 50.004 km/h; half that rounding step, 0.005 m/s, covers it."""

_LISTED = 8  # edge ids a note lists before "and N more"


@dataclass(frozen=True)
class StreetFilter:
    """Which edges to calm; each criterion given narrows the selection (all must hold).

    Attributes
    ----------
    streets : tuple of str
        Street names (edge ``name``); an edge matches one of them.
    road_types : tuple of str
        Edge types, e.g. ``highway.residential``; an edge matches one of them.
    max_speed_kmh : float or None
        Speed limit at most this [km/h] (the edge's fastest lane).
    max_lanes : int or None
        At most this many carriageway lanes (sidewalks and bike or bus lanes not counted).
    zone : tuple of (x, y) or None
        A polygon in network coordinates [m]; an edge is in the zone if its whole shape is.
    edge_ids : tuple of str or None
        Only these edges (``--edges-file``).
    """

    streets: tuple = ()
    road_types: tuple = ()
    max_speed_kmh: float | None = None
    max_lanes: int | None = None
    zone: tuple | None = None
    edge_ids: tuple | None = None


@dataclass(frozen=True)
class StreetRow:
    """One line of the per-street summary: one direction of one street's chain.

    ``length_m`` is the chain length on the ground [m]; ``mean_spacing_m`` the mean distance
    [m] between consecutive humps along it (None with fewer than two); ``spacing_m`` the nominal
    spacing used [m] (None for a street left without humps: see the notes) and
    ``v85_between_kmh`` the predicted V85 midway between humps at that spacing (None unless
    the spacing came from a V85 target).
    """

    street: str
    direction: str
    edges: tuple
    length_m: float
    humps: int
    mean_spacing_m: float | None
    spacing_m: float | None
    v85_between_kmh: float | None = None

    def record(self) -> dict:
        return {
            "street": self.street,
            "direction": self.direction,
            "edges": list(self.edges),
            "length_m": round(self.length_m, 1),
            "humps": self.humps,
            "mean_spacing_m": (
                None if self.mean_spacing_m is None else round(self.mean_spacing_m, 1)
            ),
            "spacing_m": None if self.spacing_m is None else round(self.spacing_m, 1),
            "v85_between_kmh": (
                None if self.v85_between_kmh is None else round(self.v85_between_kmh, 1)
            ),
        }


@dataclass(frozen=True)
class AreaReport:
    """What :func:`place_streets` placed: humps (one file's worth), notes, per-street rows."""

    humps: tuple
    notes: tuple
    rows: tuple


# --- reading selections, zones, bus stops and routes -------------------------------------


def read_edge_list(path: str | Path) -> tuple[list[str], list[str]]:
    """Edge ids of a file: one id per line, or a netedit selection file (``edge:ID`` lines).

    Blank lines and lines starting with ``#`` are ignored; other object types of a selection
    (``junction:``, ``lane:``, ...) are left out with a note. Returns (ids, notes); raises
    ValueError naming the file for an unreadable or empty file.
    """
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"{path}: cannot read the edge list ({error})") from None
    ids, others = [], {}
    for number, line in enumerate((text.strip() for text in lines), start=1):
        if not line or line.startswith("#"):
            continue
        if any(c.isspace() or c in '<>"' for c in line):
            raise ValueError(
                f"{path}, line {number}: not an edge id or selection line: {line[:60]!r}"
            )
        kind, colon, rest = line.partition(":")
        if not colon or kind == "edge":
            ids.append(rest if colon else line)
        elif kind.isidentifier():  # netedit writes type:id, types are plain words
            others[kind] = others.get(kind, 0) + 1
        else:
            ids.append(line)
    if not ids:
        raise ValueError(f"{path}: no edge ids in the file")
    notes = [
        f"{path}: {n} {kind} line(s) ignored, only edges are used"
        for kind, n in sorted(others.items())
    ]
    return ids, notes


def bbox_polygon(text: str) -> tuple:
    """The rectangle ``xmin,ymin,xmax,ymax`` [m] as a polygon; ValueError naming the value."""
    try:
        xmin, ymin, xmax, ymax = (float(v) for v in str(text).split(","))
    except ValueError:
        raise ValueError(f"--bbox: expected xmin,ymin,xmax,ymax in metres, got {text!r}") from None
    if not all(map(math.isfinite, (xmin, ymin, xmax, ymax))) or xmin >= xmax or ymin >= ymax:
        raise ValueError(f"--bbox: need finite xmin < xmax and ymin < ymax, got {text!r}")
    return ((xmin, ymin), (xmax, ymin), (xmax, ymax), (xmin, ymax))


def read_zone(spec: str, net: sumolib.net.Net) -> tuple:
    """The polygon ``FILE[:ID]`` of a SUMO additional file, in network coordinates [m].

    Without ``:ID`` the file must hold exactly one ``<poly>``. A polygon with ``geo="true"``
    (lon, lat) is projected with the network's projection. Raises ValueError naming the file,
    the polygon and the value.
    """
    spec = str(spec)
    path, poly_id = Path(spec), None
    if not path.is_file() and ":" in spec:
        head, _, poly_id = spec.rpartition(":")
        path = Path(head)
    polys = {}
    for element in _iter_elements(path, "poly"):
        polys.setdefault(element.get("id"), (element.get("shape"), element.get("geo")))
    if poly_id is None:
        if len(polys) != 1:
            raise ValueError(
                f"{path}: holds {len(polys)} polygons ({_listed(polys)}); name one as {path}:ID"
            )
        poly_id = next(iter(polys))
    if poly_id not in polys:
        raise ValueError(f"{path}: no polygon {poly_id!r} (polygons: {_listed(polys)})")
    shape, geo = polys[poly_id]
    try:
        points = [tuple(float(v) for v in point.split(",")[:2]) for point in (shape or "").split()]
    except ValueError:
        points = []
    if len(points) < 3 or any(len(p) != 2 or not all(map(math.isfinite, p)) for p in points):
        raise ValueError(
            f"{path}: polygon {poly_id!r}: shape needs at least 3 points x,y, got {shape!r}"
        )
    if (geo or "").lower() in ("true", "1"):
        try:
            points = [net.convertLonLat2XY(lon, lat) for lon, lat in points]
        except Exception as error:  # sumolib raises what pyproj raises
            raise ValueError(
                f"{path}: polygon {poly_id!r} is in lon,lat and the network's "
                f"projection cannot convert it ({error})"
            ) from None
    return tuple(points)


def read_bus_stops(path: str | Path, net: sumolib.net.Net) -> list[tuple[str, float, float, str]]:
    """The bus stops of an additional file: (edge id, start [m], end [m], stop id).

    Missing positions default to the lane's ends and negative ones count from its end, as in
    SUMO. Stops on lanes not in the network are an error naming the file, stop and lane.
    """
    path, stops, problems = Path(path), [], []
    for element in _iter_elements(path, "busStop"):
        stop_id, lane_id = element.get("id"), element.get("lane", "")
        edge_id = lane_id.rpartition("_")[0]
        if not net.hasEdge(edge_id) or lane_id not in {
            lane.getID() for lane in net.getEdge(edge_id).getLanes()
        }:
            problems.append(f"{path}: bus stop {stop_id!r}: lane {lane_id!r} is not in the network")
            continue
        length_m = net.getLane(lane_id).getLength()
        span = []
        for key, default in (("startPos", 0.0), ("endPos", length_m)):
            text = element.get(key)
            try:
                value = default if text is None else float(text)
            except ValueError:
                problems.append(f"{path}: bus stop {stop_id!r}: {key} is not a number: {text!r}")
                break
            span.append(value + length_m if value < 0 else value)
        else:
            stops.append((edge_id, min(span), max(span), stop_id))
    if problems:
        raise HumpFileError(problems)
    if not stops:
        raise ValueError(f"{path}: holds no <busStop> elements; is it a bus stop file?")
    return stops


def read_route_edges(path: str | Path) -> set[str]:
    """Every edge id a route file mentions: ``<route edges>`` (also inside vehicles and
    flows) and ``from``/``to``/``via`` of trips and flows."""
    edges = set()
    for element in _iter_elements(Path(path), "route", "trip", "flow", "vehicle"):
        edges.update(element.get("edges", "").split())
        for key in ("from", "to", "via"):
            edges.update(element.get(key, "").split())
    if not edges:
        raise ValueError(f"{path}: holds no routes, trips or flows; is it a route file?")
    return edges


def _iter_elements(path, *tags):
    """Stream the elements named ``tags`` of an XML file, each top-level element dropped once
    read (memory stays bounded); errors as one-line ValueErrors naming the file."""
    depth, root = 0, None
    try:
        for event, element in ET.iterparse(str(path), events=("start", "end")):
            if event == "start":
                depth += 1
                root = element if root is None else root
                continue
            depth -= 1
            if element.tag in tags:
                yield element
            if depth == 1:
                root.clear()
    except FileNotFoundError:
        raise ValueError(f"{path}: file not found") from None
    except OSError as error:
        raise ValueError(f"{path}: cannot read ({error.strerror})") from None
    except ParseError as error:
        line, column = error.position
        raise ValueError(f"{path}: line {line}, column {column}: malformed XML") from None


def _listed(ids):
    ids = [str(i) for i in ids]
    more = f" and {len(ids) - _LISTED} more" if len(ids) > _LISTED else ""
    return (", ".join(ids[:_LISTED]) + more) or "none"


# --- selecting ---------------------------------------------------------------------------


def point_in_polygon(x: float, y: float, polygon: Sequence[tuple[float, float]]) -> bool:
    """True if (x, y) lies inside ``polygon`` (a sequence of (x, y), closed or not): even-odd
    ray casting; points on the boundary may go either way."""
    inside = False
    n = len(polygon)
    for i in range(n):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def bus_edges(
    net: sumolib.net.Net,
    bus_stops: Iterable[tuple[str, float, float, str]] = (),
    route_edges: Iterable[str] = (),
) -> set[str]:
    """Edges buses use: those with a bus lane (a lane for buses that cars may not use), those
    of bus stops, the given route edges, and the opposite edge of each (a hump spans the road,
    so a street buses use one way is left out both ways)."""
    used = {
        e.getID()
        for e in net.getEdges()
        if not e.isSpecial()
        and any(lane.allows("bus") and not lane.allows("passenger") for lane in e.getLanes())
    }
    used |= {edge_id for edge_id, *_ in bus_stops}
    used |= {edge_id for edge_id in route_edges if net.hasEdge(edge_id)}
    for edge_id in list(used):
        used |= {e.getID() for e in opposite_edges(net.getEdge(edge_id))}
    return used


def select_edges(
    net: sumolib.net.Net, selection: StreetFilter, exclude: Collection[str] = frozenset()
) -> tuple[list, list[str]]:
    """The normal edges of ``net`` matching ``selection``, minus ``exclude`` (ids) and minus
    edges no passenger car may use. Returns (edges in network order, notes); ValueError if an
    edge id of ``selection.edge_ids`` is not in the network or nothing is selected."""
    notes = []
    if selection.edge_ids is not None:
        unknown = [i for i in selection.edge_ids if not net.hasEdge(i)]
        if unknown:
            raise ValueError(f"edge(s) not in the network: {_listed(unknown)}")
        candidates = [net.getEdge(i) for i in dict.fromkeys(selection.edge_ids)]
    else:
        candidates = net.getEdges()
    chosen, no_cars, excluded = [], [], []
    for edge in candidates:
        if edge.isSpecial() or not _matches(edge, selection):
            continue
        if not carriageway_lanes(edge):
            no_cars.append(edge.getID())
        elif edge.getID() in exclude:
            excluded.append(edge.getID())
        else:
            chosen.append(edge)
    if no_cars:
        notes.append(
            f"left out {len(no_cars)} edge(s) no passenger car may use (bus-only, "
            f"footway, cycleway): {_listed(no_cars)}"
        )
    if excluded:
        notes.append(f"left out {len(excluded)} edge(s) buses use: {_listed(excluded)}")
    if selection.streets:
        names = {e.getName() for e in net.getEdges() if e.getName()}
        unknown = [name for name in selection.streets if name not in names]
        if unknown:
            raise ValueError(
                f"no edge is named {', '.join(map(repr, unknown))}: "
                + (
                    f"street names include {_listed(sorted(names))}"
                    if names
                    else "the network has no street names (netconvert keeps them with "
                    "--output.street-names)"
                )
            )
    if not chosen:
        raise ValueError(
            "no edge of the network matches the selection"
            + (f" ({notes[-1]})" if notes else "")
            + f"; {_what_the_network_has(candidates, selection)}"
        )
    return chosen, notes


def _what_the_network_has(edges, selection) -> str:
    """For a selection that matched nothing: per criterion given, how many of ``edges`` meet
    it and what the network has, so the user can widen the filter."""
    edges = [e for e in edges if not e.isSpecial()]
    parts = []

    def meets(criterion):
        alone = StreetFilter(**{criterion: getattr(selection, criterion)})
        return sum(_matches(e, alone) for e in edges)

    if selection.max_speed_kmh is not None:
        limits = [e.getSpeed() * 3.6 for e in edges]
        parts.append(
            f"--max-speed-kmh {selection.max_speed_kmh:g}: {meets('max_speed_kmh')} of "
            f"{len(edges)} edges (limits {min(limits):.4g}-{max(limits):.4g} km/h)"
        )
    if selection.max_lanes is not None:
        lanes = [len(carriageway_lanes(e)) for e in edges]
        parts.append(
            f"--max-lanes {selection.max_lanes}: {meets('max_lanes')} of {len(edges)} edges "
            f"(carriageway lanes {min(lanes)}-{max(lanes)})"
        )
    if selection.road_types:
        types = sorted({e.getType() for e in edges if e.getType()})
        parts.append(
            f"--road-type: {meets('road_types')} of {len(edges)} edges (road types: "
            + (_listed(types) if types else "none: the network has no edge types")
            + ")"
        )
    if selection.zone is not None:
        parts.append(f"zone: {meets('zone')} of {len(edges)} edges wholly inside")
    if selection.streets:
        parts.append(f"--street: {meets('streets')} of {len(edges)} edges")
    return "; ".join(parts) if parts else f"{len(edges)} edges looked at"


def _matches(edge, selection):
    if selection.streets and edge.getName() not in selection.streets:
        return False
    if selection.road_types and edge.getType() not in selection.road_types:
        return False
    if (
        selection.max_speed_kmh is not None
        and edge.getSpeed() * 3.6 > selection.max_speed_kmh + SPEED_LIMIT_TOLERANCE_KMH
    ):
        return False
    if selection.max_lanes is not None and len(carriageway_lanes(edge)) > selection.max_lanes:
        return False
    if selection.zone is not None and not all(
        point_in_polygon(x, y, selection.zone) for x, y, *_ in edge.getShape()
    ):
        return False
    return True


# --- chains ------------------------------------------------------------------------------


def street_chains(edges: Iterable[sumolib.net.edge.Edge]) -> list[list]:
    """The chains of ``edges`` (sumolib edges): maximal runs of edges of one street, each
    continuing the one before (its to-node is the next one's from-node, with a connection,
    not a U-turn), where neither has another candidate; a fork or a merge ends the run.

    Returns the chains (lists of edges in driving order), sorted by street name and first
    edge id, ids without a leading ``-`` first (OpenStreetMap imports mark the reverse
    direction of a way with it); a closed ring starts at its smallest edge id.
    """
    selected = {e.getID(): e for e in edges}

    def candidates(edge, forward):
        node = edge.getToNode() if forward else edge.getFromNode()
        nexts = node.getOutgoing() if forward else node.getIncoming()
        found = []
        for other in nexts:
            if other.getID() not in selected or other is edge or other.getName() != edge.getName():
                continue
            first, second = (edge, other) if forward else (other, edge)
            if first.getFromNode() is second.getToNode() or not first.getConnections(second):
                continue  # a U-turn onto the opposite direction is not a continuation
            found.append(other)
        return found

    following = {}
    for edge in selected.values():
        after = candidates(edge, True)
        if len(after) == 1 and len(candidates(after[0], False)) == 1:
            following[edge.getID()] = after[0]
    has_previous = {e.getID() for e in following.values()}
    chains, seen = [], set()
    starts = [i for i in sorted(selected) if i not in has_previous]
    for start in starts + sorted(selected):  # what is left after the starts are rings
        if start in seen:
            continue
        chain, edge = [], selected[start]
        while edge is not None and edge.getID() not in seen:
            chain.append(edge)
            seen.add(edge.getID())
            edge = following.get(edge.getID())
        chains.append(chain)
    return sorted(
        chains, key=lambda c: (c[0].getName(), c[0].getID().startswith("-"), c[0].getID())
    )


def plain_nodes(chains: Iterable[Sequence[sumolib.net.edge.Edge]]) -> frozenset:
    """Nodes a chain runs on through with nothing else meeting there (no other street, no
    pedestrian crossing) and turning by at most :data:`PLAIN_NODE_MAX_TURN_DEG`: geometry
    nodes of an OpenStreetMap way, where a hump needs no clearance. A sharper bend keeps its
    clearance, as a junction does."""
    plain = set()
    for chain in chains:
        for edge, following in zip(chain, chain[1:]):
            node = edge.getToNode()
            own = {edge, following, *opposite_edges(edge), *opposite_edges(following)}
            others = [
                e
                for e in node.getIncoming() + node.getOutgoing()
                if e not in own and (not e.isSpecial() or e.getFunction() == "crossing")
            ]
            if not others and _turn_deg(edge, following) <= PLAIN_NODE_MAX_TURN_DEG:
                plain.add(node.getID())
    return frozenset(plain)


def _turn_deg(edge, following):
    """Change of heading [degrees, 0-180] from the end of ``edge`` to the start of
    ``following``, from their shapes."""
    (x0, y0), (x1, y1) = (p[:2] for p in edge.getShape()[-2:])
    (x2, y2), (x3, y3) = (p[:2] for p in following.getShape()[:2])
    turn = math.degrees(math.atan2(y3 - y2, x3 - x2) - math.atan2(y1 - y0, x1 - x0))
    return abs((turn + 180.0) % 360.0 - 180.0)


# --- spacing from a V85 target -----------------------------------------------------------


def v85_between_humps_kmh(
    profile: Profile,
    spacing_m: float,
    speed_limit_kmh: float,
    model: DriverModel | None = None,
) -> float:
    """Predicted V85 [km/h] of cars midway between humps ``spacing_m`` [m] apart on a street
    with limit ``speed_limit_kmh`` [km/h]: :func:`humpsim.drivers.v85_between_humps_kmh`
    with SUMO's default speed-factor spread (:data:`SPEED_FACTOR_SD`)."""
    from humpsim import drivers  # here: the ride solver it loads is not needed to read nets

    return drivers.v85_between_humps_kmh(
        profile, spacing_m, speed_limit_kmh, model, speed_factor_sd=SPEED_FACTOR_SD
    )


class HumpsNotNeeded(ValueError):
    """A V85 target drivers keep to on the street without humps (:func:`spacing_for_v85_m`)."""


MIN_SPACING_M = 20.0
"""Spacing [m] below which ``humpsim place`` places no humps: the lower end of UK guidance,
"road humps should be spaced at between 20 metres and 150 metres apart" (Bath & North East
Somerset Council, Traffic schemes: a general guide, "Spacing Between Humps"). Closer humps
are crossed as one long, uneven hump, not a series drivers slow for one after another."""

PRACTICAL_SPACING_M = 61.0
"""Spacing [m] below which ``humpsim place`` warns: 200 ft, the shortest interval of US
practice (City of Eugene, OR: speed humps "installed at intervals ranging from 200' to 500'
apart"; Valencia County, NM, code section 70.02: "roughly 250 to 750 feet apart"). UK
guidance goes down to :data:`MIN_SPACING_M`."""


def spacing_problem(spacing_m: float) -> tuple[str, str] | None:
    """``("refused" | "warning", text)`` for a hump spacing [m] below :data:`MIN_SPACING_M`
    or :data:`PRACTICAL_SPACING_M`, else None."""
    if spacing_m < MIN_SPACING_M:
        return "refused", (
            f"humps {spacing_m:.1f} m apart are closer than the {MIN_SPACING_M:g} m UK guidance "
            f"allows (20-150 m); choose a harsher design or a higher V85 target"
        )
    if spacing_m < PRACTICAL_SPACING_M:
        return "warning", (
            f"humps {spacing_m:.1f} m apart: closer than the {PRACTICAL_SPACING_M:g} m "
            f"(200 ft) US practice starts at (UK guidance allows 20-150 m)"
        )
    return None


def spacing_for_v85_m(
    profile: Profile,
    target_v85_kmh: float,
    speed_limit_kmh: float,
    max_spacing_m: float = 2000.0,
    model: DriverModel | None = None,
) -> float:
    """The spacing [m] whose :func:`v85_between_humps_kmh` is ``target_v85_kmh`` [km/h].

    Raises ValueError if the target is below the V85 with humps back to back (the hump design
    is too gentle), :class:`HumpsNotNeeded` if no spacing up to ``max_spacing_m`` [m] lets
    drivers reach it (drivers stay below it anyway).
    """
    from scipy.optimize import brentq

    def excess(spacing_m):
        return v85_between_humps_kmh(profile, spacing_m, speed_limit_kmh, model) - target_v85_kmh

    low_m = profile.length_m
    if excess(low_m) > 0:
        raise ValueError(
            f"--target-v85-kmh {target_v85_kmh:g}: even humps back to back give a "
            f"V85 of {v85_between_humps_kmh(profile, low_m, speed_limit_kmh, model):.1f} "
            f"km/h on a {speed_limit_kmh:.0f} km/h street; choose a harsher design"
        )
    if excess(max_spacing_m) < 0:
        raise HumpsNotNeeded(
            f"--target-v85-kmh {target_v85_kmh:g}: drivers stay below {target_v85_kmh:g} "
            f"km/h without humps on a "
            f"{speed_limit_kmh:.0f} km/h street at any spacing up to "
            f"{max_spacing_m:g} m (V85 "
            f"{v85_between_humps_kmh(profile, max_spacing_m, speed_limit_kmh, model):.1f} "
            f"km/h); no humps needed for it"
        )
    return float(brentq(excess, low_m, max_spacing_m, xtol=0.01))


# --- placing -----------------------------------------------------------------------------


def keep_clear_of_stops(
    bus_stops: Iterable[tuple[str, float, float, str]], clearance_m: float
) -> dict:
    """Per edge id, the stretches ``(start, end, what)`` [m] of lane position a hump keeps
    clear of: each bus stop widened by ``clearance_m`` [m] on both sides."""
    stretches = {}
    for edge_id, start_m, end_m, stop_id in bus_stops:
        stretches.setdefault(edge_id, []).append(
            (start_m - clearance_m, end_m + clearance_m, f"bus stop {stop_id!r}")
        )
    return stretches


def place_streets(
    net: sumolib.net.Net,
    chains: Sequence[Sequence[sumolib.net.edge.Edge]],
    profile: Profile,
    spacing_m: float | None = None,
    target_v85_kmh: float | None = None,
    offset_m: float | None = None,
    clearance_m: float = DEFAULT_CLEARANCE_M,
    keep_clear: Mapping[str, Sequence[tuple[float, float, str]]] | None = None,
    id_prefix: str = "h",
    model: DriverModel | None = None,
) -> AreaReport:
    """Humps along every chain, both directions of a two-way street as one hump each.

    A chain whose every edge has exactly one opposite edge, the opposites forming another of
    the ``chains``, is placed once with ``both_directions`` (one POI per physical hump); the
    opposite chain gets its own summary row. Other chains are placed on their own. Ids run
    ``<id_prefix>1``, ... over the whole area. Junctions and pedestrian crossings are kept
    ``clearance_m`` [m] clear of, geometry nodes (:func:`plain_nodes`) not.

    Parameters
    ----------
    net : sumolib.net.Net
        Read with internal lanes (:func:`humpsim.traffic.humps.load_net`).
    chains : list of list of sumolib edges
        From :func:`street_chains`.
    profile : humpsim.profiles.Profile
    spacing_m : float, optional
        Nominal spacing [m]; or give ``target_v85_kmh`` [km/h] to choose it per chain from its
        speed limit (:func:`spacing_for_v85_m`).
    offset_m, clearance_m, keep_clear, id_prefix
        As in :func:`humpsim.traffic.humps.place_humps`.
    """
    if (spacing_m is None) == (target_v85_kmh is None):
        raise ValueError("give either a spacing or a V85 target")
    check_id_prefix(id_prefix)
    plain = plain_nodes(chains)
    by_edges = {tuple(e.getID() for e in chain): chain for chain in chains}
    humps, notes, rows, done = [], [], [], set()
    for chain in chains:
        key = tuple(e.getID() for e in chain)
        if key in done:
            continue
        reverse = _opposite_chain(chain, by_edges)
        limit_kmh = max(e.getSpeed() for e in chain) * 3.6
        street = street_label(chain)
        spacing, v85 = spacing_m, None
        if target_v85_kmh is not None:
            try:
                spacing = spacing_for_v85_m(profile, target_v85_kmh, limit_kmh, model=model)
            except HumpsNotNeeded as reason:
                skipped = str(reason).split(": ", 1)[1]
                notes.append(f"{street}, {_direction(chain)}: not humped: {skipped}")
                spacing = None
            else:
                v85 = v85_between_humps_kmh(profile, spacing, limit_kmh, model)
                problem = spacing_problem(spacing)
                if problem is not None:
                    kind, text = problem
                    notes.append(
                        f"{street}, {_direction(chain)}: "
                        + ("not humped: " if kind == "refused" else "")
                        + f"for a V85 of {target_v85_kmh:g} km/h {text}"
                    )
                    if kind == "refused":
                        spacing, v85 = None, None
        if spacing is None:  # skipped: a row of 0 humps says so in the table
            done.add(key)
            rows.append(_row(net, street, chain, [], None, None))
            if reverse is not None:
                done.add(tuple(e.getID() for e in reverse))
                rows.append(_row(net, street, reverse, [], None, None))
            continue
        placed = place_humps(
            net,
            list(key),
            spacing,
            profile,
            offset_m=offset_m,
            both_directions=reverse is not None,
            clearance_m=clearance_m,
            id_prefix=id_prefix,
            number_from=sum(h.reverse_of is None for h in humps) + 1,
            plain_nodes=plain,
            keep_clear=keep_clear,
        )
        notes += [f"{street}, {_direction(chain)}: {note}" for note in placed.notes]
        humps += placed.humps
        forward = [h for h in placed.humps if h.reverse_of is None]
        rows.append(_row(net, street, chain, forward, spacing, v85))
        done.add(key)
        if reverse is not None:
            done.add(tuple(e.getID() for e in reverse))
            backward = [h for h in placed.humps if h.reverse_of is not None]
            rows.append(_row(net, street, reverse, backward, spacing, v85))
    return AreaReport(tuple(humps), tuple(notes), tuple(rows))


def _opposite_chain(chain, by_edges):
    """The chain of ``by_edges`` running the other way over the same stretch, or None."""
    opposites = []
    for edge in reversed(chain):
        found = opposite_edges(edge)
        if len(found) != 1:
            return None
        opposites.append(found[0].getID())
    return by_edges.get(tuple(opposites))


def street_label(chain: Sequence[sumolib.net.edge.Edge]) -> str:
    """How tables name the street of ``chain`` (edges in driving order): the edges' ``name``,
    or for unnamed edges :data:`UNNAMED` with the ids of the junctions the chain runs between
    ("(unnamed) 1 - 33"), which netedit finds; the opposite direction of a two-way street is
    named after the direction seen first."""
    first, last = chain[0].getFromNode().getID(), chain[-1].getToNode().getID()
    return chain[0].getName() or f"{UNNAMED} {first} - {last}"


def _direction(chain):
    return f"{chain[0].getFromNode().getID()} -> {chain[-1].getToNode().getID()}"


def _row(net, street, chain, humps: list[Hump], spacing_m, v85):
    ids = [e.getID() for e in chain]
    starts = chain_starts_m(net, ids)
    length_m = starts[ids[-1]] + chain[-1].getLength()
    along = sorted(starts[h.edge_id] + h.pos_m for h in humps)
    gaps = [b - a for a, b in zip(along, along[1:])]
    return StreetRow(
        street,
        _direction(chain),
        tuple(ids),
        length_m,
        len(humps),
        sum(gaps) / len(gaps) if gaps else None,
        spacing_m,
        v85,
    )


def place_command(
    net_path: str | Path,
    out_path: str | Path,
    profile: Profile,
    *,
    edges: Sequence[str] | None = None,
    selection: StreetFilter | None = None,
    spacing_m: float | None = None,
    target_v85_kmh: float | None = None,
    offset_m: float | None = None,
    both_directions: bool = False,
    clearance_m: float = DEFAULT_CLEARANCE_M,
    id_prefix: str = "h",
    zone_poly: str | None = None,
    bus_stop_files: Iterable[str | Path] = (),
    bus_route_files: Iterable[str | Path] = (),
    avoid_bus_routes: bool = False,
    model: DriverModel | None = None,
) -> AreaReport:
    """``humpsim place``: humps along one chain (``edges``, in driving order) or along every
    street of a ``selection`` (:class:`StreetFilter`), written to one hump file.

    ``both_directions`` with ``edges`` serves the opposite edges with the same humps; with a
    selection it adds the opposite edges of the selected ones (two-way streets are then paired
    by :func:`place_streets`). ``zone_poly`` (``FILE[:ID]``, :func:`read_zone`) replaces the
    selection's zone. Bus stops of ``bus_stop_files`` are kept ``clearance_m`` clear
    of; ``avoid_bus_routes`` leaves out edges with a bus lane, with a stop or on a route of
    ``bus_route_files`` (selection only). Nothing is written if anything fails.

    Raises
    ------
    HumpFileError, ValueError
        One line per problem, naming the file, option or value.
    """
    if (edges is None) == (selection is None):
        raise ValueError("give either a chain of edges (--edges) or a selection of streets")
    check_id_prefix(id_prefix)
    spacing_notes = []
    if spacing_m is not None and (problem := spacing_problem(spacing_m)) is not None:
        kind, text = problem
        if kind == "refused":
            raise ValueError(f"--spacing-m {spacing_m:g}: {text.split(' (', 1)[0]}")
        spacing_notes.append(f"--spacing-m {spacing_m:g}: {text}")
    net = load_net(net_path)
    stops = [stop for path in bus_stop_files for stop in read_bus_stops(path, net)]
    keep_clear = keep_clear_of_stops(stops, clearance_m)
    if edges is not None:
        if avoid_bus_routes:
            raise ValueError(
                "--avoid-bus-routes selects streets; with --edges the chain is "
                "yours (leave out the bus edges yourself)"
            )
        report = _place_chain(
            net,
            list(edges),
            profile,
            spacing_m,
            target_v85_kmh,
            offset_m,
            both_directions,
            clearance_m,
            keep_clear,
            id_prefix,
            model,
        )
    else:
        if zone_poly is not None:
            # no edges, so a selection (checked above)
            selection = dataclasses.replace(
                cast(StreetFilter, selection), zone=read_zone(zone_poly, net)
            )
        avoid = frozenset()
        if avoid_bus_routes:
            routes = set().union(*(read_route_edges(p) for p in bus_route_files))
            avoid = frozenset(bus_edges(net, stops, routes))
        chosen, notes = select_edges(net, selection, exclude=avoid)
        if both_directions:
            extra = [
                o
                for e in chosen
                for o in opposite_edges(e)
                if o not in chosen and o.getID() not in avoid
            ]
            chosen += list(dict.fromkeys(extra))
        report = place_streets(
            net,
            street_chains(chosen),
            profile,
            spacing_m,
            target_v85_kmh,
            offset_m,
            clearance_m,
            keep_clear,
            id_prefix,
            model,
        )
        if not report.humps and report.rows:
            unplaced = [note for note in report.notes if ": not humped: " in note]
            raise ValueError(
                f"no street of the selection was humped ({len(unplaced)} street "
                f"direction(s) not humped), e.g. {unplaced[0] if unplaced else report.notes}"
            )
        report = AreaReport(report.humps, tuple(notes) + report.notes, report.rows)
    report = AreaReport(report.humps, tuple(spacing_notes) + report.notes, report.rows)
    write_humps(report.humps, out_path)
    return report


def _place_chain(
    net,
    edge_ids,
    profile,
    spacing_m,
    target_v85_kmh,
    offset_m,
    both_directions,
    clearance_m,
    keep_clear,
    id_prefix,
    model=None,
):
    """One chain given by the user, as :func:`place_streets` reports a street."""
    chain = edge_chain(net, edge_ids, both_directions)
    v85 = None
    notes = []
    if target_v85_kmh is not None:
        limit_kmh = max(e.getSpeed() for e in chain) * 3.6
        spacing_m = spacing_for_v85_m(profile, target_v85_kmh, limit_kmh, model=model)
        v85 = v85_between_humps_kmh(profile, spacing_m, limit_kmh, model)
        problem = spacing_problem(spacing_m)
        if problem is not None:
            kind, text = problem
            if kind == "refused":
                raise ValueError(f"--target-v85-kmh {target_v85_kmh:g}: {text}")
            notes.append(f"--target-v85-kmh {target_v85_kmh:g}: {text}")
    placed = place_humps(
        net,
        edge_ids,
        spacing_m,
        profile,
        offset_m=offset_m,
        both_directions=both_directions,
        clearance_m=clearance_m,
        id_prefix=id_prefix,
        plain_nodes=plain_nodes([chain]),
        keep_clear=keep_clear,
    )
    street = street_label(chain)
    rows = [
        _row(net, street, chain, [h for h in placed.humps if h.reverse_of is None], spacing_m, v85)
    ]
    if both_directions:
        reverse = [opposite_edges(e)[0] for e in reversed(chain)]
        rows.append(
            _row(
                net,
                street,
                reverse,
                [h for h in placed.humps if h.reverse_of is not None],
                spacing_m,
                v85,
            )
        )
    return AreaReport(placed.humps, tuple(notes) + tuple(placed.notes), tuple(rows))
