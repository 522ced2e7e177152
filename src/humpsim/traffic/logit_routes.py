"""Dispersed route choice (``[routing] choice = "logit"``): each vehicle draws its route
among alternatives by a logit of their generalised costs, with SUMO's duarouter.

Why duarouter and not the rerouting device: the device gives every vehicle its fastest
route (its ``--weights.random-factor`` spreads routes, but by a uniform distortion of every
edge that no share can be computed from), and keeps one travel time per edge for all
classes. duarouter's logit (``--route-choice-method logit``, SUMO's LogitCalculator) gives
route r of a vehicle's alternatives R the probability

    p_r = exp(-theta c_r) / sum_{s in R} exp(-theta c_s)

(``--logit.beta 0``: no commonality term; :func:`logit_shares`), from costs c [s] it
recomputes from loaded edge weights, and draws each vehicle's route from it; one duarouter
call per ride class gives each class its own hump costs. duaIterate (SUMO's iterative
assignment) would add a simulation per iteration to learn congested times; the humps'
costs are known beforehand, and residential streets are not congested, so one assignment
at free flow plus hump costs is enough.

The chain, per ride class of the generated demand given by origin and destination
(``[[demand.flow]]`` with two edges; flows with their route in full keep it, and route files
are left to SUMO as before), every call with the scenario's seed:

1. duarouter on the flows at free flow: draws the departures (a flow becomes vehicles) and
   the free-flow fastest route of each: the first alternative.
2. The same with every humped edge :data:`AVOID_HUMPS_PENALTY_S` slower: the fastest route
   around the humps, added when new. It is in the choice set whatever the humps cost, so
   the share that takes it grows from nothing as the humps' cost grows, without the jump
   of a route that joins the set only once it is the best.
3. The same with the edges' generalised costs (free-flow time plus, per hump, the median
   driver's time lost and ``discomfort_s_per_g`` times what it feels,
   :func:`~humpsim.traffic.routing.edge_hump_costs_s`): the best route (through some of
   the humps, or around them), added when new (``route_alternatives`` >= 3).
4. ``route_alternatives - 3`` more calls with the generalised costs disturbed per edge by
   a random factor in [1, :data:`ALTERNATIVES_RANDOM_FACTOR`) (``--weights.random-factor``):
   other routes near the best (another parallel street), each added when new, up to
   ``route_alternatives`` per vehicle.
5. With the alternatives fixed (``--skip-new-routes``), the logit probabilities and each
   vehicle's draw: once at free flow (the baseline's routes) and once with the generalised
   costs (the hump run's, with ``hump_aware``). Both calls draw from the same seed over the
   same alternatives, so a vehicle keeps its route unless the humps made it less likely
   (common random numbers: the difference between the runs is the humps, not the draw).

The vehicles keep the drawn routes (they get no rerouting device unless
``rerouting_period_s`` gives every vehicle one). Sources: SUMO documentation,
Demand/Dynamic_User_Assignment (route choice methods, logit) and duarouter's options;
LogitCalculator.h and RORouteDef.cpp (probabilities and the draw).
"""

from __future__ import annotations

import os
import subprocess
import time
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import sumolib
from numpy.typing import ArrayLike

from ..vehicles import RIDE_CLASSES
from .routing import edge_hump_costs_s, write_weight_file

if TYPE_CHECKING:
    from .humps import Hump
    from .scenario import Scenario

ALTERNATIVES_RANDOM_FACTOR = 1.5
"""duarouter's ``--weights.random-factor`` in the passes that look for further alternatives:
each edge's cost drawn anew in [1, 1.5) times its generalised cost (large enough to find the
second parallel street of a grid, small enough not to wander)."""

AVOID_HUMPS_PENALTY_S = 1e4
"""Time [s] added to each humped edge in the pass that looks for the route around the humps:
more than any detour in a town, so the route found crosses the fewest humped edges there
are (none where it can), the fastest such."""

WEIGHTS_END_S = 1e9
"""End [s] of the loaded cost interval: every departure lies inside it."""

RUNS = ("baseline", "humps")


def logit_shares(costs_s: ArrayLike, theta_per_s: float) -> np.ndarray:
    """Logit choice probabilities [-] of routes costing ``costs_s`` [s] (last axis: the
    alternatives) at dispersion ``theta_per_s`` [1/s]: exp(-theta c_r) / sum_s exp(-theta
    c_s), as SUMO's LogitCalculator with beta 0 computes them (Ben-Akiva and Lerman, Discrete
    Choice Analysis, MIT Press 1985, ch. 5)."""
    costs = np.asarray(costs_s, dtype=float)
    weights = np.exp(-theta_per_s * (costs - costs.min(axis=-1, keepdims=True)))
    return weights / weights.sum(axis=-1, keepdims=True)


def ride_classes_of_demand(scenario: Scenario) -> dict[str, list[str]]:
    """The generated demand's vTypes (those with a share) by ride class."""
    by_class: dict[str, list[str]] = {}
    for flow in scenario.flows:
        for vtype, share in flow.mix.items():
            if share > 0:
                ride_class = scenario.ride_class(vtype, scenario.vtypes[vtype]["vClass"])
                if vtype not in by_class.setdefault(ride_class, []):
                    by_class[ride_class].append(vtype)
    return by_class


def route_demand(
    scenario: Scenario,
    net: sumolib.net.Net,
    humps: Sequence[Hump],
    sumo_dir: Path,
) -> dict | None:
    """With ``[routing] choice = "logit"``, each run's routed demand in ``sumo_dir``
    (``<run>.routes.rou.xml``: vTypes and vehicles with their drawn routes, by departure;
    the alternatives with their costs and probabilities in ``<run>.<class>.alt.xml``) by the
    chain in the module's docstring; else None. Returns ``{"routes": {run: path},
    "generalised_costs_s": {ride class: {edge: cost}}, "duarouter_calls": n,
    "duarouter_s": wall-clock seconds}``. Raises ScenarioError when duarouter refuses the
    demand."""
    from .scenario import write_demand

    routing = scenario.routing
    chosen = tuple(f for f in scenario.flows if len(f.edges) == 2)
    if routing.choice != "logit" or not chosen:
        return None
    sumo_dir = Path(sumo_dir)
    started, calls = time.perf_counter(), 0
    # Flows given with their route in full keep it: SUMO gets them as flows, as before.
    kept = tuple(f for f in scenario.flows if len(f.edges) > 2)
    kept_file = write_demand(replace(scenario, flows=kept), sumo_dir / "logit.kept.rou.xml")
    parts: dict[str, list[Path]] = {run: [] if kept_file is None else [kept_file] for run in RUNS}
    costs_by_class = {}
    for ride_class, vtypes in ride_classes_of_demand(replace(scenario, flows=chosen)).items():
        tag = f"logit.{ride_class}"
        flows = tuple(
            replace(f, mix={v: s for v, s in f.mix.items() if v in vtypes and s > 0})
            for f in chosen
        )
        demand = write_demand(
            replace(scenario, flows=tuple(f for f in flows if f.mix)),
            sumo_dir / f"{tag}.demand.rou.xml",
        )
        assert demand is not None  # the class has flows with a share
        # Vehicles of no ride model are not slowed by humps: they see no hump costs.
        costs = (
            {}
            if ride_class not in RIDE_CLASSES
            else edge_hump_costs_s(scenario, net, humps, ride_class, routing.discomfort_s_per_g)
        )
        costs_by_class[ride_class] = costs
        weights = write_weight_file(
            sumo_dir / f"{tag}.edge-costs.xml", net, costs, scenario.begin_s, WEIGHTS_END_S
        )
        avoiding = write_weight_file(
            sumo_dir / f"{tag}.avoid-humps.xml",
            net,
            {edge: AVOID_HUMPS_PENALTY_S for edge in costs},
            scenario.begin_s,
            WEIGHTS_END_S,
        )
        passes = [[], ["-w", str(avoiding)], ["-w", str(weights)]]
        random = ["-w", str(weights), "--weights.random-factor", f"{ALTERNATIVES_RANDOM_FACTOR:g}"]
        alternatives = sumo_dir / f"{tag}.pass0.alt.xml"
        _duarouter(scenario, demand, passes[0], os.devnull, alternatives)
        calls += 1
        if next(ET.parse(alternatives).getroot().iter("vehicle"), None) is None:
            continue  # a rare class's flows drew no departure in the window
        for k in range(1, routing.route_alternatives):
            found = sumo_dir / f"{tag}.pass{k}.alt.xml"
            _duarouter(scenario, alternatives, passes[k] if k < 3 else random, os.devnull, found)
            calls += 1
            alternatives = found
        _draw(scenario, routing, alternatives, weights, sumo_dir, tag, parts)
        calls += len(RUNS)
    routed = {run: _merge(parts[run], sumo_dir / f"{run}.routes.rou.xml") for run in RUNS}
    return {
        "routes": routed,
        "generalised_costs_s": costs_by_class,
        "duarouter_calls": calls,
        "duarouter_s": time.perf_counter() - started,
    }


def _draw(scenario, routing, alternatives, weights, sumo_dir, tag, parts):
    """Each run's logit probabilities over the fixed ``alternatives`` and each vehicle's draw
    (the baseline's at free flow, the hump run's by generalised cost with ``hump_aware``),
    appended to ``parts``."""
    for run in RUNS:
        costed = run == "humps" and routing.hump_aware
        routes = sumo_dir / f"{run}.{tag}.rou.xml"
        extra = ["--skip-new-routes", *(["-w", str(weights)] if costed else [])]
        _duarouter(scenario, alternatives, extra, routes, sumo_dir / f"{run}.{tag}.alt.xml")
        parts[run].append(routes)


def _duarouter(scenario, routes, extra, output, alternatives_output):
    routing = scenario.routing
    command = [
        sumolib.checkBinary("duarouter"),
        "-n",
        str(scenario.net),
        "-r",
        str(routes),
        "-o",
        str(output),
        "--alternatives-output",
        str(alternatives_output),
        "--route-choice-method",
        "logit",
        "--logit.beta",
        "0",
        "--logit.theta",
        f"{routing.logit_theta_per_s:.15g}",
        "--max-alternatives",
        str(routing.route_alternatives),
        "--keep-all-routes",
        "true",
        "--weights.expand",
        "true",
        "--seed",
        str(scenario.seed),
        "--begin",
        f"{scenario.begin_s:.15g}",
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        *extra,
    ]
    result = subprocess.run(command, capture_output=True, text=True, env=os.environ)
    if result.returncode != 0:
        from .scenario import ScenarioError

        errors = [line for line in result.stderr.splitlines() if line.startswith("Error")]
        raise ScenarioError(
            f"{scenario.path}: routing.choice: duarouter refused the demand: "
            + (errors[0] if errors else result.stderr.strip().splitlines()[-1])
        )


def _merge(paths: Sequence[Path], out: Path) -> Path:
    """One route file from duarouter's per-class outputs and the kept flows: every vType
    once, the flows (they start at the begin), then every vehicle by departure (stable: a
    class's own order kept); without duarouter's header comment (it names the run's folder:
    the baseline cache hashes this file)."""
    vtypes: dict[str, ET.Element] = {}
    flows, vehicles = [], []
    for path in paths:
        for element in ET.parse(path).getroot():
            if element.tag == "vType":
                vtypes.setdefault(element.get("id", ""), element)
            else:
                (flows if element.tag == "flow" else vehicles).append(element)
    vehicles.sort(key=lambda v: float(v.get("depart", "0")))
    root = ET.Element(
        "routes",
        {
            "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
            "xsi:noNamespaceSchemaLocation": "http://sumo.dlr.de/xsd/routes_file.xsd",
        },
    )
    root.extend([*vtypes.values(), *flows, *vehicles])
    ET.indent(root, space="    ")
    ET.ElementTree(root).write(out, encoding="UTF-8", xml_declaration=True)
    return out


def read_alternatives(path: Path) -> list[dict]:
    """duarouter's alternatives output: per vehicle its id, vType, departure [s] and
    alternatives (edges, cost [s], probability [-]), in the file's order."""
    rows = []
    for vehicle in ET.parse(path).getroot().iter("vehicle"):
        rows.append(
            {
                "vehicle_id": vehicle.get("id"),
                "vtype": vehicle.get("type"),
                "depart_s": float(vehicle.get("depart", "nan")),
                "routes": [
                    (r.get("edges"), float(r.get("cost")), float(r.get("probability")))
                    for r in vehicle.iter("route")
                ],
            }
        )
    return rows
