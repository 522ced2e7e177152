"""Route choice that sees the humps: each hump's time cost in the edge travel times SUMO's
routing uses, and which routes the vehicles took, with and without humps.

Drivers who know a street has humps expect to lose time on it and may take a parallel street
instead. The time a hump costs is the driver model's own (:func:`hump_time_cost_s`): braking
from the desired speed to the crossing speed, crossing, and re-accelerating, at the median
driver's tolerance and rates. With ``[routing] hump_aware`` the hump run loads edge travel
times (free-flow time plus the costs of the edge's humps, :func:`write_weight_file`) as
SUMO edge weights; the baseline never does.

How SUMO uses them (libsumo 1.28, checked in tests/test_routing.py; SUMO docs
Demand/Automatic_Routing and Simulation/Routing, and MSRoutingEngine.cpp):

- Trips and flows given by their first and last edge get a rerouting device and are routed
  by it at insertion. The device keeps one travel time per edge; it starts from the
  network's free-flow times and ignores ``--weight-files`` unless
  ``--device.rerouting.init-with-loaded-weights`` is set, so humpsim sets both.
- For a vehicle, the device charges an edge the larger of its own time and the vehicle's
  free-flow time there (length over the speed the vehicle's speedFactor allows): a driver
  slower than the limit sees every street slower, the loaded humped street no slower, and
  so diverts less; drivers at or above the limit all see the times at the limit.
- The device updates an edge's time from the speeds of the vehicles on it (SUMO's default,
  ``adaptation-steps``). On a humped street that traffic is slowed by the humps, so the
  device learns what the humps cost from the traffic even without ``hump_aware`` (after a
  few minutes of traffic there); a street nobody drives keeps the time it has.
  ``adapt_to_traffic = false`` stops that (:data:`FROZEN_ADAPTATION_INTERVAL_S`): the
  times stay the free-flow ones, plus the hump costs with ``hump_aware``.
- Routes written out in full (``[[demand.flow]] edges`` with every edge: ``via`` edges, or
  a route file) stay as they are unless ``rerouting_period_s`` gives every vehicle a
  device, which reroutes it before insertion and en route (``via`` edges are kept).
- One travel time per edge for every class: the device has no per-class times (bicycles
  apart), so the cost loaded is the passenger car's (:data:`ROUTING_RIDE_CLASS`); TraCI's
  per-vehicle times (``vehicle.setAdaptedTraveltime``) reach only TraCI's own
  ``vehicle.rerouteTraveltime``, not the device.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .. import drivers
from ..tables import write_csv

if TYPE_CHECKING:  # annotations only: scenario imports this module
    import sumolib

    from ..profiles import Profile
    from ..vehicles import VehicleModel
    from .humps import Hump
    from .scenario import Scenario

WEIGHT_FILE = "humps.edge-weights.xml"
"""The hump run's edge travel times, in the run's ``sumo/`` folder."""

FROZEN_ADAPTATION_INTERVAL_S = 1e9
"""``--device.rerouting.adaptation-interval`` [s] that keeps the device's edge times as they
start: SUMO loads the edge weights at the first adaptation and then adapts again only after
this interval, i.e. never. An interval of 0 would also stop the adaptation, but then SUMO
never loads the weights (the device falls back to free-flow times)."""

ROUTING_RIDE_CLASS = "passenger"
"""The ride class whose hump costs go into the edge travel times (one time per edge)."""

_KMH_PER_MS = 3.6


@dataclass(frozen=True)
class Routing:
    """A scenario's routing options (``[routing]``, docs/routing.md).

    Attributes
    ----------
    hump_aware : bool
        The hump run's routing sees each hump's time cost.
    adapt_to_traffic : bool
        SUMO's rerouting device updates its edge travel times from the speeds of the
        vehicles on each edge (its default); False keeps them at their start values
        (free flow, plus the hump costs when ``hump_aware``).
    rerouting_period_s : float or None
        Every vehicle gets SUMO's rerouting device and is rerouted en route with this
        period [s], in both runs; None: only trips and flows given by first and last edge
        are routed, once, at insertion.
    choice : str
        "fastest": SUMO's rerouting device gives each trip its fastest route at insertion
        (deterministic); "logit": each vehicle draws its route among alternatives by a logit
        of their generalised costs (:mod:`.logit_routes`, duarouter), in both runs.
    logit_theta_per_s : float
        The logit's dispersion theta [1/s] (``choice = "logit"``): a route costing Delta c
        more than another is taken exp(-theta Delta c) times as often.
    discomfort_s_per_g : float
        Seconds of travel time [s/g] a driver gives to avoid one crossing felt at 1 g
        (:func:`hump_discomfort_g`); ``choice = "logit"`` only.
    route_alternatives : int
        Routes per vehicle to choose from at most (duarouter's ``--max-alternatives``):
        the free-flow fastest, the fastest around the humps, the fastest by generalised
        cost, and the fastest by randomly disturbed generalised costs
        (``choice = "logit"``, :mod:`.logit_routes`).
    configured : bool
        The scenario has a ``[routing]`` table: route choice is part of the study, and
        the routes both runs took are reported (:func:`write_route_choice`).
    weight_file : Path or None
        The edge travel times this run loads (set by :func:`with_hump_costs` for the hump
        run only).
    """

    hump_aware: bool = False
    adapt_to_traffic: bool = True
    rerouting_period_s: float | None = None
    choice: str = "fastest"
    logit_theta_per_s: float = 0.1
    discomfort_s_per_g: float = 10.0
    route_alternatives: int = 3
    configured: bool = False
    weight_file: Path | None = None


def hump_time_cost_s(
    profile: Profile,
    vehicle: VehicleModel,
    model: drivers.DriverModel,
    desired_speed_kmh: float,
    ride_class: str = ROUTING_RIDE_CLASS,
) -> float:
    """Time [s] the median driver of ``ride_class`` loses at one isolated hump.

    The median compliant driver crosses at v (``model.median_crossing_speed_kmh``, at most
    ``desired_speed_kmh`` v0 [km/h]), brakes to it at the model's median rate b and
    re-accelerates at its median a [m/s^2]: (v0 - v)^2 / (2 v0) (1/b + 1/a) + L (1/v - 1/v0)
    for the hump's length L [m] (:func:`humpsim.drivers.isolated_hump_delay_s`). Isolated:
    the driver has room to get back to v0 before the next hump
    (:func:`humpsim.drivers.hump_series_delay_s` otherwise).
    """
    crossing_kmh = min(
        model.median_crossing_speed_kmh(profile, vehicle, ride_class), desired_speed_kmh
    )
    return float(
        drivers.isolated_hump_delay_s(
            desired_speed_kmh,
            crossing_kmh,
            model.decel_median_ms2,
            model.accel_median_ms2,
            profile.length_m,
        )
    )


def hump_discomfort_g(
    profile: Profile,
    vehicle: VehicleModel,
    model: drivers.DriverModel,
    desired_speed_kmh: float,
    ride_class: str = ROUTING_RIDE_CLASS,
) -> float:
    """What the median driver of ``ride_class`` feels [g] at one crossing of ``profile``: the
    model's response envelope (:meth:`humpsim.drivers.DriverModel.envelope`, the response
    its tolerance acts on) at the median compliant driver's crossing speed, at most
    ``desired_speed_kmh`` [km/h].

    A hump the median driver slows for is felt at about its tolerance; a gentle one it
    crosses at the desired speed, at less; a class with a higher tolerance (buses, trucks)
    crosses faster and feels more.
    """
    crossing_kmh = min(
        model.median_crossing_speed_kmh(profile, vehicle, ride_class), desired_speed_kmh
    )
    return float(model.envelope(profile, vehicle).at(crossing_kmh))


def edge_hump_costs_s(
    scenario: Scenario,
    net: sumolib.net.Net,
    humps: Iterable[Hump],
    ride_class: str = ROUTING_RIDE_CLASS,
    discomfort_s_per_g: float = 0.0,
) -> dict[str, float]:
    """Per edge with humps, the time [s] the median driver of ``ride_class`` (the
    scenario's vehicle and driver model) loses at the edge's humps from its speed limit, as
    one series in lane order (:func:`humpsim.drivers.hump_series_delay_s`; a
    ``both_directions`` hump costs on each edge it lies on), plus ``discomfort_s_per_g``
    [s/g] times what it feels at each crossing (:func:`hump_discomfort_g`).
    Humps that overlap along the edge (one per lane of a multi-lane street) count once, as
    the slowest (and most felt) of them."""
    vehicle = scenario.vehicle(ride_class)
    model = scenario.driver
    by_edge: dict[str, list] = {}
    for hump in humps:
        by_edge.setdefault(hump.edge_id, []).append(hump)
    costs: dict[str, float] = {}
    for edge_id, on_edge in by_edge.items():
        limit_kmh = net.getEdge(edge_id).getSpeed() * _KMH_PER_MS
        crossings: list[list[float]] = []  # [start_m, end_m, speed_kmh, felt_g] per crossing
        for hump in sorted(on_edge, key=lambda h: h.pos_m):
            speed_kmh = min(
                model.median_crossing_speed_kmh(hump.profile, vehicle, ride_class), limit_kmh
            )
            felt_g = (
                hump_discomfort_g(hump.profile, vehicle, model, limit_kmh, ride_class)
                if discomfort_s_per_g
                else 0.0
            )
            if crossings and hump.pos_m < crossings[-1][1]:  # side by side: one crossing
                last = crossings[-1]
                last[1], last[2] = max(last[1], hump.end_m), min(last[2], speed_kmh)
                last[3] = max(last[3], felt_g)
            else:
                crossings.append([hump.pos_m, hump.end_m, speed_kmh, felt_g])
        costs[edge_id] = drivers.hump_series_delay_s(
            limit_kmh,
            [c[2] for c in crossings],
            [c[1] - c[0] for c in crossings],
            [b[0] - a[1] for a, b in zip(crossings, crossings[1:])],
            model.decel_median_ms2,
            model.accel_median_ms2,
        ) + discomfort_s_per_g * sum(c[3] for c in crossings)
    return costs


def write_weight_file(
    path: Path,
    net: sumolib.net.Net,
    costs_s: Mapping[str, float],
    begin_s: float,
    end_s: float,
) -> Path:
    """Write SUMO edge weights (meandata format, attribute ``traveltime``, one interval
    from ``begin_s`` to ``end_s`` [s]): for each edge of ``costs_s``, its free-flow time
    (length over speed limit) plus its cost [s]. Edges without humps are left out, so SUMO
    keeps its own free-flow time for them."""
    root = ET.Element(
        "meandata",
        {
            "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
            "xsi:noNamespaceSchemaLocation": "http://sumo.dlr.de/xsd/meandata_file.xsd",
        },
    )
    interval = ET.SubElement(
        root, "interval", {"begin": f"{begin_s:.15g}", "end": f"{end_s:.15g}", "id": "humps"}
    )
    for edge_id in sorted(costs_s):
        edge = net.getEdge(edge_id)
        travel_time_s = edge.getLength() / edge.getSpeed() + costs_s[edge_id]
        ET.SubElement(interval, "edge", {"id": edge_id, "traveltime": f"{travel_time_s:.6f}"})
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


def with_hump_costs(
    scenario: Scenario, net: sumolib.net.Net, humps: Sequence[Hump], sumo_dir: Path
) -> Scenario:
    """The scenario of the hump run: with ``[routing] hump_aware``, its edge travel times
    (:func:`write_weight_file`) written into ``sumo_dir`` and loaded; else unchanged."""
    if not scenario.routing.hump_aware:
        return scenario
    path = write_weight_file(
        Path(sumo_dir) / WEIGHT_FILE,
        net,
        edge_hump_costs_s(scenario, net, humps),
        scenario.begin_s,
        scenario.end_s,
    )
    return replace(scenario, routing=replace(scenario.routing, weight_file=path))


def sumo_options(routing: Routing, out_dir: Path) -> list[str]:
    """The sumo options of ``routing``; the routes vehicles took go to
    ``<out_dir>/vehroutes.xml`` whenever route choice is configured (named without the run's
    prefix: SUMO's ``--output-prefix`` adds it)."""
    options: list[str] = []
    if routing.configured:
        options += [
            "--vehroute-output",
            str(Path(out_dir) / "vehroutes.xml"),
            "--vehroute-output.last-route",
            "true",
        ]
    if not routing.adapt_to_traffic:
        options += [
            "--device.rerouting.adaptation-interval",
            f"{FROZEN_ADAPTATION_INTERVAL_S:.15g}",
        ]
    if routing.rerouting_period_s is not None:
        options += [
            "--device.rerouting.probability",
            "1",
            "--device.rerouting.period",
            f"{routing.rerouting_period_s:.15g}",
        ]
    if routing.weight_file is not None:
        options += [
            "--weight-files",
            str(routing.weight_file),
            "--device.rerouting.init-with-loaded-weights",
            "true",
        ]
    return options


HUMP_RUN_OPTIONS = ("weight-files", "device.rerouting.init-with-loaded-weights")
"""The sumo options :func:`sumo_options` adds to the hump run only (with ``hump_aware``)."""


def reserved_options(routing: Routing) -> set[str]:
    """The sumo options (long names) humpsim sets for ``routing`` in either run, which a
    scenario's ``sumo.options`` must not set too."""
    names = {name.removeprefix("--") for name in sumo_options(routing, Path())[::2]}
    return names | (set(HUMP_RUN_OPTIONS) if routing.hump_aware else set())


def read_vehroutes(path: Path) -> pd.DataFrame:
    """SUMO's vehroute output (last routes): one row per arrived vehicle with its id, vType
    and route (edge ids separated by spaces)."""
    rows = []
    for _, element in ET.iterparse(path):
        if element.tag == "vehicle":
            route = element.find("route")
            if route is not None:
                rows.append((element.get("id"), element.get("type", ""), route.get("edges", "")))
            element.clear()
    return pd.DataFrame(rows, columns=["vehicle_id", "vtype", "route"])


ROUTE_CHOICE_COLUMNS = [
    "from_edge",
    "to_edge",
    "vtype",
    "route",
    "humped_edges",
    "baseline_vehicles",
    "humps_vehicles",
    "baseline_share",
    "humps_share",
]


def route_choice(routes: Mapping[str, pd.DataFrame], humped_edges: Iterable[str]) -> pd.DataFrame:
    """Vehicles per route in each run (``routes``: run label -> :func:`read_vehroutes`,
    labels "baseline" and "humps"), grouped by origin and destination edge and vType: one
    row per (from_edge, to_edge, vtype, route) with the number of its edges that have humps,
    the vehicles of each run that took it and their share of the run's vehicles of that
    vType between the same two edges."""
    humped = set(humped_edges)
    counts = []
    for label in ("baseline", "humps"):
        frame = routes[label]
        edges = frame.route.str.split()
        counts.append(
            pd.DataFrame(
                {
                    "from_edge": edges.str[0],
                    "to_edge": edges.str[-1],
                    "vtype": frame.vtype,
                    "route": frame.route,
                }
            )
            .value_counts()
            .rename(f"{label}_vehicles")
        )
    table = pd.concat(counts, axis=1).fillna(0).astype(int).reset_index()
    if table.empty:
        return pd.DataFrame(columns=ROUTE_CHOICE_COLUMNS)
    table["humped_edges"] = [sum(e in humped for e in r.split()) for r in table.route]
    for label in ("baseline", "humps"):
        per_od = table.groupby(["from_edge", "to_edge", "vtype"])[f"{label}_vehicles"].transform(
            "sum"
        )
        table[f"{label}_share"] = table[f"{label}_vehicles"] / per_od.where(per_od > 0, np.nan)
    return (
        table[ROUTE_CHOICE_COLUMNS]
        .sort_values(["from_edge", "to_edge", "vtype", "humped_edges", "route"])
        .reset_index(drop=True)
    )


STREET_COLUMNS = [
    "street",
    "humped",
    "baseline_vehicles",
    "humps_vehicles",
    "change_vehicles",
    "left_vehicles",
    "share_left",
    "joined_vehicles",
    "went_to",
]
"""``route_choice_streets.csv``: per street, the vehicles (arrived in both runs) whose route
used it in each run, those that used it without humps but not with them (``left``) and
their share, those that came to it, and the streets the leavers took instead."""


def street_diversion(
    routes: Mapping[str, pd.DataFrame], street_of: Mapping[str, str], humped_edges: Iterable[str]
) -> tuple[pd.DataFrame, dict]:
    """Where vehicles went: :data:`STREET_COLUMNS` per street, from the routes of each run
    (``routes`` as in :func:`route_choice`; ``street_of``: edge id -> street name, edges
    not listed their own street), over the vehicles that arrived in both runs; and the
    vehicles that left the humped streets for other routes: those whose route used a
    humped edge without humps and none with them (``vehicles`` of ``of``; ``not_arrived``:
    vehicles of the baseline's humped-street traffic still on their way, or never in, when
    the hump run ended; they are not counted as left)."""
    humped = set(humped_edges)
    base = routes["baseline"].set_index("vehicle_id").route
    humps = routes["humps"].set_index("vehicle_id").route
    common = base.index.intersection(humps.index, sort=False)

    def streets(route):
        return {street_of.get(e, e) for e in route.split()}

    users: dict[str, list[set]] = {}  # street -> [vehicles without humps, with humps]
    went: dict[str, dict[str, int]] = {}  # street left -> street taken instead -> vehicles
    for v in common:
        before, after = streets(base[v]), streets(humps[v])
        for street in before | after:
            used = users.setdefault(street, [set(), set()])
            if street in before:
                used[0].add(v)
            if street in after:
                used[1].add(v)
        for street in before - after:
            instead = went.setdefault(street, {})
            for other in after - before:
                instead[other] = instead.get(other, 0) + 1
    humped_streets = {street_of.get(e, e) for e in humped}
    rows = []
    for street in sorted(users):
        used_before, used_after = users[street]
        left = used_before - used_after
        instead = went.get(street, {})
        rows.append(
            {
                "street": street,
                "humped": street in humped_streets,
                "baseline_vehicles": len(used_before),
                "humps_vehicles": len(used_after),
                "change_vehicles": len(used_after) - len(used_before),
                "left_vehicles": len(left),
                "share_left": len(left) / len(used_before) if used_before else np.nan,
                "joined_vehicles": len(used_after - used_before),
                "went_to": "; ".join(
                    f"{name} {n}"
                    for name, n in sorted(instead.items(), key=lambda kv: (-kv[1], kv[0]))
                ),
            }
        )
    on_humps_before = {v for v in base.index if humped & set(base[v].split())}
    left = {v for v in on_humps_before & set(common) if not humped & set(humps[v].split())}
    moved = {
        "vehicles": len(left),
        "of": len(on_humps_before),
        "share": len(left) / len(on_humps_before) if on_humps_before else None,
        "not_arrived": len(on_humps_before - set(common)),
    }
    return pd.DataFrame(rows, columns=STREET_COLUMNS), moved


def write_route_choice(
    work: Path,
    sumo_dir: Path,
    scenario: Scenario,
    net: sumolib.net.Net,
    humps: Sequence[Hump],
    edges: pd.DataFrame | None = None,
    logit: Mapping | None = None,
) -> dict | None:
    """``route_choice.csv`` and ``route_choice_streets.csv`` (:func:`street_diversion`; the
    streets are those of ``edges``, the network report's edge table, columns ``edge_id``
    and ``street``) in ``work`` from both runs' vehroute outputs in ``sumo_dir``, and their
    summary for run.json (the options, the hump costs per edge, per run the arrived vehicles
    and those whose route has a humped edge, the vehicles that left the humped streets for
    other routes, and with ``logit`` (:func:`.logit_routes.route_demand`) its costs and run
    time); None when the scenario configures no route choice."""
    routing = scenario.routing
    if not routing.configured:
        return None
    humped = {h.edge_id for h in humps}
    routes = {
        label: read_vehroutes(Path(sumo_dir) / f"{label}.vehroutes.xml")
        for label in ("baseline", "humps")
    }
    table = route_choice(routes, humped)
    write_csv(table, Path(work) / "route_choice.csv")
    street_of = {} if edges is None else dict(zip(edges.edge_id, edges.street))
    streets, moved = street_diversion(routes, street_of, humped)
    write_csv(streets, Path(work) / "route_choice_streets.csv")
    fastest = routing.choice == "fastest"
    summary: dict = {
        "choice": routing.choice,
        "hump_aware": routing.hump_aware,
        "adapt_to_traffic": routing.adapt_to_traffic,
        "rerouting_period_s": routing.rerouting_period_s,
        "cost_ride_class": ROUTING_RIDE_CLASS if fastest else "each class its own",
        "edge_hump_costs_s": edge_hump_costs_s(scenario, net, humps) if routing.hump_aware else {},
        # the hump run's --weight-files (its command in run.json is the baseline's form)
        "weight_file": f"sumo/{WEIGHT_FILE}" if routing.hump_aware else None,
    }
    if logit is not None:
        summary["logit"] = {
            "theta_per_s": routing.logit_theta_per_s,
            "discomfort_s_per_g": routing.discomfort_s_per_g,
            "route_alternatives": routing.route_alternatives,
            "generalised_costs_s": logit["generalised_costs_s"],
            "duarouter_calls": logit["duarouter_calls"],
            "duarouter_s": logit["duarouter_s"],
        }
    for label, frame in routes.items():
        on_humps = frame.route.str.split().map(lambda edges: bool(humped & set(edges)))
        summary[label] = {
            "arrived_vehicles": int(len(frame)),
            "vehicles_on_humped_edges": int(on_humps.sum()),
        }
    summary["left_for_other_routes"] = moved
    summary["streets"] = [
        {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in row.items()}
        for row in streets.to_dict("records")
    ]
    return summary


def describe(summary: Mapping) -> str:
    """One line on the route choice of a :func:`write_route_choice` summary: the humped
    streets' traffic in both runs, and the vehicles that drove them without humps and took
    another route with them (vehicles still on their way at the end are not counted)."""
    base, humps = summary["baseline"], summary["humps"]
    moved = summary["left_for_other_routes"]
    share = "" if moved["share"] is None else f" ({100 * moved['share']:.1f} %)"
    return (
        f"route choice: on humped streets {base['vehicles_on_humped_edges']} of "
        f"{base['arrived_vehicles']} arrived vehicles without humps, "
        f"{humps['vehicles_on_humped_edges']} of {humps['arrived_vehicles']} with humps "
        f"(route_choice.csv); {moved['vehicles']} of the {moved['of']} that drove them "
        f"without humps left for other routes{share}"
        + (f", {moved['not_arrived']} still on their way" if moved["not_arrived"] else "")
        + " (route_choice_streets.csv)"
    )
