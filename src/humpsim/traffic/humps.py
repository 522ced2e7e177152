"""Speed humps declared as SUMO POIs: read, validate, write, place along a street, check.

A hump file is a SUMO additional file, so sumo loads it, sumo-gui draws it and netedit can
place and move the humps ("POI Lane")::

    <additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
                xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
        <poi id="h1" type="speed_hump" lane="E3_0" pos="120.000" color="yellow">
            <param key="profile" value="sinusoidal"/>
            <param key="height_m" value="0.1"/>
            <param key="length_m" value="3.7"/>
            <param key="both_directions" value="true"/>
        </poi>
    </additional>

- Only POIs of type ``speed_hump`` are humps; other POIs in the file are left alone.
- ``pos`` [m] is the lane position of the hump's leading edge, where a wheel travelling in the
  lane's direction meets it; the hump spans ``pos`` .. ``pos + length_m`` and the whole
  carriageway of the lane's edge: every lane of it that allows passenger cars
  (:func:`carriageway_lanes`). ``lane`` must be one of those lanes, not a sidewalk or a bike or
  bus lane (OpenStreetMap imports put the sidewalk on lane 0); :func:`place_humps` uses the
  rightmost one.
- ``profile``, ``height_m``, ``length_m`` and the profile's options
  (:func:`humpsim.profiles.profile_options`) are ``<param>`` children, handed to
  :func:`humpsim.profiles.make_profile`. A ``measured`` profile takes its height and length from
  ``points_csv``, a path relative to the hump file.
- ``both_directions="true"`` puts the same hump on the opposite-direction edge (the normal edge
  from this edge's to-node back to its from-node), at the mirrored position
  ``opposite lane length - pos - length_m``, so both directions cross the same stretch of road.
  Only edges with a carriageway count as opposite edges (not a footway between the same nodes).
  :func:`read_humps` resolves it into a second :class:`Hump` with id ``<id>@reverse``.

One POI per physical hump, with ``both_directions``, is the form :func:`place_humps` writes: each
hump is one marker in netedit, and moving it moves the hump for both directions, so the two
directions cannot drift apart. The reverse copy is not drawn; it always lies across the road
from the marker.

Ids: :func:`place_humps` numbers its humps ``<id_prefix>1``, ``<id_prefix>2``, ... A prefix
may not end in a digit (:func:`check_id_prefix`), so the prefix of an id is the id without
its trailing digits: files placed with different prefixes can be loaded together and their ids
cannot clash.

Reading streams the file (:func:`iter_hump_pois`): other POIs and elements are skipped without
building objects, and memory grows with the number of humps only (a few hundred bytes each),
not with the file.

Positions and lengths are metres; lane positions count from where the lane leaves its
junction (see networks/README.md). This module reads and writes files and walks the network;
it holds no physics.

References
----------
.. [1] SUMO documentation, "Shapes" (POIs bound to a lane, ``lane`` and ``pos``) and
   "Generic parameters" (``<param>``), https://sumo.dlr.de/docs/Simulation/Shapes.html
.. [2] SUMO documentation, "Vehicle Type Parameter Defaults" / "Abstract Vehicle Class"
   (``passenger``; lane permissions ``allow``/``disallow``),
   https://sumo.dlr.de/docs/Definition_of_Vehicles%2C_Vehicle_Types%2C_and_Routes.html
"""

from __future__ import annotations

import math
import os
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Collection, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple, cast
from xml.etree.ElementTree import ParseError
from xml.sax import SAXException

import sumo  # noqa: F401  before sumolib, so SUMO_HOME is the wheel's full tree
import sumolib

from humpsim.filemodes import current_umask
from humpsim.profiles import PROFILES, Measured, Profile, make_profile, profile_options

HUMP_POI_TYPE = "speed_hump"
"""The POI type that marks a speed hump in an additional file."""

REVERSE_SUFFIX = "@reverse"
"""Suffix of the id of a hump's copy on the opposite edge (``both_directions``)."""

DEFAULT_CLEARANCE_M = 20.0
"""Default distance [m] that :func:`place_humps` keeps between a hump and either end of an edge.

Design guides keep humps out of junctions and their approaches (turning and queueing vehicles,
drivers' attention on the junction). Local rules that follow the ITE recommended practice
(RP-038) ask for more, e.g. 200 ft (61 m) from four-way intersections and corners
(Simpsonville KY code of ordinances, section 70.46); 20 m is a lower bound that still fits
several humps on the 135.6 m blocks of the grid network. Pass ``clearance_m`` to follow a
stricter rule.
"""

CARRIAGEWAY_VCLASS = "passenger"
"""The SUMO vehicle class whose lanes make up the carriageway a hump spans."""

POS_DECIMALS = 3
"""Lane positions are written to 1 mm; finer is below any construction tolerance."""

_EPS_M = 1e-6  # float noise from adding decimal lengths; far below the 1 mm file resolution
_HUMP_PARAMS = ("profile", "height_m", "length_m", "both_directions")
_BAD_ID_CHARACTERS = set("|\"'&<>;,\\@")
_TRUE = ("true", "1", "yes", "on")
_FALSE = ("false", "0", "no", "off")
_ROOT_ATTRIBUTES = {
    "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
    "xsi:noNamespaceSchemaLocation": "http://sumo.dlr.de/xsd/additional_file.xsd",
}


class HumpFileError(ValueError):
    """A hump or network file that cannot be used; one line per problem in the message.

    ``problems`` holds the lines, each naming the file, the hump, the field and the value.
    """

    def __init__(self, problems):
        self.problems = tuple(problems)
        super().__init__("\n".join(self.problems))


def design_key(profile: Profile) -> str:
    """A key identifying a hump design: profile name, dimensions [m] and options.

    Unlike ``Profile.describe()`` (2 decimals, for tables) it keeps every digit given, so a
    0.075 m hump and a 0.07 m hump are different designs. E.g. ``sinusoidal h=0.1 L=3.7``.
    """
    options = "".join(
        f" {k}={_format_value(v)}" for k, v in profile.options().items() if v is not None
    )
    return (
        f"{profile.name} h={_format_value(profile.height_m)} "
        f"L={_format_value(profile.length_m)}{options}"
    )


@dataclass(frozen=True, slots=True)
class Hump:
    """A speed hump on one edge.

    Parameters
    ----------
    id : str
        The POI id; ``<id>@reverse`` for the opposite-direction copy of a ``both_directions``
        hump.
    edge_id, lane_id : str
        The edge the hump spans and the lane its position refers to.
    pos_m : float
        Lane position [m] of the leading edge, in the lane's direction of travel.
    profile : humpsim.profiles.Profile
        Shape and dimensions.
    both_directions : bool
        The file declares the hump for the opposite direction too (set on the declared hump;
        its copy is a separate Hump with ``reverse_of`` set).
    reverse_of : str or None
        For the opposite-direction copy: the id of the declared hump. Copies are derived on
        reading and are not written back.
    source : pathlib.Path or None
        The file the hump was read from (None if placed in code); not part of equality.
    """

    id: str
    edge_id: str
    lane_id: str
    pos_m: float
    profile: Profile
    both_directions: bool = False
    reverse_of: str | None = None
    source: Path | None = field(default=None, compare=False)

    @property
    def end_m(self) -> float:
        """Lane position [m] of the trailing edge, ``pos_m + length_m``."""
        return self.pos_m + self.profile.length_m

    @property
    def design(self) -> str:
        """The design key of the profile, see :func:`design_key`."""
        return design_key(self.profile)


@dataclass(frozen=True)
class PlacementReport:
    """What :func:`place_humps` placed, and what it had to move or leave out.

    Attributes
    ----------
    humps : tuple of Hump
        The placed humps in chain order, ids ``<prefix>1``, ``<prefix>2``, ...; with
        ``both_directions`` each is followed by its opposite-direction copy, exactly as
        :func:`read_humps` returns them from the written file.
    notes : tuple of str
        One line per moved or skipped hump, saying where and why.
    moved : tuple of str
        Ids of the humps shifted away from their nominal position to keep clear of a junction.
    skipped : tuple of float
        Nominal positions [m along the chain] where no hump could be placed.
    chain_length_m : float
        Length of the chain [m], edges plus the junction lanes joining them.
    """

    humps: tuple[Hump, ...]
    notes: tuple[str, ...]
    moved: tuple[str, ...]
    skipped: tuple[float, ...]
    chain_length_m: float


class HumpRow(NamedTuple):
    """One line of :func:`check_humps`: id, edge, lane, positions [m] and design key."""

    id: str
    edge: str
    lane: str
    pos_m: float
    end_m: float
    design: str


def load_net(path: str | Path) -> sumolib.net.Net:
    """Read a SUMO network with its internal (junction) lanes.

    Internal lanes give the distances through junctions that :func:`place_humps` needs.

    Raises
    ------
    HumpFileError
        Naming the file, if it is missing, is not XML, or holds no edges.
    """
    path = Path(path)
    if not path.is_file():
        raise HumpFileError([f"{path}: network file not found"])
    try:
        net = sumolib.net.readNet(str(path), withInternal=True)
    except (SAXException, ParseError, OSError, ValueError, KeyError) as error:
        raise HumpFileError([f"{path}: not a readable SUMO network ({error})"]) from None
    if not net.getEdges():
        raise HumpFileError([f"{path}: holds no edges; is it a SUMO .net.xml file?"])
    return net


def carriageway_lanes(edge: sumolib.net.edge.Edge) -> list[sumolib.net.lane.Lane]:
    """The lanes of ``edge`` that passenger cars may use (:data:`CARRIAGEWAY_VCLASS`), right
    to left; empty for a footway, a cycleway or a bus-only road. Sidewalks and bike or bus
    lanes beside the carriageway are left out."""
    return [lane for lane in edge.getLanes() if lane.allows(CARRIAGEWAY_VCLASS)]


def hump_lane(edge: sumolib.net.edge.Edge) -> sumolib.net.lane.Lane | None:
    """The lane a hump on ``edge`` refers to: the rightmost carriageway lane, or None if no
    motor car may use the edge. It is lane 0 unless a sidewalk or bike lane lies right of it."""
    lanes = carriageway_lanes(edge)
    return lanes[0] if lanes else None


def opposite_edges(edge: sumolib.net.edge.Edge) -> list[sumolib.net.edge.Edge]:
    """The normal edges with a carriageway from ``edge``'s to-node back to its from-node
    (usually one; a footway between the same nodes does not count)."""
    # a net read withInternal=True lists internal edges among a node's outgoing edges
    return [
        e
        for e in edge.getToNode().getOutgoing()
        if e.getToNode() is edge.getFromNode() and not e.isSpecial() and carriageway_lanes(e)
    ]


def check_id_prefix(prefix: str) -> str:
    """``prefix`` if humps can be numbered after it, else ValueError saying why.

    It must be non-empty, must not end in a digit (so ``<prefix><n>`` ids of different
    prefixes cannot clash: "a" + "11" and "a1" + "1" would) and may not hold characters SUMO
    refuses in ids (white space and ``|`` ``"`` ``'`` ``&`` ``<`` ``>`` ``;`` ``,`` ``\\``)
    or the ``@`` of the ``@reverse`` copies.
    """
    if not isinstance(prefix, str) or not prefix:
        raise ValueError("id prefix must not be empty")
    if prefix[-1].isdigit():
        raise ValueError(
            f"id prefix {prefix!r} ends in a digit; ids <prefix><number> of "
            f"different prefixes could then clash (add e.g. '-')"
        )
    bad = sorted({c for c in prefix if c.isspace() or c in _BAD_ID_CHARACTERS})
    if bad:
        raise ValueError(
            f"id prefix {prefix!r} holds {', '.join(map(repr, bad))}, which SUMO "
            f"ids may not contain"
        )
    return prefix


def read_humps(path: str | Path, net: sumolib.net.Net, net_name: str = "the network") -> list[Hump]:
    """Read and validate the speed humps of an additional file against a network.

    Parameters
    ----------
    path : str or pathlib.Path
        The additional file.
    net : sumolib.net.Net
        The network the humps sit on (``sumolib.net.readNet`` or :func:`load_net`).
    net_name : str
        How messages name the network, e.g. its file name.

    Returns
    -------
    list of Hump
        In file order; a ``both_directions`` hump is followed by its copy ``<id>@reverse``.

    Raises
    ------
    HumpFileError
        Listing every problem found, one per line, each naming the file, the hump, the field
        and the value: unreadable or malformed XML (with the line), missing id, lane or pos,
        internal or unknown lane, a lane passenger cars may not use (a sidewalk), pos not a
        number, outside the lane or the hump running past its end, unknown profile or option,
        missing or non-physical dimensions, no opposite edge for ``both_directions``,
        duplicate ids, humps overlapping on one edge.
    """
    return read_hump_files([path], net, net_name)


def read_hump_files(
    paths: Iterable[str | Path], net: sumolib.net.Net, net_name: str = "the network"
) -> list[Hump]:
    """The humps of several additional files loaded together (as ``sumo -a a.xml,b.xml``):
    each file validated as by :func:`read_humps`, and ids unique and humps apart across all."""
    problems: list[str] = []
    humps: list[Hump] = []
    profiles: dict = {}  # one Profile per distinct design: 10^5 humps share a handful
    for path in map(Path, paths):
        for index, attributes, params in iter_hump_pois(path):
            humps += _read_poi(attributes, params, index, path, net, net_name, problems, profiles)
    problems += _duplicate_problems(humps)
    problems += _overlap_problems(humps)
    if problems:
        raise HumpFileError(problems)
    return humps


def iter_hump_pois(
    path: str | Path,
) -> Iterator[tuple[int, dict[str, str], list[tuple[str | None, str | None]]]]:
    """Stream the ``speed_hump`` POIs of an additional file: ``(index, attributes, params)``
    per hump, ``index`` counting every POI from 1, ``params`` a list of (key, value).

    The file is parsed incrementally and each top-level element is dropped once read, so
    memory stays bounded whatever the number of other POIs, polygons or detectors.

    Raises
    ------
    HumpFileError
        Naming the file (and line) if it is missing, unreadable, malformed or not an
        ``<additional>`` file.
    """
    depth, index = 0, 0
    root: Any = None  # the root element, set by the first start event before any end
    try:
        for event, element in ET.iterparse(str(path), events=("start", "end")):
            if event == "start":
                depth += 1
                if depth == 1:
                    root = element
                    if element.tag != "additional":
                        raise HumpFileError(
                            [f"{path}: root element is <{element.tag}>, expected <additional>"]
                        )
                continue
            depth -= 1
            if depth != 1:
                continue
            if element.tag == "poi":
                index += 1
                if element.get("type") == HUMP_POI_TYPE:
                    yield (
                        index,
                        dict(element.attrib),
                        [
                            (child.get("key"), child.get("value"))
                            for child in element
                            if child.tag == "param"
                        ],
                    )
            root.clear()  # done with this top-level element
    except FileNotFoundError:
        raise HumpFileError([f"{path}: hump file not found"]) from None
    except IsADirectoryError:
        raise HumpFileError([f"{path}: is a directory, not a hump file"]) from None
    except OSError as error:
        raise HumpFileError([f"{path}: cannot read ({error.strerror})"]) from None
    except ParseError as error:
        line, column = error.position
        raise HumpFileError(
            [f"{path}: line {line}, column {column}: malformed XML ({str(error).split(':')[0]})"]
        ) from None


def write_humps(humps: Iterable[Hump], path: str | Path) -> None:
    """Write humps as a SUMO additional file, atomically (a reader never sees half a file).

    Positions are written to 1 mm (:data:`POS_DECIMALS`), dimensions and options with every
    digit, so the file reads back to the same humps. Opposite-direction copies
    (``reverse_of`` set) are not written: the declared hump's ``both_directions`` param makes
    :func:`read_humps` derive them again. A measured profile's ``points_csv`` is written
    relative to the file's folder, where reading looks for it. The XML is built with
    ElementTree, which escapes every value (quotes, ``<``, ``&``, line breaks), so no id or
    option can add attributes or elements.

    Parameters
    ----------
    humps : iterable of Hump
    path : str or pathlib.Path
        The additional file to write (replaced if it exists).
    """
    path = Path(path)
    humps = list(humps)
    declared = {h.id for h in humps if h.reverse_of is None}
    orphans = [h.id for h in humps if h.reverse_of is not None and h.reverse_of not in declared]
    if orphans:
        raise ValueError(
            f"opposite-direction copies without their declared hump: {', '.join(orphans)}"
        )
    root = ET.Element("additional", _ROOT_ATTRIBUTES)
    for hump in humps:
        if hump.reverse_of is None:
            root.append(_poi_element(hump, path.parent))
    ET.indent(root, space="    ")
    _write_atomically(
        path,
        '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n",
    )


def place_humps(
    net: sumolib.net.Net,
    edges: str | Sequence[str],
    spacing_m: float,
    profile: Profile,
    offset_m: float | None = None,
    both_directions: bool = False,
    clearance_m: float = DEFAULT_CLEARANCE_M,
    id_prefix: str = "h",
    *,
    number_from: int = 1,
    plain_nodes: Collection[str] = frozenset(),
    keep_clear: Mapping[str, Sequence[tuple[float, float, str]]] | None = None,
) -> PlacementReport:
    """Place humps at a regular spacing along a chain of edges, clear of the junctions.

    Distances are measured along the chain on the ground: each edge's lane length plus the
    junction lane joining it to the next edge (the shortest one where lanes differ), so a
    spacing of 100 m is 100 m of road. Nominal leading edges lie at ``offset_m``,
    ``offset_m + spacing_m``, ... from the start of the chain's first edge. A hump must keep
    ``clearance_m`` from both ends of its edge; one that would not is shifted to the nearest
    allowed position on the same edge, and skipped if the edge has none, if its nominal position
    is inside a junction, if no passenger car may use the edge (a bus-only road), or if the
    shift would make it overlap the previous hump. Humps sit on the rightmost carriageway lane
    (:func:`hump_lane`), never on a sidewalk.

    Parameters
    ----------
    net : sumolib.net.Net
        Read with internal lanes (:func:`load_net`), for the lengths through junctions.
    edges : sequence of str, or str
        Edge ids in driving order (a string is split on whitespace, like SUMO's ``edges``);
        each edge's to-node must be the next edge's from-node, with a connection between them.
    spacing_m : float
        Distance [m] between the leading edges of consecutive humps, at least the hump length.
    profile : humpsim.profiles.Profile
        The design of every hump (:func:`humpsim.profiles.make_profile`).
    offset_m : float, optional
        Chain distance [m] of the first nominal hump; default half a spacing.
    both_directions : bool
        Declare each hump for the opposite direction too (one POI per hump, see the module
        notes); the clearance then also holds on the opposite edge.
    clearance_m : float
        Distance [m] kept from either end of an edge, :data:`DEFAULT_CLEARANCE_M`.
    id_prefix : str
        Ids are ``<id_prefix><number_from>``, ``<id_prefix><number_from + 1>``, ... in chain
        order (:func:`check_id_prefix`).
    number_from : int
        Number of the first hump, so that several chains can share a prefix.
    plain_nodes : collection of str
        Node ids that need no clearance: the chain just runs on through them (a geometry node
        of an OpenStreetMap way) and nothing else meets there. Default: none, every node is
        kept clear of.
    keep_clear : mapping of str to sequence of (float, float, str), optional
        Per edge id, stretches ``(start_m, end_m, what)`` of lane position [m] that no hump may
        overlap (a bus stop with its clearance); with ``both_directions`` those of the
        opposite edge hold for the mirrored hump too.

    Returns
    -------
    PlacementReport
        The humps (on the rightmost carriageway lane of each edge, positions rounded to 1 mm)
        and notes on moved and skipped ones.

    Raises
    ------
    ValueError
        If the chain is not a connected path of normal edges, a number is out of range, or
        (with ``both_directions``) an edge has no single opposite edge.
    """
    if isinstance(edges, str):
        edges = edges.split()
    check_id_prefix(id_prefix)
    length_m = profile.length_m
    offset_m = spacing_m / 2 if offset_m is None else offset_m
    for name, value, low in (
        ("spacing_m", spacing_m, length_m),
        ("offset_m", offset_m, 0.0),
        ("clearance_m", clearance_m, 0.0),
    ):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= low):
            raise ValueError(
                f"{name} must be a number of metres of at least {low:g}, got {value!r}"
            )
    chain = edge_chain(net, edges, both_directions)
    starts_m = _chain_starts_m(net, chain)
    chain_length_m = starts_m[-1] + chain[-1].getLength()
    where = _Surroundings(frozenset(plain_nodes), keep_clear or {}, clearance_m)

    humps: list[Hump] = []
    notes, moved, skipped = [], [], []
    nominal_m = offset_m
    while nominal_m < chain_length_m:
        hump_id = f"{id_prefix}{sum(h.reverse_of is None for h in humps) + number_from}"
        placed = _place_one(
            chain, starts_m, nominal_m, profile, both_directions, where, hump_id, humps, notes
        )
        if placed is None:
            skipped.append(nominal_m)
        else:
            hump, shifted = placed
            humps.append(hump)
            if both_directions:
                humps.append(_reverse_hump(hump, opposite_edges(net.getEdge(hump.edge_id))[0]))
            if shifted:
                moved.append(hump.id)
        nominal_m += spacing_m
    return PlacementReport(tuple(humps), tuple(notes), tuple(moved), tuple(skipped), chain_length_m)


def check_humps(paths: str | Path | Iterable[str | Path], net_path: str | Path) -> list[HumpRow]:
    """Read a network and one or more hump files (checked as loaded together: ids unique and
    humps apart across files) and validate them; one row per hump.

    Raises
    ------
    HumpFileError
        For an unusable network or any problem in the hump files (see :func:`read_humps`).
    """
    paths = [paths] if isinstance(paths, (str, os.PathLike)) else list(paths)
    net = load_net(net_path)
    return [
        HumpRow(h.id, h.edge_id, h.lane_id, h.pos_m, h.end_m, h.design)
        for h in read_hump_files(paths, net, net_name=Path(net_path).name)
    ]


def place_command(
    net_path: str | Path,
    edges: str | Sequence[str],
    spacing_m: float,
    profile_name: str,
    height_m: float,
    length_m: float,
    profile_options: dict,
    offset_m: float | None,
    both_directions: bool,
    out_path: str | Path,
    clearance_m: float = DEFAULT_CLEARANCE_M,
    id_prefix: str = "h",
) -> PlacementReport:
    """``humpsim place``: build the profile, place humps along ``edges``, write ``out_path``.

    Option values may be strings as typed on a command line; they are converted as in hump
    files. Arguments are as in :func:`place_humps` and :func:`humpsim.profiles.make_profile`.

    Raises
    ------
    HumpFileError
        For an unusable network.
    ValueError
        For a bad profile, option or chain.
    """
    net = load_net(net_path)
    options, problems = _convert_options(profile_name, dict(profile_options or {}), Path.cwd())
    if problems:
        raise ValueError("; ".join(problems))
    profile = make_profile(profile_name, height_m, length_m, **options)
    report = place_humps(
        net,
        edges,
        spacing_m,
        profile,
        offset_m=offset_m,
        both_directions=both_directions,
        clearance_m=clearance_m,
        id_prefix=id_prefix,
    )
    write_humps(report.humps, out_path)
    return report


def check_command(
    net_path: str | Path, humps_paths: str | Path | Iterable[str | Path]
) -> list[dict]:
    """``humpsim check``: the rows of :func:`check_humps` as dicts (keys as in :class:`HumpRow`);
    ``humps_paths`` one file or several loaded together."""
    return [row._asdict() for row in check_humps(humps_paths, net_path)]


# --- reading -----------------------------------------------------------------------------


def _read_poi(attributes, param_list, index, path, net, net_name, problems, profiles) -> list[Hump]:
    """The hump (and its opposite copy) of one POI; appends any problems and returns [].
    ``profiles`` caches the profile of each distinct set of params."""
    hump_id = attributes.get("id")
    label = f"hump {hump_id!r}" if hump_id else f"speed_hump POI number {index}"
    before = len(problems)

    def problem(message):
        problems.append(f"{path}: {label}: {message}")

    if not hump_id:
        problem("attribute 'id' is missing")
    params = {}
    for key, value in param_list:
        if not key or value is None:
            problem(f"a <param> needs key and value, got key={key!r} value={value!r}")
        elif key in params:
            problem(f"param {key!r} is given twice")
        else:
            params[key] = value

    design = (
        path.parent,
        tuple(sorted((k, v) for k, v in params.items() if k != "both_directions")),
    )
    profile = profiles.get(design)
    if profile is None:
        profile = _read_profile(params, path.parent, problem)
        if profile is not None:
            profiles[design] = profile
    both = _read_bool(params.get("both_directions", "false"), "both_directions", problem)
    lane = _read_lane(attributes.get("lane"), net, net_name, problem)
    pos_m = _read_number(attributes.get("pos"), "attribute 'pos'", problem)
    if lane is not None and pos_m is not None:
        _check_span(lane, pos_m, profile, "", problem)
    if len(problems) > before:
        return []

    hump = Hump(
        hump_id,
        lane.getEdge().getID(),
        lane.getID(),
        pos_m,
        profile,
        both_directions=both,
        source=path,
    )
    if not both:
        return [hump]
    opposite = opposite_edges(lane.getEdge())
    if len(opposite) != 1:
        found = ", ".join(repr(e.getID()) for e in opposite) or "none"
        problem(
            f"both_directions: edge {hump.edge_id!r} needs exactly one opposite-direction "
            f"edge in {net_name}, found {found}"
        )
        return []
    reverse = _reverse_hump(hump, opposite[0])
    if not _check_span(
        hump_lane(opposite[0]), reverse.pos_m, profile, "both_directions: mirrored ", problem
    ):
        return []
    return [hump, reverse]


def _read_profile(params, base_dir, problem):
    """The profile of a POI's params, or None after reporting why not."""
    name = params.get("profile")
    if name is None:
        problem("param 'profile' is missing")
        return None
    dims = {}
    for key in ("height_m", "length_m"):
        if key in params:
            if name == Measured.name:
                problem(
                    f"param {key!r} is not used by profile 'measured' "
                    f"(it comes from points_csv); remove it"
                )
                return None
            dims[key] = _read_number(params[key], f"param {key!r}", problem)
            if dims[key] is None:
                return None
    options = {k: v for k, v in params.items() if k not in _HUMP_PARAMS}
    options, option_problems = _convert_options(name, options, base_dir)
    for message in option_problems:
        problem(message)
    if option_problems:
        return None
    try:
        return make_profile(name, dims.get("height_m"), dims.get("length_m"), **options)
    except ValueError as error:
        problem(str(error))
        return None


def _convert_options(name, options, base_dir):
    """Profile options from strings to their types: numbers unless the default is a string.

    Unknown names pass through unchanged so that make_profile reports them. A relative
    ``points_csv`` is resolved against ``base_dir``. Returns (options, problems).
    """
    defaults = profile_options(name) if name in PROFILES else {}
    converted, problems = {}, []
    for key, value in options.items():
        if key in defaults and isinstance(value, str) and not isinstance(defaults[key], str):
            number = _to_float(value)
            if number is None:
                problems.append(f"param {key!r} is not a number: {value!r}")
                continue
            value = number
        if key == "points_csv" and value:
            value = os.path.normpath(os.path.join(base_dir, value))
        converted[key] = value
    return converted, problems


def _read_bool(text, what, problem):
    if text.strip().lower() in _TRUE:
        return True
    if text.strip().lower() not in _FALSE:
        problem(f"param {what!r} must be true or false, got {text!r}")
    return False


def _read_number(text, what, problem):
    """A finite float from attribute or param text, or None after reporting."""
    if text is None:
        problem(f"{what} is missing")
        return None
    number = _to_float(text)
    if number is None:
        problem(f"{what} is not a number: {text!r}")
    return number


def _to_float(text):
    try:
        number = float(text)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def _read_lane(lane_id, net, net_name, problem):
    """The sumolib lane of a POI, or None after reporting why not."""
    if lane_id is None:
        problem("attribute 'lane' is missing")
        return None
    if lane_id.startswith(":"):
        problem(f"lane {lane_id!r} is an internal junction lane; humps sit on edges")
        return None
    edge_id, _, index = lane_id.rpartition("_")
    if not (
        net.hasEdge(edge_id)
        and index.isdigit()
        and int(index) < net.getEdge(edge_id).getLaneNumber()
    ):
        hint = ""
        if net.hasEdge(edge_id):
            lanes = ", ".join(lane.getID() for lane in net.getEdge(edge_id).getLanes())
            hint = f" (edge {edge_id!r} has {lanes})"
        problem(f"lane {lane_id!r} is not in {net_name}{hint}")
        return None
    lane = net.getLane(lane_id)
    if not lane.allows(CARRIAGEWAY_VCLASS):
        carriageway = ", ".join(repr(c.getID()) for c in carriageway_lanes(lane.getEdge()))
        problem(
            f"lane {lane_id!r} does not allow passenger cars (a sidewalk, bike or bus "
            f"lane?); humps sit on the carriageway: "
            + (f"use {carriageway}" if carriageway else "the edge has none")
        )
        return None
    return lane


def _check_span(lane, pos_m, profile, prefix, problem) -> bool:
    """Report a hump starting outside ``lane`` or running past its end; True if it fits."""
    lane_m = lane.getLength()
    if not (-_EPS_M <= pos_m <= lane_m + _EPS_M):
        problem(f"{prefix}pos {pos_m:.3f} is outside lane {lane.getID()!r} (0 to {lane_m:.2f} m)")
        return False
    if profile is not None and pos_m + profile.length_m > lane_m + _EPS_M:
        problem(
            f"{prefix}pos {pos_m:.3f} + length_m {profile.length_m:g} = "
            f"{pos_m + profile.length_m:.3f} m runs past the end of lane "
            f"{lane.getID()!r} ({lane_m:.2f} m)"
        )
        return False
    return True


def _reverse_hump(hump, opposite_edge) -> Hump:
    """The copy of ``hump`` on the opposite edge, over the same stretch of road."""
    # an opposite edge has a carriageway (opposite_edges), hence a hump lane
    lane = cast(sumolib.net.lane.Lane, hump_lane(opposite_edge))
    return Hump(
        hump.id + REVERSE_SUFFIX,
        opposite_edge.getID(),
        lane.getID(),
        lane.getLength() - hump.pos_m - hump.profile.length_m,
        hump.profile,
        reverse_of=hump.id,
        source=hump.source,
    )


def _label(hump):
    if hump.reverse_of is None:
        return f"hump {hump.id!r}"
    return f"hump {hump.reverse_of!r}: both_directions copy on edge {hump.edge_id!r}"


def _duplicate_problems(humps):
    seen, problems = {}, []
    for hump in humps:
        if hump.id in seen:
            other = seen[hump.id]
            where = "" if other == hump.source else f" (also in {other})"
            problems.append(
                f"{hump.source}: {_label(hump)}: id {hump.id!r} is used by more "
                f"than one hump{where}"
            )
        seen.setdefault(hump.id, hump.source)
    return problems


def _overlap_problems(humps):
    """Humps sharing road on one edge (a hump spans every lane of its edge)."""
    problems, by_edge = [], {}
    for hump in humps:
        by_edge.setdefault(hump.edge_id, []).append(hump)
    for edge_humps in by_edge.values():
        edge_humps.sort(key=lambda h: h.pos_m)
        reach = edge_humps[0]
        for hump in edge_humps[1:]:
            if hump.pos_m < reach.end_m - _EPS_M:
                problems.append(
                    f"{hump.source}: {_label(hump)}: pos {hump.pos_m:.3f}..{hump.end_m:.3f} m "
                    f"on edge "
                    f"{hump.edge_id!r} overlaps hump {reach.id!r} "
                    f"({reach.pos_m:.3f}..{reach.end_m:.3f} m)"
                )
            if hump.end_m > reach.end_m:
                reach = hump
    return problems


# --- writing -----------------------------------------------------------------------------


def _format_value(value) -> str:
    """Shortest text that reads back to the same float; other values as text."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(float(value))
    return str(value)


def _poi_element(hump, out_dir):
    params = {"profile": hump.profile.name}
    if hump.profile.name != Measured.name:
        params["height_m"] = hump.profile.height_m
        params["length_m"] = hump.profile.length_m
    for key, value in hump.profile.options().items():
        if value is None:
            continue
        if key == "points_csv" and value:
            value = Path(os.path.relpath(os.path.abspath(value), os.path.abspath(out_dir)))
            value = value.as_posix()
        params[key] = value
    if hump.both_directions:
        params["both_directions"] = True
    poi = ET.Element(
        "poi",
        {
            "id": hump.id,
            "type": HUMP_POI_TYPE,
            "lane": hump.lane_id,
            "pos": f"{hump.pos_m:.{POS_DECIMALS}f}",
            "color": "yellow",
        },
    )
    for key, value in params.items():
        ET.SubElement(poi, "param", {"key": key, "value": _format_value(value)})
    return poi


def _write_atomically(path, text):
    """Write to a temporary file beside ``path`` and rename it over ``path``."""
    handle, temp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as out:
            out.write(text)
        # mkstemp creates the file private (0600); give it the mode the user's umask allows
        os.chmod(temp, path.stat().st_mode & 0o777 if path.exists() else 0o666 & ~current_umask())
        os.replace(temp, path)
    except BaseException:
        if os.path.exists(temp):
            os.unlink(temp)
        raise


# --- placing -----------------------------------------------------------------------------


def edge_chain(
    net: sumolib.net.Net, edge_ids: Sequence[str], both_directions: bool = False
) -> list[sumolib.net.edge.Edge]:
    """The sumolib edges of a connected chain of normal edges (ids in driving order), or
    ValueError listing why not; with ``both_directions`` each needs one opposite edge."""
    problems, chain = [], []
    if not edge_ids:
        raise ValueError("the chain of edges is empty")
    for edge_id in edge_ids:
        if not net.hasEdge(edge_id):
            problems.append(f"edge {edge_id!r} is not in the network")
        elif net.getEdge(edge_id).isSpecial():
            problems.append(f"edge {edge_id!r} is an internal junction edge; humps sit on edges")
        elif edge_id in [e.getID() for e in chain]:
            problems.append(f"edge {edge_id!r} appears twice in the chain")
        else:
            chain.append(net.getEdge(edge_id))
    if problems:
        raise ValueError("; ".join(problems))
    for edge, following in zip(chain, chain[1:]):
        if edge.getToNode() is not following.getFromNode():
            problems.append(
                f"edge {edge.getID()!r} ends at {edge.getToNode().getID()!r} but "
                f"{following.getID()!r} starts at "
                f"{following.getFromNode().getID()!r}"
            )
        elif not edge.getConnections(following):
            problems.append(f"no connection from {edge.getID()!r} to {following.getID()!r}")
    if both_directions:
        problems += [
            f"both_directions: edge {e.getID()!r} has no single opposite-direction edge"
            for e in chain
            if len(opposite_edges(e)) != 1
        ]
    if problems:
        raise ValueError("; ".join(problems))
    return chain


def chain_starts_m(net: sumolib.net.Net, edges: Iterable[str]) -> dict[str, float]:
    """Distance on the ground [m] from the start of a chain of edges (ids in driving order)
    to the start of each of its edges: lane lengths plus the junction lanes between them."""
    chain = edge_chain(net, list(edges), both_directions=False)
    return {edge.getID(): start for edge, start in zip(chain, _chain_starts_m(net, chain))}


def _chain_starts_m(net, chain):
    starts_m = [0.0]
    for edge, following in zip(chain, chain[1:]):
        starts_m.append(starts_m[-1] + edge.getLength() + _junction_length_m(net, edge, following))
    return starts_m


def _junction_length_m(net, edge, following):
    """Length [m] of the shortest junction lane path from ``edge`` to ``following``."""
    connections = edge.getConnections(following)
    if not any(c.getViaLaneID() for c in connections):
        return 0.0  # a network without internal links: vehicles jump the junction
    if not net.hasInternal:
        raise ValueError(
            "the network was read without internal lanes; read it with "
            "load_net() so distances through junctions are known"
        )
    return net.getInternalPath(connections)[1]


class _Surroundings(NamedTuple):
    """What a hump keeps clear of: nodes (except ``plain_nodes``) by ``clearance_m``, and the
    ``keep_clear`` stretches of lane position per edge, see :func:`place_humps`."""

    plain_nodes: frozenset
    keep_clear: dict
    clearance_m: float


def _place_one(
    chain, starts_m, nominal_m, profile, both_directions, surroundings, hump_id, humps, notes
):
    """The hump for one nominal chain position and whether it was shifted, or None (noted)."""
    k = max(i for i, start in enumerate(starts_m) if start <= nominal_m)
    edge = chain[k]
    along_m = nominal_m - starts_m[k]
    where = f"nominal hump at {nominal_m:.1f} m along the chain"
    if along_m > edge.getLength():
        junction = edge.getToNode().getID()
        notes.append(f"{where}: skipped, it falls inside junction {junction!r}")
        return None
    lane = hump_lane(edge)
    if lane is None:
        notes.append(
            f"{where}: skipped, no lane of edge {edge.getID()!r} allows passenger "
            f"cars (a bus-only road, footway or cycleway)"
        )
        return None
    usable_m = lane.getLength()
    opposite = opposite_edges(edge)[0] if both_directions else None
    if opposite is not None:
        usable_m = min(usable_m, hump_lane(opposite).getLength())
    clearance_m, length_m = surroundings.clearance_m, profile.length_m
    low_m = 0.0 if edge.getFromNode().getID() in surroundings.plain_nodes else clearance_m
    high_m = (
        usable_m
        - length_m
        - (0.0 if edge.getToNode().getID() in surroundings.plain_nodes else clearance_m)
    )
    if low_m > high_m + _EPS_M:
        notes.append(
            f"{where}: skipped, edge {edge.getID()!r} ({usable_m:.1f} m) is too short "
            f"for a {length_m:g} m hump {clearance_m:g} m clear of both ends"
        )
        return None
    blocked = [
        (start_m - length_m, end_m, what)
        for start_m, end_m, what in surroundings.keep_clear.get(edge.getID(), ())
    ]
    if opposite is not None:
        opposite_m = hump_lane(opposite).getLength()
        blocked += [
            (opposite_m - end_m - length_m, opposite_m - start_m, what)
            for start_m, end_m, what in surroundings.keep_clear.get(opposite.getID(), ())
        ]
    pos_m = nearest_free_position_m(along_m, low_m, high_m, [b[:2] for b in blocked])
    if pos_m is None:
        notes.append(
            f"{where}: skipped, edge {edge.getID()!r} has no room clear of "
            + ", ".join(sorted({b[2] for b in blocked}))
        )
        return None
    pos_m = round(pos_m, POS_DECIMALS)
    hump = Hump(
        hump_id, edge.getID(), lane.getID(), pos_m, profile, both_directions=both_directions
    )
    candidates = [hump]
    if opposite is not None:
        candidates.append(_reverse_hump(hump, opposite))
    if _overlap_problems(humps + candidates):
        notes.append(
            f"{where}: skipped, shifted clear of the junction it would overlap the previous hump"
        )
        return None
    shifted = abs(pos_m - along_m) > 10**-POS_DECIMALS / 2
    if shifted:
        obstacles = [what for start_m, end_m, what in blocked if start_m < along_m < end_m]
        if obstacles:
            reason = f"{clearance_m:g} m clear of {obstacles[0]}"
        else:
            end = "start" if along_m < low_m else "end"
            junction = (edge.getFromNode() if end == "start" else edge.getToNode()).getID()
            reason = f"{clearance_m:g} m clear of the {end} of the edge (junction {junction!r})"
        notes.append(
            f"{hump_id}: moved from pos {along_m:.1f} to {pos_m:.1f} m on edge "
            f"{edge.getID()!r}, {reason}"
        )
    return hump, shifted


def nearest_free_position_m(
    target_m: float, low_m: float, high_m: float, blocked: Sequence[tuple[float, float]]
) -> float | None:
    """The position in [``low_m``, ``high_m``] nearest to ``target_m`` outside every open
    interval ``(start, end)`` of ``blocked`` [m], or None if there is none. Ties go to the
    lower position."""
    candidates = [min(max(target_m, low_m), high_m)]
    for start_m, end_m in blocked:
        candidates += [start_m, end_m]
    free = [
        x
        for x in candidates
        if low_m - _EPS_M <= x <= high_m + _EPS_M
        and not any(start_m + _EPS_M < x < end_m - _EPS_M for start_m, end_m in blocked)
    ]
    if not free:
        return None
    return min(free, key=lambda x: (abs(x - target_m), x))
