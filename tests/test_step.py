"""The scenario's own step and time window, and SUMO's motion between steps rebuilt for the
ride model: hand-computed paths, and the same drivers at 1 s and at 0.1 s steps in SUMO."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from humpsim import ride
from humpsim.profiles import make_profile
from humpsim.traffic import humps as hump_files
from humpsim.traffic import scenario as scenario_files
from humpsim.traffic.controller import braking_steps
from humpsim.traffic.run import run_scenario
from humpsim.traffic.simulate import Simulation, run_simulation
from humpsim.vehicles import get_vehicle
from test_run import CORRIDOR, EASTBOUND, ROOT, write_scenario

# Vehicles of fixed desired speed and no dawdling (sigma 0): at either step the same driver
# draws the same crossing speed, and nothing random in SUMO tells the runs apart.
STEADY_VTYPES = """
[vtypes.car]
vClass = "passenger"
speedFactor = "1"
sigma = "0"
[vtypes.truck]
vClass = "truck"
sigma = "0"
"""


def with_top_level(path, text):
    """The scenario file at ``path`` with top-level ``text`` added before its first table."""
    content = path.read_text()
    first_table = content.index("[sumo]")
    path.write_text(content[:first_table] + text + "\n" + content[first_table:])
    return path


# --- the path between samples, by hand --------------------------------------------------------


def test_euler_steps_hold_each_steps_speed():
    """SUMO's Euler update holds the step's speed over the step: a vehicle reported at 10 m/s
    and then at 8 m/s covered the second step at 8 m/s throughout, so a 3 m hump from x = 0
    (the vehicle at -4 m, 4 m, 12 m at 0, 1, 2 s) is entered at t = 0.5 s and left at
    0.875 s, at 8 m/s all the way."""
    trace = ride.SpeedTrace(
        np.array([0.0, 1.0, 2.0]), np.array([-4.0, 4.0, 12.0]), np.array([10.0, 8.0, 8.0])
    )
    kinematics = ride.trace_kinematics([trace], 3.0, motion="euler")
    # The crossing search is linear on 1/64 of a step: exact for a straight path.
    assert kinematics.entry_time_s[0] == pytest.approx(0.5, abs=1e-12)
    assert kinematics.exit_time_s[0] == pytest.approx(0.875, abs=1e-12)
    assert kinematics.min_speed_ms[0] == pytest.approx(8.0, abs=1e-12)
    # The Hermite path through the same samples speeds up and slows down within the step.
    hermite = ride.trace_kinematics([trace], 3.0, motion="hermite")
    assert abs(hermite.entry_time_s[0] - 0.5) > 0.01


def test_euler_trace_rides_as_the_constant_speed_crossing():
    """Over the hump (and the wheelbase behind it) the Euler path is at the held 8 m/s, so the
    ride response is the constant-speed crossing's, computed by the independent constant-speed
    sampler; the Hermite reading of the same samples is not (it is faster at the edge)."""
    profile = make_profile("sinusoidal", 0.08, 3.7)
    vehicle = get_vehicle("passenger")
    trace = ride.SpeedTrace(
        np.array([0.0, 1.0, 2.0]), np.array([-2.0, 6.0, 14.0]), np.array([12.0, 8.0, 8.0])
    )
    expected = ride.constant_speed(profile, vehicle, 8.0).metrics
    euler = ride.speed_traces(profile, vehicle, [trace], motion="euler").metrics
    hermite = ride.speed_traces(profile, vehicle, [trace], motion="hermite").metrics
    for name in ("rated_peak_accel_ms2", "rated_wk_rms_ms2", "rated_vdv_ms175"):
        # Both sample from the entry at the same 2 ms: the same road, to rounding.
        assert euler[name][0] == pytest.approx(expected[name][0], rel=1e-9)
    assert abs(hermite["rated_peak_accel_ms2"][0] / expected["rated_peak_accel_ms2"][0] - 1) > 0.01


def test_ballistic_stop_within_a_step_brakes_evenly_to_rest():
    """Ballistic update, 1 s step: from 4.5 m/s at x = -0.5 m to rest 1.0 m further (less than
    the 2.25 m of braking to 0 over the whole step, so the vehicle stopped within it). Even
    braking over 1.0 m from 4.5 m/s is b = 4.5^2 / 2 = 10.125 m/s^2: it reaches x = 0 when
    4.5 t - b t^2 / 2 = 0.5 (t = (4.5 - sqrt(10.125)) / b) and a 0.3 m hump's end when it has
    covered 0.8 m, at sqrt(4.5^2 - 2 b 0.8) m/s."""
    b = 10.125
    trace = ride.SpeedTrace(
        np.array([0.0, 1.0, 2.0]), np.array([-0.5, 0.5, 0.5]), np.array([4.5, 0.0, 0.0])
    )
    kinematics = ride.trace_kinematics([trace], 0.3, motion="ballistic")
    entry = (4.5 - math.sqrt(4.5**2 - 2 * b * 0.5)) / b
    exit_ = (4.5 - math.sqrt(4.5**2 - 2 * b * 0.8)) / b
    # The crossing search refines along the parabola: exact to far below a microsecond.
    assert kinematics.entry_time_s[0] == pytest.approx(entry, abs=1e-9)
    assert kinematics.exit_time_s[0] == pytest.approx(exit_, abs=1e-9)
    assert kinematics.min_speed_ms[0] == pytest.approx(math.sqrt(4.5**2 - 2 * b * 0.8), abs=1e-8)


def test_ballistic_steps_follow_constant_acceleration():
    """Ballistic update: from 10 m/s at x = -10 m, braking at 2 m/s^2 (8 m/s after 1 s at
    x = -1 m, 6 m/s after 2 s at x = 6 m): x = 0 is reached when -10 + 10 t - t^2 = 0."""
    trace = ride.SpeedTrace(
        np.array([0.0, 1.0, 2.0]), np.array([-10.0, -1.0, 6.0]), np.array([10.0, 8.0, 6.0])
    )
    kinematics = ride.trace_kinematics([trace], 4.0, motion="ballistic")
    # The crossing search refines along the parabola: exact to far below a microsecond.
    assert kinematics.entry_time_s[0] == pytest.approx(5 - math.sqrt(15), abs=1e-9)
    assert kinematics.exit_time_s[0] == pytest.approx(5 - math.sqrt(11), abs=1e-9)
    assert kinematics.min_speed_ms[0] == pytest.approx(10 - 2 * (5 - math.sqrt(11)), abs=1e-8)


def test_unknown_motion_is_refused():
    trace = ride.SpeedTrace([0.0, 1.0], [-1.0, 5.0], [6.0, 6.0])
    with pytest.raises(ValueError, match="unknown motion 'rk4'"):
        ride.trace_kinematics([trace], 3.0, motion="rk4")


def test_braking_steps_put_the_crossing_speed_at_the_edge():
    """12.47 m short of the edge at 5.51 m/s, to cross at 2.91 m/s, 1 s steps: slowDown's
    speeds over n steps fall linearly, 5.51 - 2.6 i / n. Euler: n = 3 gives steps of 4.64,
    3.78 and 2.91 m/s; the first two cover 8.42 m < 12.47 m, so the edge is reached in a step
    at 2.91 m/s (n = 4 would cross it at 3.56 m/s). Ballistic: n steps cover n 4.21 m, at
    most 12.47 m: n = 2. At 0.1 s: 2 x 12.47 / 8.42 / 0.1 = 29.6, so 30 and 29."""
    assert braking_steps(12.47, 5.51, 2.91, 1.0, "euler") == 3
    assert braking_steps(12.47, 5.51, 2.91, 1.0, "ballistic") == 2
    assert braking_steps(12.47, 5.51, 2.91, 0.1, "euler") == 30
    assert braking_steps(12.47, 5.51, 2.91, 0.1, "ballistic") == 29
    assert braking_steps(0.5, 10.0, 5.0, 1.0, "ballistic") == 1  # at least one step


# --- the scenario's own time window ---------------------------------------------------------


def test_scenario_starting_late_in_the_day(tmp_path):
    """A scenario beginning at 50 300 s: its flows start then, vehicles cross the humps after
    it, and run.json records the window."""
    path = with_top_level(write_scenario(tmp_path, duration_s=200), "begin_s = 50300")
    result = run_scenario(path, tmp_path / "out", progress=False, plots=False)
    assert len(result.crossings) > 10
    assert result.crossings.entry_time_s.min() >= 50300
    assert result.crossings.entry_time_s.max() <= 50500
    resolved = json.loads((tmp_path / "out" / "run.json").read_text())["resolved"]
    assert (resolved["begin_s"], resolved["end_s"]) == (50300, 50500)
    assert "--begin 50300 --end 50500" in result.metadata["sumo_command"]


def test_sumocfg_time_window_and_step_are_the_defaults(tmp_path):
    """A user's sumocfg that runs 13:58:20 to 14:03:20 (50 300 s to 50 600 s, written as
    SUMO's h:m:s) at SUMO's 1 s step: the run takes all three from it, and the Euler update."""
    generated = write_scenario(tmp_path, name="gen", duration_s=300)
    scenario = scenario_files.load_scenario(with_top_level(generated, "begin_s = 50300"))
    demand = scenario_files.write_demand(scenario, tmp_path / "own.rou.xml")
    (tmp_path / "own.sumocfg").write_text(f"""<configuration>
    <input>
        <net-file value="{CORRIDOR}"/>
        <route-files value="{demand.name}"/>
    </input>
    <time>
        <begin value="13:58:20"/>
        <end value="50600"/>
        <step-length value="1"/>
    </time>
</configuration>
""")
    (tmp_path / "own.toml").write_text(
        f"""
[sumo]
sumocfg = "own.sumocfg"
[humps]
file = "gen.humps.add.xml"
[corridor]
edges = {EASTBOUND!r}
""".replace("'", '"')
    )
    loaded = scenario_files.load_scenario(tmp_path / "own.toml")
    assert (loaded.begin_s, loaded.duration_s, loaded.step_length_s) == (50300, 300, 1.0)
    result = run_scenario(tmp_path / "own.toml", tmp_path / "out", progress=False, plots=False)
    assert len(result.crossings) > 10
    assert result.crossings.entry_time_s.min() >= 50300
    assert result.metadata["resolved"]["motion"] == "euler"


def test_sumocfg_end_before_begin_is_a_clear_error(tmp_path):
    (tmp_path / "own.sumocfg").write_text(f"""<configuration>
    <input><net-file value="{CORRIDOR}"/></input>
    <time><begin value="100"/><end value="50"/></time>
</configuration>
""")
    (tmp_path / "own.toml").write_text("""
[sumo]
sumocfg = "own.sumocfg"
[humps]
file = "none.add.xml"
""")
    (tmp_path / "none.add.xml").write_text("<additional/>")
    with pytest.raises(
        scenario_files.ScenarioError,
        match=r"own.toml: duration_s: the sumocfg .* ends at 50 s, not after "
        r"begin_s 100 s",
    ):
        scenario_files.load_scenario(tmp_path / "own.toml")


# --- the same drivers at 1 s and at 0.1 s ----------------------------------------------------


@pytest.fixture(scope="module")
def two_steps(tmp_path_factory):
    """The same corridor demand of steady cars and trucks at 0.1 s and at 1 s steps."""
    crossings = {}
    for step_s in (0.1, 1.0):
        tmp = tmp_path_factory.mktemp(f"step{step_s}")
        path = write_scenario(
            tmp,
            duration_s=400,
            vehicles_per_hour=300,
            mix={"car": 0.8, "truck": 0.2},
            extra=STEADY_VTYPES,
        )
        with_top_level(path, f"step_length_s = {step_s}")
        result = run_scenario(path, tmp / "out", progress=False, plots=False)
        crossings[step_s] = result.crossings.set_index(["vehicle_id", "hump_id"])
    return crossings


def test_free_vehicles_cross_alike_at_1_s_and_0_1_s(two_steps):
    """A vehicle nobody holds up crosses at its driver's crossing speed at either step: the
    braking order ends at the edge and the hold keeps the speed until the rear is clear. Its
    ride metrics are then those of the constant-speed crossing at that speed, computed by the
    independent constant-speed sampler, at 1 s as at 0.1 s."""
    fine, coarse = two_steps[0.1], two_steps[1.0]
    both = fine.join(coarse, how="inner", suffixes=("_fine", "_coarse"))
    # Departures and the last crossings before the end fall a little differently.
    assert len(both) > 0.95 * max(len(fine), len(coarse)) > 60
    assert np.allclose(both.target_speed_kmh_fine, both.target_speed_kmh_coarse)
    free = both[(both.crossing_speed_mean_kmh_fine - both.target_speed_kmh_fine).abs() < 0.01]
    assert len(free) > 0.7 * len(both)
    at_target = (free.crossing_speed_mean_kmh_coarse - free.target_speed_kmh_fine).abs() < 0.01
    # Car following differs between the steps (a 1 s step reacts a second late): a few of
    # the free vehicles of the fine run are held up at 1 s (docs/paper-model.md).
    assert at_target.mean() > 0.9
    profile = make_profile("sinusoidal", 0.10, 3.7)
    for (vehicle_id, hump_id), row in free[at_target].iterrows():
        expected = ride.constant_speed(
            profile, get_vehicle(row.ride_class_fine), row.target_speed_kmh_fine / 3.6
        ).metrics
        for step in ("fine", "coarse"):
            for name in ("rated_peak_accel_g", "rated_wk_rms_ms2", "rated_vdv_ms175"):
                # Same speed to 0.01 km/h (the filter above), same 2 ms road samples from
                # the entry: within 2e-4 (0.01 km/h is 3e-4 of a 30 km/h crossing).
                assert row[f"{name}_{step}"] == pytest.approx(expected[name][0], rel=2e-4), (
                    vehicle_id,
                    hump_id,
                    step,
                    name,
                )


def test_held_up_vehicles_stay_close_across_steps(two_steps):
    """Vehicles held up by a leader cross slower than their crossing speed at either step;
    SUMO's car following at 1 s keeps them a little further back (slower). On average over
    the crossings the 1 s run is within 1 km/h and 5 % of peak acceleration of the 0.1 s
    run (the tolerance stated in docs/paper-model.md)."""
    fine, coarse = two_steps[0.1], two_steps[1.0]
    both = fine.join(coarse, how="inner", suffixes=("_fine", "_coarse"))
    speed = both.crossing_speed_mean_kmh_coarse - both.crossing_speed_mean_kmh_fine
    assert abs(speed.mean()) < 1.0
    peak = both.rated_peak_accel_g_coarse.mean() / both.rated_peak_accel_g_fine.mean() - 1
    assert abs(peak) < 0.05


@pytest.mark.parametrize(("spacing_m", "share_alike"), [(200.0, 1.0), (25.0, 0.99)])
def test_watching_each_step_drives_and_captures_as_visiting(
    tmp_path, monkeypatch, spacing_m, share_alike
):
    """At SUMO's 1 s step the controller watches a vehicle near its next event each step
    (a subscription) instead of scheduling visits by bounds: the same speed orders at the same
    steps, so the same crossings, speeds and ride metrics (to rounding: a trace may start a
    step earlier, ahead of the hump), and the same approach speeds (read from the steps'
    samples instead of two visits). With humps 25 m apart a held vehicle's rear clears one
    while its trace over the next records (released on that step either way) and approach
    points overlap; there a vehicle already slower than its crossing speed may be held a step
    apart (docs/capture.md), so 1 % of the crossings may differ."""
    from humpsim.traffic import controller

    path = write_scenario(
        tmp_path,
        duration_s=400,
        vehicles_per_hour=600,
        mix={"car": 0.8, "truck": 0.2},
        spacing_m=spacing_m,
    )
    with_top_level(path, "step_length_s = 1.0")
    watched = run_scenario(path, tmp_path / "watched", progress=False, plots=False).crossings
    monkeypatch.setattr(controller, "_POLL_FROM_STEP_S", math.inf)  # visits only
    visited = run_scenario(path, tmp_path / "visited", progress=False, plots=False).crossings
    key = ["vehicle_id", "hump_id"]
    watched = watched.sort_values(key).reset_index(drop=True)
    visited = visited.sort_values(key).reset_index(drop=True)
    assert len(watched) > 100
    assert watched[key].equals(visited[key])
    numbers = watched.select_dtypes("number").columns
    alike = np.ones(len(watched), dtype=bool)
    for column in numbers:
        alike &= np.isclose(watched[column], visited[column], rtol=1e-9, atol=1e-9, equal_nan=True)
    assert alike.mean() >= share_alike
    others = watched.columns.difference(numbers)
    assert watched[others].equals(visited[others])


def test_vehicles_teleported_while_recorded_at_a_2_s_step_are_counted(tmp_path):
    """The corridor at a 2 s step jams, and SUMO teleports vehicles whose traces over a hump
    are being recorded. SUMO had gathered their samples of that step before the teleport was
    known: they are dropped, the pair is counted as teleported, and the run completes."""
    text = (ROOT / "scenarios" / "corridor.toml").read_text()
    text = text.replace("step_length_s = 0.1", "step_length_s = 2.0")
    text = text.replace("duration_s = 1200", "duration_s = 300")
    text = text.replace('"../networks/', f'"{ROOT / "networks"}/')
    text = text.replace(
        '"corridor.humps.add.xml"', f'"{ROOT / "scenarios" / "corridor.humps.add.xml"}"'
    )
    path = tmp_path / "coarse.toml"
    path.write_text(text)
    result = run_scenario(path, tmp_path / "out", progress=False, plots=False)
    excluded = json.loads((tmp_path / "out" / "run.json").read_text())["excluded"]
    assert excluded["humps"]["teleported"] > 0
    assert len(result.crossings) > 100


def test_hump_shorter_than_one_steps_travel_is_crossed_and_evaluated(tmp_path):
    """A 1.0 m hump at a 1 s step: a car covers 4-8 m a step, so no sample needs to fall on
    the hump. Every crossing is still found and evaluated on SUMO's own path: at the held
    crossing speed, the constant-speed crossing's peak acceleration."""
    path = write_scenario(
        tmp_path,
        length_m=1.0,
        height_m=0.05,
        duration_s=300,
        vehicles_per_hour=200,
        extra=STEADY_VTYPES,
    )
    with_top_level(path, "step_length_s = 1.0")
    scenario = scenario_files.load_scenario(path)
    net = hump_files.load_net(scenario.net)
    humps = scenario_files.read_scenario_humps(scenario, net)
    routes = scenario_files.write_demand(scenario, tmp_path / "demand.rou.xml")
    inputs = scenario_files.RunInputs(scenario, net, humps)
    record = run_simulation(inputs, Simulation("t.", humps, True, routes, tmp_path))
    on_hump = [sum(0 < x < 1.0 for x in t.position_m) for t in record.traces]
    assert len(record.traces) > 20 and min(on_hump) == 0  # some with no sample on it
    result = run_scenario(path, tmp_path / "out", progress=False, plots=False)
    assert len(result.crossings) == len(record.traces)
    free = result.crossings[
        (result.crossings.crossing_speed_mean_kmh - result.crossings.target_speed_kmh).abs() < 0.01
    ]
    assert len(free) > 0.7 * len(result.crossings)
    profile = make_profile("sinusoidal", 0.05, 1.0)
    expected = ride.constant_speed(
        profile, get_vehicle("passenger"), free.target_speed_kmh.to_numpy() / 3.6
    ).metrics
    assert np.allclose(free.rated_peak_accel_g, expected["rated_peak_accel_g"], rtol=1e-6)


def cars_from_rest(tmp_path, depart_pos_m):
    """A route file of 12 cars ``rest0``..``rest11``, one every 10 s, departing from rest at
    ``depart_pos_m`` on E0 and driving the eastbound chain."""
    routes = tmp_path / "from_rest.rou.xml"
    cars = "".join(
        f'<vehicle id="rest{i}" depart="{10 * i}" departPos="{depart_pos_m}" departSpeed="0">'
        '<route edges="E0 E1 E2 E3"/></vehicle>'
        for i in range(12)
    )
    routes.write_text(f"<routes>{cars}</routes>")
    return routes


def test_vehicles_starting_from_rest_close_to_a_hump_are_captured_at_1_s(tmp_path):
    """Cars departing from rest 40 m short of the first hump, at a 1 s step: first seen slow,
    they reach 13 m/s before it, so the step they pass its leading edge covers far more than
    the step they were first seen at; each is still visited before the hump, in both runs,
    and every hump on the route is crossed once by every car that has left it."""
    routes = cars_from_rest(tmp_path, depart_pos_m=80)
    path = write_scenario(tmp_path, duration_s=300, vehicles_per_hour=60, routes=routes.name)
    with_top_level(path, "step_length_s = 1.0")
    result = run_scenario(path, tmp_path / "out", progress=False, plots=False)
    from_rest = result.crossings[result.crossings.vehicle_id.str.startswith("rest")]
    tripinfo = ET.parse(tmp_path / "out" / "sumo" / "humps.tripinfo.xml").getroot()
    arrived = {t.get("id") for t in tripinfo.iter("tripinfo") if t.get("id").startswith("rest")}
    scenario = scenario_files.load_scenario(path)
    humps = scenario_files.read_scenario_humps(scenario, hump_files.load_net(scenario.net))
    assert len(arrived) >= 8
    per_vehicle = from_rest.groupby("vehicle_id").hump_id.nunique()
    assert all(per_vehicle[v] == len(humps) for v in arrived)
    assert not from_rest.duplicated(["vehicle_id", "hump_id"]).any()
    first_hump = min((h for h in humps if h.edge_id == "E0"), key=lambda h: h.pos_m)
    assert first_hump.pos_m == 120  # 40 m ahead of the departure
    first = from_rest[from_rest.hump_id == first_hump.id]
    assert first.approach_speed_kmh.isna().all()  # departed closer than 50 m
    for run in ("baseline", "humps"):
        assert result.metadata["excluded"][run]["seen_too_late"] == 0


def test_vehicles_faster_than_the_network_allows_are_counted_not_a_crash(tmp_path):
    """A variable speed sign raises E0's limit to 40 m/s, beyond the network's 13.9 m/s that
    bound every vehicle's motion between visits: cars from rest can pass the first hump before
    the visit due for it. Those crossings are left out and counted (seen too late), the run
    goes on, and every crossing it keeps begins before its hump."""
    (tmp_path / "vss.add.xml").write_text(
        '<additional><variableSpeedSign id="vss" lanes="E0_0">'
        '<step time="0" speed="40"/></variableSpeedSign></additional>'
    )
    routes = cars_from_rest(tmp_path, depart_pos_m=0)
    path = write_scenario(tmp_path, duration_s=300, vehicles_per_hour=1, routes=routes.name)
    text = path.read_text().replace("[sumo]\n", '[sumo]\nadditional_files = ["vss.add.xml"]\n')
    path.write_text(text)
    with_top_level(path, "step_length_s = 1.0")
    result = run_scenario(path, tmp_path / "out", progress=False, plots=False)
    assert result.metadata["excluded"]["baseline"]["seen_too_late"] > 0
    assert len(result.crossings) > 12


@pytest.mark.parametrize(
    "top, message",
    [
        ("begin_s = 1e300", r"begin_s: begin_s \+ duration_s must be at most 9.22e\+15 s"),
        (
            "step_length_s = 500",
            r"step_length_s: a step of 500 s is longer than the 200 s "
            r"simulated",
        ),
    ],
)
def test_time_window_sumo_cannot_run_is_refused_before_it_starts(tmp_path, top, message):
    """SUMO keeps time in 64-bit milliseconds (9.22e15 s); a step longer than the whole run
    would end it before anything moved."""
    path = with_top_level(write_scenario(tmp_path, duration_s=200), top)
    with pytest.raises(scenario_files.ScenarioError, match=message):
        run_scenario(path, tmp_path / "out", progress=False, plots=False)
    assert not (tmp_path / "out").exists()
