"""Route choice that sees the humps (traffic/routing.py), with the real SUMO (libsumo) on the
bypass network: a humped main street A -> B and a parallel street 80 m longer.

Expected route choices come from hand-computed free-flow times of both routes (lane lengths
and speeds of the network, SUMO's 1.5 s penalty per minor link) and from the hump costs by
the kinematics of braking and re-accelerating, written out here independently of the code.
"""

from __future__ import annotations

import importlib.util
import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumo  # noqa: F401  before sumolib: SUMO_HOME is the wheel's
import sumolib

from humpsim import drivers
from humpsim.profiles import make_profile
from humpsim.traffic import humps as hump_files
from humpsim.traffic import routing
from humpsim.traffic import scenario as scenario_files
from humpsim.traffic.run import run_scenario
from humpsim.vehicles import get_vehicle

ROOT = Path(__file__).resolve().parents[1]
BYPASS = ROOT / "networks" / "bypass.net.xml"
# These tests check SUMO's routing by the hump costs, not the driver model: one fixed model
# (the earlier anchors' fit) keeps their hand-computed costs and detours apart.
ROUTING_TEST_MODEL = "guideline-anchors"
HUMP = {"profile_name": "sinusoidal", "height_m": 0.10, "length_m": 3.7}

MAIN_ROUTE = "WA AB BE"
PARALLEL_ROUTE = "WA APA PAPB PBB BE"
# Lanes of each route, the internal lanes through the junctions found in the network's
# connections: the left turn W -> A -> PA crosses the oncoming lane in two parts (:A_5_0,
# :A_6_0). Minor links (SUMO's link state "m": the turning driver yields) on the parallel
# route: into :A_5_0, from :A_5_0 into :A_6_0, PAPB -> PBB at PB, and PBB -> BE at B.
MAIN_LANES = ["WA_0", ":A_4_0", "AB_0", ":B_4_0", "BE_0"]
PARALLEL_LANES = [
    "WA_0",
    ":A_5_0",
    ":A_6_0",
    "APA_0",
    ":PA_4_0",
    "PAPB_0",
    ":PB_4_0",
    "PBB_0",
    ":B_1_0",
    "BE_0",
]
PARALLEL_MINOR_LINKS = 4
MINOR_PENALTY_S = 1.5  # sumo --weights.minor-penalty, its default


def free_flow_time_s(lanes, minor_links):
    """A route's free-flow time [s] for a car at the limits: each lane's length over its
    speed limit, plus the minor-link penalties."""
    net = sumolib.net.readNet(str(BYPASS), withInternal=True)
    return (
        sum(net.getLane(lane).getLength() / net.getLane(lane).getSpeed() for lane in lanes)
        + minor_links * MINOR_PENALTY_S
    )


def detour_extra_s():
    return free_flow_time_s(PARALLEL_LANES, PARALLEL_MINOR_LINKS) - free_flow_time_s(MAIN_LANES, 0)


def kinematic_hump_cost_s(v0_ms, v_ms, decel_ms2, accel_ms2, length_m):
    """Time lost at one hump, from the motion itself: brake from v0 to v, cross at v,
    accelerate back to v0; against cruising the same distance at v0."""
    time_s = (v0_ms - v_ms) / decel_ms2 + length_m / v_ms + (v0_ms - v_ms) / accel_ms2
    distance_m = (
        (v0_ms**2 - v_ms**2) / (2 * decel_ms2) + length_m + (v0_ms**2 - v_ms**2) / (2 * accel_ms2)
    )
    return time_s - distance_m / v0_ms


def expected_hump_cost_s():
    """The median car's cost at one test hump from the 50 km/h limit (crossing speed from
    the driver model, the time lost from the kinematics above)."""
    model = drivers.driver_model(ROUTING_TEST_MODEL)
    profile = make_profile("sinusoidal", HUMP["height_m"], HUMP["length_m"])
    limit_ms = sumolib.net.readNet(str(BYPASS)).getEdge("AB").getSpeed()
    crossing_kmh = min(model.median_crossing_speed_kmh(profile, get_vehicle("passenger")), 50.0)
    return kinematic_hump_cost_s(
        limit_ms,
        crossing_kmh / 3.6,
        model.decel_median_ms2,
        model.accel_median_ms2,
        HUMP["length_m"],
    )


def test_detour_time_is_what_sumo_routes_by():
    # The hand computation above is what SUMO's router charges for the two routes.
    import libsumo

    libsumo.start(["sumo", "-n", str(BYPASS)])
    try:
        main = libsumo.simulation.findRoute("WA", "BE")
        libsumo.edge.adaptTraveltime("AB", 1e4)
        parallel = libsumo.simulation.findRoute("WA", "BE")
    finally:
        libsumo.close()
    assert " ".join(main.edges) == MAIN_ROUTE
    assert " ".join(parallel.edges) == PARALLEL_ROUTE
    # 1 ms: lengths and speeds are stored with 2 decimals, SUMO sums doubles
    assert main.travelTime == pytest.approx(free_flow_time_s(MAIN_LANES, 0), abs=1e-3)
    assert parallel.travelTime == pytest.approx(
        free_flow_time_s(PARALLEL_LANES, PARALLEL_MINOR_LINKS), abs=1e-3
    )


def test_hump_cost_is_braking_crossing_and_reaccelerating():
    # The guideline-anchors preset's rates (1.3 and 1.0 m/s^2), the median car's speed.
    model = drivers.driver_model("guideline-anchors")
    profile, car = make_profile("sinusoidal", 0.10, 4.0), get_vehicle("passenger")
    crossing_kmh = model.median_crossing_speed_kmh(profile, car)
    # By hand: from 13.889 m/s to v at 1.3 m/s^2, 4 m at v, back at 1.0 m/s^2, against
    # the same distance at 13.889 m/s.
    assert routing.hump_time_cost_s(profile, car, model, 50.0) == pytest.approx(
        kinematic_hump_cost_s(50 / 3.6, crossing_kmh / 3.6, 1.3, 1.0, 4.0), rel=1e-12
    )
    # A class whose drivers tolerate four times as much crosses faster: it loses less.
    tolerant = drivers.driver_model("guideline-anchors", {"class_tolerance_factors": {"bus": 4.0}})
    bus = get_vehicle("bus")
    assert routing.hump_time_cost_s(profile, bus, tolerant, 50.0, "bus") < (
        routing.hump_time_cost_s(profile, bus, model, 50.0, "bus")
    )


def time_lost_by_integration_s(v0_ms, humps, decel_ms2, accel_ms2):
    """The time lost along a street with ``humps`` ((start_m, end_m, crossing speed m/s)),
    by integrating dx / v(x) numerically: at each x the driver's speed is the lowest of v0,
    the speed from which it can still brake at b to the next hump's crossing speed, and the
    speed it has regained at a since the last hump; on a hump, its crossing speed."""
    x = np.linspace(-300.0, humps[-1][1] + 300.0, 2_000_001)
    v = np.full_like(x, v0_ms)
    for start, end, crossing in humps:
        ahead = x < start
        v[ahead] = np.minimum(v[ahead], np.sqrt(crossing**2 + 2 * decel_ms2 * (start - x[ahead])))
        past = x > end
        v[past] = np.minimum(v[past], np.sqrt(crossing**2 + 2 * accel_ms2 * (x[past] - end)))
        on = (x >= start) & (x <= end)
        v[on] = np.minimum(v[on], crossing)
    return np.trapezoid(1 / v, x) - (x[-1] - x[0]) / v0_ms


def test_a_series_of_humps_costs_what_the_motion_between_them_costs():
    v0_kmh, b, a = 50.0, 1.3, 1.0
    # Two 4 m humps crossed at 25 km/h, 80 m apart: the driver gets back to 42.4 km/h only.
    # By hand: v_p^2 = (2 x 1.3 x 80 + 2.3 x 6.9444^2) / 2.3, v_p = 11.7754 m/s; the gap
    # costs 4.8310 / 1.0 + 4.8310 / 1.3 - 80 / 13.8889 = 2.7872 s, braking to the first hump
    # 1.3355 s, re-accelerating after the last 1.7361 s, crossing both 0.576 s: 6.4348 s,
    # not the 6.718 s of two isolated humps.
    two = drivers.hump_series_delay_s(v0_kmh, [25.0, 25.0], [4.0, 4.0], [80.0], b, a)
    assert two == pytest.approx(6.4348, abs=2e-4)  # the hand calculation's 4 decimals
    assert 2 * kinematic_hump_cost_s(v0_kmh / 3.6, 25 / 3.6, b, a, 4.0) == pytest.approx(
        6.718, abs=2e-3
    )
    # Mixed designs (20 and 35 km/h) at 60 m and 200 m, against the integrated motion;
    # 1e-3 s: the integration's 0.4 mm grid.
    speeds, lengths, gaps = [20.0, 35.0, 25.0], [3.7, 6.0, 4.0], [60.0, 200.0]
    starts = [0.0, 3.7 + 60.0, 3.7 + 60.0 + 6.0 + 200.0]
    humps = [(x, x + L, v / 3.6) for x, L, v in zip(starts, lengths, speeds)]
    assert drivers.hump_series_delay_s(v0_kmh, speeds, lengths, gaps, b, a) == pytest.approx(
        time_lost_by_integration_s(v0_kmh / 3.6, humps, b, a), abs=1e-3
    )
    # One hump: the isolated cost.
    assert drivers.hump_series_delay_s(v0_kmh, [25.0], [4.0], [], b, a) == pytest.approx(
        kinematic_hump_cost_s(v0_kmh / 3.6, 25 / 3.6, b, a, 4.0), rel=1e-12
    )


def bypass_scenario(
    tmp_path,
    name,
    humps,
    routing_table="",
    route_file=False,
    car="steady",
    net=BYPASS,
    duration_s=400,
    vehicles_per_hour=120,
):
    """A bypass scenario: ``humps`` test humps evenly along AB (585.6 m), both ways, and
    cars at exactly the limit (speedFactor 1, speedDev 0: every car sees the same times)
    from W to E."""
    humps_path = tmp_path / f"{name}.humps.add.xml"
    spacing_m = 585.6 / humps
    hump_files.place_command(
        net,
        ["AB"],
        spacing_m,
        HUMP["profile_name"],
        HUMP["height_m"],
        HUMP["length_m"],
        {},
        spacing_m / 2,
        True,
        humps_path,
    )
    if route_file:
        routes = tmp_path / f"{name}.rou.xml"
        routes.write_text(
            '<routes>\n    <vType id="fixed" vClass="passenger" speedFactor="1" speedDev="0"/>\n'
            f'    <route id="main" edges="{MAIN_ROUTE}"/>\n'
            '    <flow id="fixed" type="fixed" route="main" begin="0" end="300" period="30"'
            ' departSpeed="max"/>\n</routes>\n'
        )
        demand = f'[sumo]\nnet = "{net}"\nroute_files = ["{routes}"]\n'
    else:
        demand = f"""[sumo]
net = "{net}"

[vtypes.steady]
vClass = "passenger"
speedFactor = 1
speedDev = 0

[[demand.flow]]
id = "through"
edges = ["WA", "BE"]
vehicles_per_hour = {vehicles_per_hour}
mix = {{ {car} = 1.0 }}
"""
    path = tmp_path / f"{name}.toml"
    path.write_text(
        f'name = "{name}"\nduration_s = {duration_s}\n\n[humps]\nfile = "{humps_path}"\n\n'
        f'[driver]\nmodel = "{ROUTING_TEST_MODEL}"\n\n'
        f"[corridor]\nedges = {MAIN_ROUTE.split()!r}\n\n{routing_table}\n{demand}".replace("'", '"')
    )
    return path


def routes_taken(out_dir, label):
    tree = ET.parse(Path(out_dir) / "sumo" / f"{label}.vehroutes.xml")
    return [v.find("route").get("edges") for v in tree.getroot().iter("vehicle")]


@pytest.fixture(scope="module")
def four_humps(tmp_path_factory):
    """Four humps on the main street: hump-aware routing on (with and without the device
    learning from the traffic), off (routing at free flow), and no [routing] at all."""
    tmp = tmp_path_factory.mktemp("four-humps")
    aware = bypass_scenario(tmp, "aware", 4, "[routing]\nhump_aware = true\n")
    blind = bypass_scenario(tmp, "blind", 4, "[routing]\nadapt_to_traffic = false\n")
    frozen = bypass_scenario(
        tmp, "frozen", 4, "[routing]\nhump_aware = true\nadapt_to_traffic = false\n"
    )
    plain = bypass_scenario(tmp, "plain", 4)
    runs = {"aware": aware, "blind": blind, "frozen": frozen, "plain": plain}
    return {
        name: run_scenario(path, tmp / f"out-{name}", progress=False, plots=False).out_dir
        for name, path in runs.items()
    }


def test_humps_costing_more_than_the_detour_divert_every_car(four_humps):
    # 4 x 4.5 s = 18 s of humps against a detour of 13.9 s: 4 s apart, far more than the
    # spread of any car's times at speedFactor 1.
    assert 4 * expected_hump_cost_s() > detour_extra_s() + 3.0
    routes = routes_taken(four_humps["aware"], "humps")
    assert len(routes) >= 8
    assert set(routes) == {PARALLEL_ROUTE}
    assert set(routes_taken(four_humps["frozen"], "humps")) == {PARALLEL_ROUTE}
    # ... and nobody in the baseline, which has no humps.
    assert set(routes_taken(four_humps["aware"], "baseline")) == {MAIN_ROUTE}
    table = pd.read_csv(four_humps["aware"] / "route_choice.csv")
    row = table.set_index("route").loc[PARALLEL_ROUTE]
    assert (row.baseline_share, row.humps_share) == (0.0, 1.0)
    assert row.humped_edges == 0
    summary = json.loads((four_humps["aware"] / "run.json").read_text())["routing"]
    assert summary["humps"]["vehicles_on_humped_edges"] == 0
    arrived = summary["baseline"]["arrived_vehicles"]
    assert routing.describe(summary).startswith(
        f"route choice: on humped streets {arrived} of {arrived} arrived vehicles "
        f"without humps, 0 of {len(routes)} with humps"
    )
    assert (
        summary["baseline"]["vehicles_on_humped_edges"] == summary["baseline"]["arrived_vehicles"]
    )
    # the loaded cost of AB and of BA (both directions): four humps each
    for edge in ("AB", "BA"):
        # 1 %: the isolated-hump cost against the kinematics, rounding in the envelope only
        assert summary["edge_hump_costs_s"][edge] == pytest.approx(
            4 * expected_hump_cost_s(), rel=0.01
        )


def test_without_hump_aware_routing_nobody_diverts(four_humps):
    # Routing at free flow, neither told the humps' costs nor learning them from the traffic.
    assert set(routes_taken(four_humps["blind"], "humps")) == {MAIN_ROUTE}
    for name in ("blind", "plain"):
        assert not (four_humps[name] / "sumo" / "humps.edge-weights.xml").exists()
    # Without [routing] there is no route output: the run is as it always was. (SUMO's
    # rerouting device, which routes trips given by first and last edge, still learns the
    # humps' delays from the traffic slowed on the main street after a few minutes:
    # docs/routing.md; the first cars know nothing of them.)
    plain = four_humps["plain"]
    assert not (plain / "sumo" / "humps.vehroutes.xml").exists()
    assert json.loads((plain / "run.json").read_text())["routing"] is None
    trips = sorted(
        ET.parse(plain / "sumo" / "humps.tripinfo.xml").getroot(),
        key=lambda t: float(t.get("depart")),
    )
    # tripinfo counts from the depart position (a car length in); the parallel route is
    # 2 x 25.6 m of edges and longer turns (68.9 m) longer
    main_length_m = 142.8 + 14.4 + 585.6 + 14.4 + 142.8
    assert main_length_m - 10 < float(trips[0].get("routeLength")) <= main_length_m


def test_baseline_is_unaffected_by_hump_aware_routing(four_humps):
    def trips(name):
        root = ET.parse(four_humps[name] / "sumo" / "baseline.tripinfo.xml").getroot()
        return {t.get("id"): (t.get("duration"), t.get("routeLength")) for t in root}

    assert trips("aware") == trips("plain")
    assert len(trips("plain")) >= 8


def test_drivers_faster_than_the_break_even_speed_factor_divert(tmp_path):
    # Cars of SUMO's default speed spread (speedFactor N(1, 0.1)), routing at free flow plus
    # the costs of four humps. The device charges an edge the larger of its loaded time and
    # the car's own free-flow time, so a car with speedFactor f <= 1 sees
    #   main(f) = (main lanes but AB) / f + max(AB at the limit + humps, AB / f)
    #   parallel(f) = (parallel lanes) / f + 4 minor links x 1.5 s
    # and diverts when f exceeds the f* where the two are equal; faster cars see the times
    # at the limit, as f = 1.
    net = sumolib.net.readNet(str(BYPASS), withInternal=True)

    def lanes_s(lanes):
        return sum(net.getLane(lane).getLength() / net.getLane(lane).getSpeed() for lane in lanes)

    ab_s = lanes_s(["AB_0"])
    main_rest_s = lanes_s([lane for lane in MAIN_LANES if lane != "AB_0"])
    loaded_ab_s = ab_s + 4 * expected_hump_cost_s()
    parallel_s = lanes_s(PARALLEL_LANES)
    penalties_s = PARALLEL_MINOR_LINKS * MINOR_PENALTY_S
    # main(f) = parallel(f) with AB at its loaded time: (parallel - main rest) / f = ...
    break_even = (parallel_s - main_rest_s) / (loaded_ab_s - penalties_s)
    assert ab_s / break_even < loaded_ab_s  # AB's loaded time is the larger at f*
    assert 0.85 < break_even < 0.97  # a share of the cars on each side
    path = bypass_scenario(
        tmp_path, "spread", 4, "[routing]\nhump_aware = true\nadapt_to_traffic = false\n", car="car"
    )
    out = run_scenario(path, tmp_path / "out", progress=False, plots=False).out_dir
    root = ET.parse(out / "sumo" / "humps.vehroutes.xml").getroot()
    cars = [(float(v.get("speedFactor")), v.find("route").get("edges")) for v in root]
    # 0.005: speedFactor is written with 4 decimals, the network's lengths with 2
    clear = [(f, route) for f, route in cars if abs(f - break_even) > 0.005]
    assert sum(f > break_even for f, _ in clear) >= 5
    assert sum(f < break_even for f, _ in clear) >= 2
    for f, route in clear:
        assert route == (PARALLEL_ROUTE if f > break_even else MAIN_ROUTE), f


def test_humps_costing_less_than_the_detour_keep_every_car(tmp_path):
    # One hump, 4.5 s, against the 13.9 s detour.
    assert expected_hump_cost_s() < detour_extra_s() - 3.0
    path = bypass_scenario(tmp_path, "one", 1, "[routing]\nhump_aware = true\n")
    out = run_scenario(path, tmp_path / "out", progress=False, plots=False).out_dir
    routes = routes_taken(out, "humps")
    assert len(routes) >= 8
    assert set(routes) == {MAIN_ROUTE}


def test_rerouting_device_takes_fixed_routes_off_the_humps(tmp_path):
    # Vehicles with a route given in full keep it, unless a rerouting device reroutes them.
    fixed = bypass_scenario(tmp_path, "fixed", 4, "[routing]\nhump_aware = true\n", route_file=True)
    rerouted = bypass_scenario(
        tmp_path,
        "rerouted",
        4,
        "[routing]\nhump_aware = true\nrerouting_period_s = 5\n",
        route_file=True,
    )
    kept = run_scenario(fixed, tmp_path / "out-fixed", progress=False, plots=False).out_dir
    moved = run_scenario(rerouted, tmp_path / "out-moved", progress=False, plots=False).out_dir
    assert set(routes_taken(kept, "humps")) == {MAIN_ROUTE}
    assert set(routes_taken(moved, "humps")) == {PARALLEL_ROUTE}
    assert set(routes_taken(moved, "baseline")) == {MAIN_ROUTE}


def test_route_choice_counts_vehicles_per_route_and_origin_destination():
    vtypes = ["car", "car", "car", "bus"]
    routes = {
        "baseline": pd.DataFrame(
            {
                "vehicle_id": list("abcd"),
                "vtype": vtypes,
                "route": ["x h y", "x h y", "u v", "x h y"],
            }
        ),
        "humps": pd.DataFrame(
            {
                "vehicle_id": list("abcd"),
                "vtype": vtypes,
                "route": ["x h y", "x p y", "u v", "x h y"],
            }
        ),
    }
    table = routing.route_choice(routes, {"h"})
    bus = table[table.vtype == "bus"].iloc[0]
    assert (bus.route, bus.baseline_vehicles, bus.humps_vehicles, bus.humps_share) == (
        "x h y",
        1,
        1,
        1.0,
    )
    table = table[table.vtype == "car"].set_index("route")
    assert table.loc["x h y", ["baseline_vehicles", "humps_vehicles"]].tolist() == [2, 1]
    assert table.loc["x p y", ["baseline_vehicles", "humps_vehicles"]].tolist() == [0, 1]
    assert table.loc["x h y", ["baseline_share", "humps_share"]].tolist() == [1.0, 0.5]
    assert table.loc["u v", "humps_share"] == 1.0
    assert table.humped_edges.to_dict() == {"u v": 0, "x h y": 1, "x p y": 0}


@pytest.mark.parametrize(
    ("table", "message"),
    [
        ("[routing]\nhump_aware = 1\n", "routing.hump_aware: input should be a valid boolean"),
        ("[routing]\nrerouting_period_s = 0\n", "routing.rerouting_period_s: input should be"),
        ("[routing]\nreroute = true\n", "routing.reroute: unknown field"),
        ('[routing]\nchoice = "best"\n', "routing.choice: input should be 'fastest' or 'logit'"),
        ("[routing]\nlogit_theta_per_s = 0\n", "routing.logit_theta_per_s: input should be"),
        ("[routing]\nroute_alternatives = 1\n", "routing.route_alternatives: input should be"),
    ],
)
def test_bad_routing_tables_are_one_line_errors(tmp_path, table, message):
    path = bypass_scenario(tmp_path, "bad", 1, table)
    with pytest.raises(scenario_files.ScenarioError, match=message.replace(".", r"\.")):
        scenario_files.load_scenario(path)


def test_sumo_options_humpsim_sets_for_routing_are_refused_in_sumo_options(tmp_path):
    path = bypass_scenario(tmp_path, "twice", 1, "[routing]\nhump_aware = true\n")
    path.write_text(
        path.read_text().replace("[sumo]\n", '[sumo]\noptions = ["--weight-files", "mine.xml"]\n')
    )
    with pytest.raises(ValueError, match=r"sumo\.options\[0\]: '--weight-files' sets an option"):
        run_scenario(path, tmp_path / "out", progress=False)


def test_a_cached_baseline_keeps_its_routes(tmp_path):
    path = bypass_scenario(tmp_path, "cached", 4, "[routing]\nhump_aware = true\n")
    cache = tmp_path / "cache"
    first = run_scenario(path, tmp_path / "a", progress=False, plots=False, baseline_cache=cache)
    again = run_scenario(path, tmp_path / "b", progress=False, plots=False, baseline_cache=cache)
    assert again.metadata["baseline"]["cached"]
    assert (first.out_dir / "route_choice.csv").read_text() == (
        again.out_dir / "route_choice.csv"
    ).read_text()
    assert set(routes_taken(again.out_dir, "baseline")) == {MAIN_ROUTE}


# --- dispersed route choice: [routing] choice = "logit" (traffic/logit_routes.py) ----------

THETA_PER_S = 0.1
DISCOMFORT_S_PER_G = 10.0


def logit_table(theta=THETA_PER_S, discomfort=DISCOMFORT_S_PER_G, hump_aware=True):
    return (
        f'[routing]\nchoice = "logit"\nhump_aware = {str(hump_aware).lower()}\n'
        f"logit_theta_per_s = {theta}\ndiscomfort_s_per_g = {discomfort}\n"
        "route_alternatives = 2\nadapt_to_traffic = false\n"
    )


def felt_at_hump_g():
    """What the median car feels at the test hump: the driver model's envelope (the ride
    model's peak response, running maximum over speed) at its crossing speed."""
    model = drivers.driver_model(ROUTING_TEST_MODEL)
    profile = make_profile("sinusoidal", HUMP["height_m"], HUMP["length_m"])
    car = get_vehicle("passenger")
    crossing_kmh = min(model.median_crossing_speed_kmh(profile, car), 50.0)
    envelope = drivers.acceleration_envelope(profile, car, metric=model.response_metric)
    return float(np.interp(crossing_kmh, envelope.speeds_kmh, envelope.envelope_g))


def routed(tmp_path, name, humps, table, net=BYPASS, vehicles_per_hour=2400, duration_s=3600):
    """The logit chain on a bypass scenario without simulating it: the drawn routes of each
    run, and duarouter's alternatives (costs and probabilities) of the hump run."""
    from humpsim.traffic import logit_routes

    path = bypass_scenario(
        tmp_path,
        name,
        humps,
        table,
        net=net,
        duration_s=duration_s,
        vehicles_per_hour=vehicles_per_hour,
    )
    scenario = scenario_files.load_scenario(path)
    network = hump_files.load_net(scenario.net)
    placed = scenario_files.read_scenario_humps(scenario, network)
    out = tmp_path / f"sumo-{name}"
    out.mkdir()
    result = logit_routes.route_demand(scenario, network, placed, out)
    drawn = {
        run: [v.find("route").get("edges") for v in ET.parse(p).getroot().iter("vehicle")]
        for run, p in result["routes"].items()
    }
    alternatives = logit_routes.read_alternatives(out / "humps.logit.passenger.alt.xml")
    return drawn, alternatives, result


def hand_logit_parallel_share(humps, theta=THETA_PER_S, discomfort=DISCOMFORT_S_PER_G):
    """The share of cars at the limit that take the parallel street, by hand: the logit of
    the two routes' generalised costs, the main street's free-flow time plus per hump the
    time lost (the kinematics) and the discomfort weight times what the median car feels."""
    main_s = free_flow_time_s(MAIN_LANES, 0) + humps * (
        expected_hump_cost_s() + discomfort * felt_at_hump_g()
    )
    parallel_s = free_flow_time_s(PARALLEL_LANES, PARALLEL_MINOR_LINKS)
    return 1.0 / (1.0 + np.exp(-theta * (main_s - parallel_s))), main_s, parallel_s


def test_logit_shares_are_the_logit_formula():
    from humpsim.traffic.logit_routes import logit_shares

    # By hand: routes of 60, 70 and 80 s at theta 0.1/s: weights 1, e^-1, e^-2.
    weights = np.array([1.0, np.exp(-1.0), np.exp(-2.0)])
    assert logit_shares([60.0, 70.0, 80.0], 0.1) == pytest.approx(weights / weights.sum())
    # Only differences count; equal costs share equally.
    assert logit_shares([1000.0, 1000.0], 0.3) == pytest.approx([0.5, 0.5])


@pytest.mark.parametrize("humps", [2, 3, 4])
def test_logit_diversion_is_the_hand_computed_logit_share(tmp_path, humps):
    share, main_s, parallel_s = hand_logit_parallel_share(humps)
    assert 0.05 < share < 0.95  # a partial diversion, neither none nor all
    drawn, alternatives, _ = routed(tmp_path, f"logit{humps}", humps, logit_table())
    # duarouter's costs are the hand-computed ones, and its probabilities their logit.
    # 0.01 s: duarouter writes costs with 2 decimals (the network's lengths have 2 too);
    # 2e-4: a 0.005 s change of a cost moves the share by theta p (1 - p) 0.005 s < 1e-4.
    vehicle = alternatives[0]
    costs = {edges: cost for edges, cost, _ in vehicle["routes"]}
    assert costs[MAIN_ROUTE] == pytest.approx(main_s, abs=0.01)
    assert costs[PARALLEL_ROUTE] == pytest.approx(parallel_s, abs=0.01)
    probability = {edges: p for edges, _, p in vehicle["routes"]}
    assert probability[PARALLEL_ROUTE] == pytest.approx(share, abs=2e-4)
    # The drawn routes: the share of about 2400 cars within 4 binomial standard errors.
    taken = drawn["humps"]
    n = len(taken)
    assert n > 2000
    observed = taken.count(PARALLEL_ROUTE) / n
    assert observed == pytest.approx(
        probability[PARALLEL_ROUTE], abs=4 * np.sqrt(share * (1 - share) / n)
    )
    # Without humps (the baseline) the same logit of the free-flow times: 13.9 s of detour.
    baseline_share = 1.0 / (
        1.0 + np.exp(THETA_PER_S * (parallel_s - free_flow_time_s(MAIN_LANES, 0)))
    )
    observed = drawn["baseline"].count(PARALLEL_ROUTE) / n
    assert observed == pytest.approx(
        baseline_share, abs=4 * np.sqrt(baseline_share * (1 - baseline_share) / n)
    )
    # Common random numbers: nobody takes the main street with humps who left it without.
    moved_back = sum(
        b == PARALLEL_ROUTE and h == MAIN_ROUTE for b, h in zip(drawn["baseline"], taken)
    )
    assert moved_back == 0


def test_logit_diversion_rises_smoothly_with_the_hump_count(tmp_path):
    shares = []
    # up to four humps, 146 m apart or more: room to get back to 50 km/h between them, so
    # each costs what an isolated hump costs (hand_logit_parallel_share)
    for humps in (1, 2, 3, 4):
        drawn, alternatives, _ = routed(
            tmp_path, f"count{humps}", humps, logit_table(), vehicles_per_hour=120
        )
        probability = dict((e, p) for e, _, p in alternatives[0]["routes"])
        shares.append(probability[PARALLEL_ROUTE])
    steps = np.diff(shares)
    assert (steps > 0).all()
    # no all-or-nothing jump: each added hump (about 7.4 s of cost at theta 0.1/s) moves
    # the share by at most a logit's steepest slope, theta/4 per second of cost
    per_hump_s = expected_hump_cost_s() + DISCOMFORT_S_PER_G * felt_at_hump_g()
    assert (steps <= THETA_PER_S / 4 * per_hump_s + 1e-9).all()
    # 2e-4: costs written with 2 decimals, as above
    assert shares == pytest.approx(
        [hand_logit_parallel_share(n)[0] for n in (1, 2, 3, 4)], abs=2e-4
    )


def bypass_variant(tmp_path, offset_m):
    """The bypass network with its parallel street ``offset_m`` [m] north of the main
    street (40 m in networks/bypass.net.xml), built by the networks' own builder."""
    spec = importlib.util.spec_from_file_location(
        "build_networks", ROOT / "networks" / "build_networks.py"
    )
    builder = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(builder)
    builder.BYPASS_NODES_M = builder.BYPASS_NODES_M | {
        "PA": (0.0, offset_m),
        "PB": (600.0, offset_m),
        "N1": (0.0, offset_m + 100.0),
        "N2": (600.0, offset_m + 100.0),
    }
    out = tmp_path / f"bypass-{offset_m:g}"
    return builder.build_bypass(out)


def test_logit_diversion_falls_smoothly_as_the_detour_grows(tmp_path):
    shares, detours = [], []
    for offset_m in (40.0, 80.0, 120.0, 160.0):
        net = bypass_variant(tmp_path, offset_m)
        _, alternatives, _ = routed(
            tmp_path, f"detour{offset_m:g}", 4, logit_table(), net, vehicles_per_hour=120
        )
        costs = {e: c for e, c, _ in alternatives[0]["routes"]}
        probability = {e: p for e, _, p in alternatives[0]["routes"]}
        detours.append(costs[PARALLEL_ROUTE])
        shares.append(probability[PARALLEL_ROUTE])
        # each the logit of its own two costs; 2e-4: duarouter writes the costs with 2
        # decimals, and a 0.005 s change moves the share by theta p (1 - p) 0.005 s < 1e-4
        expected = 1 / (1 + np.exp(-THETA_PER_S * (costs[MAIN_ROUTE] - costs[PARALLEL_ROUTE])))
        assert probability[PARALLEL_ROUTE] == pytest.approx(expected, abs=2e-4)
    # 80 m more offset is 5.8 s more detour each time: the share falls, by no more than the
    # logit's steepest slope allows
    assert (np.diff(detours) > 5.0).all()
    steps = np.diff(shares)
    assert (steps < 0).all()
    assert (-steps <= THETA_PER_S / 4 * np.diff(detours) + 1e-9).all()
    assert 0.02 < shares[-1] < shares[0] < 0.98


def test_a_harsher_hump_repels_more_than_its_delay(tmp_path):
    # The discomfort weight adds to the hump's time cost: more diversion at the same delay.
    _, timed, _ = routed(
        tmp_path, "time-only", 3, logit_table(discomfort=0.0), vehicles_per_hour=120
    )
    _, felt, _ = routed(tmp_path, "felt", 3, logit_table(), vehicles_per_hour=120)

    def share(alternatives):
        return dict((e, p) for e, _, p in alternatives[0]["routes"])[PARALLEL_ROUTE]

    assert share(felt) > share(timed)
    assert share(timed) == pytest.approx(hand_logit_parallel_share(3, discomfort=0.0)[0], abs=2e-4)


def test_logit_choice_in_a_run_drives_the_drawn_routes_and_reports_who_left(tmp_path):
    path = bypass_scenario(tmp_path, "run", 3, logit_table(), duration_s=600, vehicles_per_hour=600)
    out = run_scenario(path, tmp_path / "out", progress=False, plots=False).out_dir
    for run in ("baseline", "humps"):
        drawn = {
            v.get("id"): v.find("route").get("edges")
            for v in ET.parse(out / "sumo" / f"{run}.routes.rou.xml").getroot().iter("vehicle")
        }
        driven = {
            v.get("id"): v.find("route").get("edges")
            for v in ET.parse(out / "sumo" / f"{run}.vehroutes.xml").getroot().iter("vehicle")
        }
        assert len(driven) > 50
        assert all(drawn[v] == edges for v, edges in driven.items())
    summary = json.loads((out / "run.json").read_text())["routing"]
    assert summary["choice"] == "logit"
    assert summary["logit"]["duarouter_calls"] == 2 + 2  # two passes, a draw per run
    streets = pd.read_csv(out / "route_choice_streets.csv").set_index("street")
    main = streets.loc["(unnamed) A - B"]
    base = routing.read_vehroutes(out / "sumo" / "baseline.vehroutes.xml").set_index("vehicle_id")
    humps = routing.read_vehroutes(out / "sumo" / "humps.vehroutes.xml").set_index("vehicle_id")
    both = base.index.intersection(humps.index)
    left = [v for v in both if "AB" in base.route[v].split() and "AB" not in humps.route[v].split()]
    assert main.left_vehicles == len(left) > 0
    assert main.share_left == pytest.approx(len(left) / main.baseline_vehicles)
    moved = summary["left_for_other_routes"]
    assert moved["vehicles"] == len(left)
    assert f"{len(left)} of the {moved['of']} that drove them without humps left for other " in (
        routing.describe(summary)
    )


def test_a_street_without_alternative_has_nobody_left_for_other_routes(tmp_path, capsys):
    # The fixed route of the route file, cars departing until the end: those still on their
    # way are not counted as left, in run.json or on the terminal.
    from cli_helpers import run

    path = bypass_scenario(tmp_path, "fixed", 4, "[routing]\nhump_aware = true\n", route_file=True)
    routes = tmp_path / "fixed.rou.xml"
    routes.write_text(routes.read_text().replace('end="300"', 'end="400"'))
    code, stdout, _ = run(["run", str(path), "--out", str(tmp_path / "out"), "--no-plots"], capsys)
    assert code == 0
    summary = json.loads((tmp_path / "out" / "run.json").read_text())["routing"]
    moved = summary["left_for_other_routes"]
    assert moved["vehicles"] == 0 and moved["of"] > 5
    assert moved["not_arrived"] > 0  # the last cars were still on the main street
    lines = stdout.splitlines()
    (choice,) = [line for line in lines if line.startswith("route choice:")]
    assert f"0 of the {moved['of']} that drove them without humps left for other routes" in choice
    (counts,) = [line for line in lines if line.startswith("humped edges:")]
    assert "vehicles counted" in counts and "left" not in counts
