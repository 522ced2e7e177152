"""What the humps did to the network: traffic, emissions and noise per edge, street and design,
from SUMO's own edge outputs of the baseline and the hump run.

Each simulation writes SUMO's edge-based mean data (``edgeData``) over its whole time window
into one file (:func:`write_meandata_file`): traffic (vehicles, distance driven, time spent,
travel time, time loss), emissions (CO2, CO, HC, NOx, PMx, fuel, by the HBEFA class of each
vehicle's vType) and noise (Harmonoise). :func:`read_edge_data` reads one file into a table
per edge; :func:`network_tables` compares the two runs per edge, street and design and sums
the network.

Conventions
-----------
- A vehicle on an edge is one that entered it or departed on it; ``vehicles`` counts them
  over the run. Distance driven [vehicle-km] is SUMO's ``distance`` (the metres driven on
  the edge by the vehicles' fronts, summed over vehicles), time spent [vehicle-h] that
  distance over SUMO's mean ``speed`` on the edge (front-based as well: SUMO's
  ``sampledSeconds`` counts a vehicle on both edges while it straddles their junction).
- A street is the edges sharing a ``name`` (sumolib ``Edge.getName()``, as OpenStreetMap
  imports fill it). On a network without names (humpsim's own grids, Bologna's Pasubio
  scenario) a street is a chain of humped edges as :func:`humpsim.traffic.streets.street_chains`
  builds it, with the opposite chain of a two-way street; unnamed edges without humps form one
  row, :data:`OTHER_EDGES`.
- Per-vehicle figures along a street or a design's humped streets (travel time, CO2 per
  vehicle) are those of a vehicle driving the whole stretch once: on each edge its length
  times the quantity per metre driven there (the quantity over the distance driven), summed
  over the edges, a two-way street's two directions averaged (:func:`along`), over the
  edges driven on in both runs.
- Noise is measured on the humped streets only (:func:`noise_edges`: SUMO's Harmonoise
  output costs more than the simulation itself); elsewhere it is NaN, unknown, not silence.
  SUMO's edge ``noise`` [dB(A)] is the energetic time average over the run of the
  summed Harmonoise levels of the vehicles on the edge [2]_, so it grows with the number of
  vehicles on the edge and so with its length. Levels are combined energetically
  (:func:`energetic_sum_db`), never averaged in dB; ``noise_per_m_dba`` is the level per
  metre of road, 10 lg(energy / length), a line source's sound power per metre as CNOSSOS-EU
  writes traffic emission [3]_, comparable between edges and streets of any length. SUMO's
  Harmonoise implementation subtracts a fixed 30 dB from the model's vehicle sound power, so
  compare levels and their changes, not against limit values.

Defaults: a vType without ``emissionClass`` has SUMO's default class for its vClass, from
SUMO 1.23 on the HBEFA 4.2 model [1]_ (SUMO 1.28: ``passenger`` HBEFA4/PC_petrol_Euro-4,
``bus`` HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C, ``truck`` HBEFA4/RT_le7.5t_Euro-VI_A-C,
``emergency`` HBEFA4/LCV_diesel_N1-III_Euro-6ab); the shipped scenarios set none. Fuel is a
mass [g] (SUMO's default): petrol and diesel differ in density.

References
----------
.. [1] SUMO documentation, "Models/Emissions/HBEFA4-based" and "Simulation/Output/Lane- or
   Edge-based Emissions Measures", https://sumo.dlr.de/docs/
.. [2] SUMO documentation, "Simulation/Output/Lane- or Edge-based Noise Measures"; the model:
   Imagine project, deliverable 18, "The Harmonoise engineering model" (2006).
.. [3] Kephalopoulos, S., Paviotti, M., Anfosso-Ledee, F., "Common noise assessment methods in
   Europe (CNOSSOS-EU)", EUR 25379 EN, Publications Office of the European Union (2012),
   section on road traffic: L_W' = L_W + 10 lg(Q / 1000 v).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Collection, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ..tables import write_csv

if TYPE_CHECKING:  # annotations only: sumolib is imported after `import sumo` (simulate)
    import sumolib

    from .humps import Hump

MEANDATA = {
    "humpsim-traffic": "traffic",
    "humpsim-emissions": "emissions",
    "humpsim-noise": "harmonoise",
}
"""The ``edgeData`` elements of each simulation: id (prefixed: a scenario's own meandata
may use the plain names) -> SUMO's meandata type."""

EMISSIONS = {"co2": "CO2", "co": "CO", "hc": "HC", "nox": "NOx", "pmx": "PMx", "fuel": "fuel"}
"""Emitted quantities [g]: humpsim's name -> SUMO's attribute prefix (``<prefix>_abs`` in mg)."""

OTHER_EDGES = "(other unnamed edges)"
"""The street row of the unnamed edges without humps."""

QUANTITIES = (
    "vehicles",
    "vehicle_km",
    "vehicle_h",
    "speed_kmh",
    "travel_time_s",
    "time_loss_s",
    *(f"{name}_g" for name in EMISSIONS),
    "co2_g_per_vkm",
    "noise_dba",
    "noise_per_m_dba",
)
"""Per-edge quantities of each run, in the order of the tables' columns."""


def meandata_paths(out_dir: Path, prefix: str) -> tuple[Path, Path]:
    """(the additional file, the edge data file it makes SUMO write) of one simulation whose
    outputs go to ``out_dir`` with file names starting ``prefix``."""
    return out_dir / f"{prefix}edgedata.add.xml", out_dir / f"{prefix}edgedata.xml"


def write_meandata_file(
    out_dir: Path, prefix: str, noise_edges: Collection[str] = (), emissions: bool = True
) -> Path:
    """Write the additional file of :func:`meandata_paths`: the edgeData elements of
    :data:`MEANDATA`, each writing one interval over the whole simulation into the edge data
    file beside it. Traffic and emissions cover every edge, internal (junction) edges
    included so that network totals count what is driven and emitted across junctions;
    noise, SUMO's costliest edge output (its Harmonoise model sums 27 frequency bands per
    vehicle and step), only ``noise_edges`` (normal edges; none: no noise output); no
    emissions with ``emissions=False``. Returns the additional file's path."""
    path, output = meandata_paths(out_dir, prefix)
    root = ET.Element(
        "additional",
        {
            "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
            "xsi:noNamespaceSchemaLocation": "http://sumo.dlr.de/xsd/additional_file.xsd",
        },
    )
    for interval_id, kind in MEANDATA.items():
        # SUMO resolves the file relative to the additional file (the two sit side by side)
        # and puts the run's --output-prefix before its name (simulate.output_prefix).
        attributes = {"id": interval_id, "file": output.name.removeprefix(prefix)}
        if kind == "emissions" and not emissions:
            continue
        if kind == "harmonoise":
            if not noise_edges:
                continue
            attributes["edges"] = " ".join(sorted(noise_edges))
        else:
            attributes["withInternal"] = "true"
        if kind != "traffic":
            attributes["type"] = kind
        ET.SubElement(root, "edgeData", attributes)
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def noise_edges(net: sumolib.net.Net, humps: Iterable[Hump]) -> list[str]:
    """The edges of the humped streets, where noise is measured: every edge with a hump, its
    opposite direction, and every edge named as a humped edge is (its street)."""
    from .humps import opposite_edges

    humped = {h.edge_id for h in humps}
    names = {net.getEdge(e).getName() for e in humped} - {""}
    chosen = set(humped)
    for edge in net.getEdges(withInternal=False):
        if edge.getName() in names:
            chosen.add(edge.getID())
        if edge.getID() in humped:
            chosen.update(o.getID() for o in opposite_edges(edge))
    return sorted(chosen)


def read_edge_data(path: str | Path) -> pd.DataFrame:
    """One row per edge of a meandata file written by :func:`write_meandata_file`, indexed by
    edge id, internal edges included: ``vehicles``, ``vehicle_km``, ``vehicle_h``,
    ``time_loss_s`` (SUMO's ``timeLoss``: time lost against driving at the desired speed,
    summed over vehicles), ``<pollutant>_g`` (:data:`EMISSIONS`; NaN when the run had no
    emission output) and ``noise_dba`` (NaN on edges without noise output)."""
    rows: dict[str, dict] = {}
    interval = None
    written = set()
    for event, element in ET.iterparse(path, events=("start", "end")):
        if event == "start" and element.tag == "interval":
            interval = MEANDATA.get(element.get("id"))
            written.add(interval)
        elif event == "end" and element.tag == "edge":
            row = rows.setdefault(element.get("id"), {})
            get = element.attrib.get
            if interval == "traffic":
                row["vehicles"] = int(get("entered", 0)) + int(get("departed", 0))
                distance_m, speed_ms = float(get("distance", 0.0)), float(get("speed", 0.0))
                row["vehicle_km"] = distance_m / 1000.0
                # SUMO's sampledSeconds counts a vehicle on every lane it overlaps (twice
                # while it straddles the end of an edge); its distance and speed follow
                # the front. A vehicle that stood still all the time counts as sampled.
                row["vehicle_h"] = (
                    distance_m / speed_ms if speed_ms > 0 else float(get("sampledSeconds", 0.0))
                ) / 3600.0
                row["time_loss_s"] = float(get("timeLoss", 0.0))
            elif interval == "emissions":
                for name, sumo_name in EMISSIONS.items():
                    row[f"{name}_g"] = float(get(f"{sumo_name}_abs", 0.0)) / 1000.0  # mg
            elif interval == "harmonoise":
                row["noise_dba"] = float(get("noise", 0.0))
            element.clear()
    columns = ["vehicles", "vehicle_km", "vehicle_h", "time_loss_s"]
    columns += [f"{name}_g" for name in EMISSIONS] + ["noise_dba"]
    frame = pd.DataFrame.from_dict(rows, orient="index", columns=columns)
    frame.index.name = "edge_id"
    # An edge missing from an output that was written had nothing on it: zeros. Quantities
    # not written at all (noise off the humped streets, emissions switched off) stay NaN.
    measured = frame.columns != "noise_dba"
    if "emissions" not in written:
        measured &= ~frame.columns.isin([f"{name}_g" for name in EMISSIONS])
    frame.loc[:, measured] = frame.loc[:, measured].fillna(0.0)
    return frame


# --- pure aggregation ---------------------------------------------------------------------


def sound_energy(level_dba: np.ndarray | pd.Series | float) -> np.ndarray:
    """10^(L/10) of sound levels [dB(A)]; SUMO writes 0 for an edge nobody drove on, which is
    silence (energy 0), not a level of 0 dB."""
    level = np.asarray(level_dba, dtype=float)
    return np.where(level == 0.0, 0.0, 10.0 ** (level / 10.0))


def energetic_sum_db(levels_dba: Iterable[float]) -> float:
    """The level [dB(A)] of sources heard together: 10 lg(sum 10^(L_i/10)); NaN for silence."""
    energy = float(np.sum(sound_energy(np.fromiter(levels_dba, dtype=float))))
    return 10.0 * np.log10(energy) if energy > 0 else np.nan


def level_per_m_db(levels_dba: Iterable[float], length_m: float) -> float:
    """Sound level per metre of road [dB(A)] of edges with the given levels and total length
    [m]: 10 lg(sum 10^(L_i/10) / length)."""
    total = energetic_sum_db(levels_dba)
    return total - 10.0 * np.log10(length_m) if length_m > 0 else np.nan


def derived(edges: pd.DataFrame, length_m: pd.Series) -> pd.DataFrame:
    """Add per-edge speed [km/h], travel time [s] (length over speed: a vehicle driving the
    whole edge), CO2 per vehicle-km [g/km] and noise per metre [dB(A)] to a table of
    :func:`read_edge_data` rows; NaN where nobody drove."""
    out = edges.copy()
    driven = out.vehicle_km > 0
    out["speed_kmh"] = np.where(driven, out.vehicle_km / out.vehicle_h.where(driven, 1.0), np.nan)
    out["travel_time_s"] = length_m / (out.speed_kmh / 3.6)
    out["co2_g_per_vkm"] = out.co2_g / out.vehicle_km.where(driven)
    energy = sound_energy(out.noise_dba)
    with np.errstate(divide="ignore", invalid="ignore"):
        out["noise_per_m_dba"] = np.where(energy > 0, 10 * np.log10(energy / length_m), np.nan)
    return out


def direction_weights(edge_ids: Sequence[str], opposite: Mapping[str, str]) -> pd.Series:
    """Weight of each edge in a street's per-vehicle figures: 1/2 where the opposite edge
    (``opposite``: edge id -> its opposite's id) is in the street too (a two-way street's two
    directions averaged), else 1. The weighted lengths sum to the street's length."""
    members = set(edge_ids)
    return pd.Series(
        [0.5 if opposite.get(e) in members else 1.0 for e in edge_ids], index=list(edge_ids)
    )


def along(
    edges: pd.DataFrame, weights: pd.Series, quantity: str, driven: pd.Series | None = None
) -> float:
    """Per vehicle driving a street once: sum over its edges of weight x length x quantity per
    metre driven (``quantity`` over ``vehicle_km``), over the edges ``driven`` marks (default:
    those anybody drove on); NaN if there are none."""
    rows = edges.loc[weights.index]
    return _along(
        rows.length_m.to_numpy(dtype=float),
        rows.vehicle_km.to_numpy(dtype=float),
        rows[quantity].to_numpy(dtype=float),
        weights.to_numpy(dtype=float),
        _driven(driven, weights.index),
    )


def _along(length_m, vehicle_km, quantity, weights, driven):
    """:func:`along` of one group's edges as arrays (``driven``: bool, one per edge)."""
    use = driven & (vehicle_km > 0)
    if not use.any():
        return np.nan
    per_km = quantity[use] / vehicle_km[use]
    return _sum(weights[use] * length_m[use] / 1000.0 * per_km, min_count=1)  # NaN: not written


def _driven(driven, edge_ids):
    """``driven`` (a bool Series by edge id, or None: every edge) of ``edge_ids`` as an array."""
    if driven is None:
        return np.ones(len(edge_ids), dtype=bool)
    return driven.loc[edge_ids].to_numpy(dtype=bool)


def _sum(values, min_count=0):
    """The sum of ``values`` without the NaN ones as pandas' ``Series.sum`` adds them (the
    same numbers in the same order: the same float), NaN if fewer than ``min_count`` are
    not NaN. The street figures are summed over a few edges at a time: numpy, not pandas,
    whose overhead per call was most of the network tables' time."""
    present = ~np.isnan(values)
    if np.count_nonzero(present) < min_count:
        return np.nan
    return float(np.where(present, values, 0.0).sum())


def group_figures(edges: pd.DataFrame, weights: pd.Series, driven: pd.Series | None = None) -> dict:
    """Figures of a group of edges (a street, a design's humped streets, the network) in one
    run: length [m] (two-way counted once), vehicle-km, vehicle-h, space-mean speed [km/h],
    per-vehicle travel time [s] and CO2 [g] (:func:`along` over the ``driven`` edges),
    pollutant totals [g] and per vehicle-km [g/km], noise per metre [dB(A)]."""
    rows = edges.loc[weights.index]

    def column(name):
        return rows[name].to_numpy(dtype=float)

    w, use = weights.to_numpy(dtype=float), _driven(driven, weights.index)
    length, driven_km, hours = column("length_m"), column("vehicle_km"), column("vehicle_h")
    vkm, vh = _sum(driven_km), _sum(hours)
    figures = {
        "length_m": _sum(w * length),
        "vehicle_km": vkm,
        "vehicle_h": vh,
        "speed_kmh": vkm / vh if vh > 0 else np.nan,
        "travel_time_s": 3600.0 * _along(length, driven_km, hours, w, use),
        "time_loss_s": _sum(column("time_loss_s")),
        "co2_g_per_vehicle": _along(length, driven_km, column("co2_g"), w, use),
    }
    for name in EMISSIONS:
        figures[f"{name}_g"] = _sum(column(f"{name}_g"), min_count=1)
        figures[f"{name}_g_per_vkm"] = figures[f"{name}_g"] / vkm if vkm > 0 else np.nan
    noise = column("noise_dba")
    heard = ~np.isnan(noise)  # noise is measured on the humped streets only
    figures["noise_per_m_dba"] = (
        level_per_m_db(noise[heard], _sum(length[heard])) if heard.any() else np.nan
    )
    return figures


def compared(figures: Mapping[str, Mapping[str, float]]) -> dict:
    """One flat record of a group's figures in both runs: ``<name>`` (hump run),
    ``baseline_<name>`` and ``change_<name>`` (hump run minus baseline; for noise a change in
    level, dB)."""
    humps, base = figures["humps"], figures["baseline"]
    record = {"length_m": humps["length_m"]}
    for name, value in humps.items():
        if name == "length_m":
            continue
        record[name] = value
        record[f"baseline_{name}"] = base[name]
        record[f"change_{name}"] = value - base[name]
    return record


# --- the network --------------------------------------------------------------------------


def network_tables(
    net: sumolib.net.Net, humps: Sequence[Hump], edge_data: Mapping[str, str | Path]
) -> dict:
    """Compare the baseline and the hump run over the network.

    Parameters
    ----------
    net : sumolib.net.Net
        The scenario's network.
    humps : list of Hump
        The hump run's humps (their edges are the humped edges, by design).
    edge_data : dict
        ``{"baseline": path, "humps": path}`` of :func:`write_meandata_file` outputs.

    Returns
    -------
    dict
        ``edges`` (one row per normal edge: street, humped, designs, length and
        :data:`QUANTITIES` of the hump run, ``baseline_`` and ``change_`` of each),
        ``streets`` (one row per street), ``designs`` (per design, its humped streets),
        ``totals`` (the network, internal edges included in the sums) and ``diversion``
        (what left the humped edges and which edges gained vehicles).
    """
    from .streets import street_chains, street_label

    normal = [e for e in net.getEdges(withInternal=False)]
    ids = [e.getID() for e in normal]
    length_m = pd.Series([e.getLength() for e in normal], index=ids)
    designs_on: dict[str, set] = {}
    for hump in humps:
        designs_on.setdefault(hump.edge_id, set()).add(hump.design)
    runs = {}
    raw = {}
    for label, path in edge_data.items():
        raw[label] = read_edge_data(path)
        counted = raw[label].reindex(ids)
        # Edges the run's outputs did not list had nothing on them; a quantity the run did
        # not write at all (noise off the humped streets, emissions switched off) stays NaN.
        written = [c for c in counted.columns if c != "noise_dba" and raw[label][c].notna().any()]
        counted[written] = counted[written].fillna(0.0)
        runs[label] = derived(counted, length_m).assign(length_m=length_m)
    opposite = {}
    for edge in normal:
        back = [
            o
            for o in edge.getToNode().getOutgoing()
            if o.getToNode() is edge.getFromNode() and not o.isSpecial()
        ]
        if len(back) == 1:
            opposite[edge.getID()] = back[0].getID()
    street_of = {e.getID(): e.getName() for e in normal if e.getName()}
    unnamed_humped = [e for e in normal if not e.getName() and e.getID() in designs_on]
    chains = street_chains(unnamed_humped)
    chain_of = {}
    for chain in chains:
        chain_ids = [e.getID() for e in chain]
        back = [opposite.get(e) for e in reversed(chain_ids)]
        if all(b is not None for b in back) and tuple(back) in chain_of:
            name = chain_of[tuple(back)]  # the opposite direction of a street already seen
        else:
            name = street_label(chain)
        chain_of[tuple(chain_ids)] = name
        for edge_id in chain_ids:
            street_of[edge_id] = name
    for edge_id in ids:
        street_of.setdefault(edge_id, OTHER_EDGES)

    edges = pd.DataFrame(
        {
            "edge_id": ids,
            "street": [street_of[e] for e in ids],
            "humped": [e in designs_on for e in ids],
            "designs": [" ".join(sorted(designs_on.get(e, ()))) for e in ids],
            "length_m": length_m.to_numpy(),
        }
    )
    for name in QUANTITIES:
        humps_run = runs["humps"][name].to_numpy()
        base_run = runs["baseline"][name].to_numpy()
        edges[name] = humps_run
        edges[f"baseline_{name}"] = base_run
        edges[f"change_{name}"] = humps_run - base_run

    # Per-vehicle figures of both runs over the same edges: those driven in both (a slower
    # run's vehicles may not reach a street's far end within the time window).
    driven = (runs["baseline"].vehicle_km > 0) & (runs["humps"].vehicle_km > 0)

    def figures_of(edge_ids):
        weights = direction_weights(edge_ids, opposite)
        return {label: group_figures(run, weights, driven) for label, run in runs.items()}

    street_rows = []
    for street, members in edges.groupby("street", sort=True).edge_id:
        member_ids = list(members)
        row = {
            "street": street,
            "edges": len(member_ids),
            "humped_edges": int(edges.humped[members.index].sum()),
            "designs": " ".join(sorted({d for e in member_ids for d in designs_on.get(e, ())})),
        }
        street_rows.append(row | compared(figures_of(member_ids)))
    design_rows = []
    for design in sorted({h.design for h in humps}):
        member_ids = [e for e in ids if design in designs_on.get(e, ())]
        design_rows.append(
            {"design": design, "humped_edges": len(member_ids)} | compared(figures_of(member_ids))
        )
    totals = network_totals(raw)
    diversion = diverted(edges)
    return {
        "edges": edges,
        "streets": pd.DataFrame(street_rows),
        "designs": pd.DataFrame(design_rows),
        "totals": totals,
        "diversion": diversion,
    }


def network_totals(raw: Mapping[str, pd.DataFrame]) -> dict:
    """Network sums per run, internal edges included: vehicle-km, vehicle-h, time loss [h],
    pollutants [kg], CO2 per vehicle-km [g/km], space-mean speed [km/h]; and the change
    (hump run minus baseline) of each. Noise is measured on the humped streets only: see
    the streets and designs."""
    figures = {}
    for label, table in raw.items():
        vkm, vh = float(table.vehicle_km.sum()), float(table.vehicle_h.sum())
        figures[label] = {
            "vehicle_km": vkm,
            "vehicle_h": vh,
            "speed_kmh": vkm / vh if vh > 0 else np.nan,
            "time_loss_h": float(table.time_loss_s.sum()) / 3600.0,
            **{
                f"{name}_kg": float(table[f"{name}_g"].sum(min_count=1)) / 1000.0
                for name in EMISSIONS
            },
            "co2_g_per_vkm": float(table.co2_g.sum(min_count=1)) / vkm if vkm > 0 else np.nan,
        }
    change = {k: figures["humps"][k] - figures["baseline"][k] for k in figures["humps"]}
    return figures | {"change": change}


def diverted(edges: pd.DataFrame, listed: int = 10) -> dict:
    """What the humps moved: the share of the vehicles on the humped edges (summed over the
    edges) that the hump run lost against the baseline (negative if traffic grew there), the
    vehicles and vehicle-km gained by unhumped edges, and the ``listed`` unhumped edges that
    gained most vehicles (id, street, vehicles in both runs). Vehicles still on their way
    when the time window ends have not reached their later edges: slower traffic alone
    lowers downstream counts a little, diverted or not."""
    humped = edges[edges.humped]
    base = float(humped.baseline_vehicles.sum())
    others = edges[~edges.humped]
    gained = others[others.change_vehicles > 0].sort_values(
        ["change_vehicles", "edge_id"], ascending=[False, True]
    )
    return {
        "humped_baseline_vehicles": int(base),
        "humped_vehicles": int(humped.vehicles.sum()),
        "share_left_humped_streets": 1.0 - float(humped.vehicles.sum()) / base
        if base > 0
        else None,
        "vehicles_gained_elsewhere": int(gained.change_vehicles.sum()),
        "vehicle_km_gained_elsewhere": float(
            others.change_vehicle_km[others.change_vehicle_km > 0].sum()
        ),
        "edges_gaining_vehicles": int(len(gained)),
        "top_gaining_edges": [
            {
                "edge_id": row.edge_id,
                "street": row.street,
                "baseline_vehicles": int(row.baseline_vehicles),
                "vehicles": int(row.vehicles),
            }
            for row in gained.head(listed).itertuples()
        ],
    }


def write_tables(tables: Mapping, out_dir: str | Path) -> list[Path]:
    """Write ``network_edges.csv``, ``network_streets.csv``, ``network_designs.csv`` and
    ``network_totals.csv`` (one row per run and the change) into ``out_dir``."""
    out_dir = Path(out_dir)
    paths = []
    for name in ("edges", "streets", "designs"):
        paths.append(out_dir / f"network_{name}.csv")
        write_csv(tables[name], paths[-1])
    totals = pd.DataFrame.from_dict(tables["totals"], orient="index")
    totals.index.name = "run"
    paths.append(out_dir / "network_totals.csv")
    write_csv(totals.reset_index(), paths[-1])
    return paths


def summary(tables: Mapping) -> dict:
    """The network section of ``run.json``: totals per run and their change, the diversion,
    and per design its humped streets' figures (NaN as null: JSON has no NaN)."""

    def clean(value):
        if isinstance(value, dict):
            return {k: clean(v) for k, v in value.items()}
        if isinstance(value, list):
            return [clean(v) for v in value]
        if isinstance(value, float | np.floating):
            return float(value) if np.isfinite(value) else None
        return value

    return clean(
        {
            "totals": tables["totals"],
            "diversion": tables["diversion"],
            "designs": tables["designs"].to_dict("records"),
        }
    )


STREET_COLUMNS = {
    "length_m": "street_length_m",
    "travel_time_s": "street_travel_time_s",
    "baseline_travel_time_s": "baseline_street_travel_time_s",
    "change_travel_time_s": "street_delay_s",
    "speed_kmh": "street_speed_kmh",
    "baseline_speed_kmh": "baseline_street_speed_kmh",
    "co2_g_per_vkm": "street_co2_g_per_vkm",
    "baseline_co2_g_per_vkm": "baseline_street_co2_g_per_vkm",
    "change_noise_per_m_dba": "street_noise_change_dba",
}
"""Per-design figures of its humped streets that ``summary_by_design.csv`` carries (names
there): defined for every design, with or without a corridor."""


def design_columns(tables: Mapping) -> pd.DataFrame:
    """:data:`STREET_COLUMNS` of each design (column ``design``), to join the design summary."""
    designs = tables["designs"]
    if designs.empty:
        return pd.DataFrame(columns=["design", *STREET_COLUMNS.values()])
    return designs[["design", *STREET_COLUMNS]].rename(columns=STREET_COLUMNS)
