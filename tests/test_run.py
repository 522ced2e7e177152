"""The SUMO layer end to end, with the real SUMO (libsumo) on the small corridor network."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from humpsim import drivers, provenance, ride
from humpsim.profiles import make_profile
from humpsim.traffic import humps as hump_files
from humpsim.traffic import run as run_module
from humpsim.traffic.run import run_scenario
from humpsim.vehicles import get_vehicle

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
EASTBOUND = ["E0", "E1", "E2", "E3"]


def write_scenario(
    tmp_path,
    *,
    profile="sinusoidal",
    height_m=0.10,
    length_m=3.7,
    spacing_m=200.0,
    offset_m=120.0,
    duration_s=400,
    mix=None,
    vehicles_per_hour=500,
    extra="",
    both_directions=False,
    westbound=0,
    name="test",
    routes=None,
):
    """A corridor scenario in ``tmp_path`` with humps placed along the eastbound chain."""
    humps_path = tmp_path / f"{name}.humps.add.xml"
    hump_files.place_command(
        CORRIDOR,
        EASTBOUND,
        spacing_m,
        profile,
        height_m,
        length_m,
        {},
        offset_m,
        both_directions,
        humps_path,
    )
    mix = mix or {"car": 1.0}
    mix_toml = ", ".join(f"{k} = {v}" for k, v in mix.items())
    text = f"""
name = "{name}"
seed = 7
duration_s = {duration_s}
[sumo]
net = "{CORRIDOR}"
{f'route_files = ["{routes}"]' if routes else ""}
[humps]
file = "{humps_path.name}"
[[demand.flow]]
id = "east"
edges = {EASTBOUND!r}
vehicles_per_hour = {vehicles_per_hour}
mix = {{ {mix_toml} }}
"""
    if westbound:
        text += f"""
[[demand.flow]]
id = "west"
edges = ["-E3", "-E2", "-E1", "-E0"]
vehicles_per_hour = {westbound}
"""
    text += f"""
[corridor]
edges = {EASTBOUND!r}
{extra}
"""
    path = tmp_path / f"{name}.toml"
    path.write_text(text.replace("'", '"'))
    return path


@pytest.fixture(scope="module")
def corridor_run(tmp_path_factory):
    """One mixed-traffic corridor run shared by several tests."""
    tmp = tmp_path_factory.mktemp("corridor")
    scenario = write_scenario(
        tmp,
        duration_s=600,
        both_directions=True,
        westbound=200,
        mix={"car": 0.85, "bus": 0.05, "truck": 0.05, "emergency": 0.05},
    )
    return run_scenario(scenario, tmp / "out", progress=False), tmp


def test_humps_load_from_pois_in_sumo():
    import libsumo

    humps_path = ROOT / "scenarios" / "corridor.humps.add.xml"
    net = hump_files.load_net(CORRIDOR)
    declared = hump_files.read_humps(humps_path, net)
    import sumolib

    libsumo.start(
        [
            sumolib.checkBinary("sumo"),
            "-n",
            str(CORRIDOR),
            "-a",
            str(humps_path),
            "--end",
            "1",
            "--no-step-log",
            "true",
        ]
    )
    try:
        loaded = {
            p for p in libsumo.poi.getIDList() if libsumo.poi.getType(p) == hump_files.HUMP_POI_TYPE
        }
    finally:
        libsumo.close()
    assert loaded == {h.id for h in declared if h.reverse_of is None}


def test_every_crossing_captured_exactly_once(corridor_run):
    """Each vehicle that arrived drove over every hump of its direction: one row per hump and
    vehicle, in both directions, and none for the other direction's humps."""
    result, tmp = corridor_run
    crossings = result.crossings
    assert not crossings.duplicated(["vehicle_id", "hump_id"]).any()
    net = hump_files.load_net(CORRIDOR)
    humps = [h.id for h in hump_files.read_humps(tmp / "test.humps.add.xml", net)]
    by_direction = {
        "east.": {h for h in humps if not h.endswith("@reverse")},
        "west.": {h for h in humps if h.endswith("@reverse")},
    }
    # 1000 m of corridor, humps every 200 m from 120 m: 5 a direction
    assert [len(v) for v in by_direction.values()] == [5, 5]
    tripinfo = ET.parse(result.out_dir / "sumo" / "humps.tripinfo.xml").getroot()
    arrived = [t.get("id") for t in tripinfo.iter("tripinfo")]
    captured = crossings.groupby("vehicle_id").hump_id.agg(set)
    for prefix, direction_humps in by_direction.items():
        arrived_here = [v for v in arrived if v.startswith(prefix)]
        assert len(arrived_here) > 20, prefix
        missed = {v: direction_humps - captured.get(v, set()) for v in arrived_here}
        assert not any(missed.values()), {v: m for v, m in missed.items() if m}
        seen = crossings[crossings.vehicle_id.str.startswith(prefix)].hump_id
        assert set(seen) <= direction_humps, prefix


def test_speeds_at_humps_fall_below_baseline(corridor_run):
    crossings = corridor_run[0].crossings
    cars = crossings[crossings.ride_class == "passenger"]
    assert cars.baseline_speed_kmh.notna().mean() > 0.95
    # Not every driver slows (non-compliant share), but the fleet does, clearly.
    assert (cars.crossing_speed_mean_kmh < cars.baseline_speed_kmh).mean() > 0.8
    assert cars.crossing_speed_mean_kmh.mean() < cars.baseline_speed_kmh.mean() - 10


def test_heavy_vehicles_and_emergency_respond_by_their_class(corridor_run):
    by_class = corridor_run[0].by_class.set_index("ride_class")
    assert (
        by_class.loc["bus", "mean_crossing_speed_kmh"]
        < by_class.loc["passenger", "mean_crossing_speed_kmh"]
    )
    design = corridor_run[0].by_design.iloc[0]
    assert design.emergency_vehicles >= 1
    assert design.emergency_delay_per_hump_s > 0


def test_outputs_written(corridor_run):
    result, _ = corridor_run
    out = result.out_dir
    for name in (
        "crossings.parquet",
        "crossings.csv",
        "summary_by_hump.csv",
        "summary_by_class.csv",
        "summary_by_design.csv",
        "run.json",
        "speed_along_corridor.png",
        "crossing_speeds_by_class.png",
        "exceedance_by_hump.png",
    ):
        assert (out / name).stat().st_size > 0, name
    table = pd.read_parquet(out / "crossings.parquet")
    for column in (
        "vehicle_id",
        "vtype",
        "ride_class",
        "hump_id",
        "design",
        "entry_time_s",
        "approach_speed_kmh",
        "crossing_speed_min_kmh",
        "crossing_speed_mean_kmh",
        "baseline_speed_kmh",
        "rated_peak_accel_ms2",
        "rated_peak_accel_g",
        "rated_peak_jerk_ms3",
        "rated_wk_rms_ms2",
        "rated_vdv_ms175",
        "driver_seat_peak_accel_g",
        "driver_seat_vdv_ms175",
        "front_axle_suspension_travel_m",
        "rear_axle_wheel_lift_off",
        "exceeds_brrc_0.5g",
    ):
        assert column in table.columns, column
    assert len(table) == len(pd.read_csv(out / "crossings.csv"))
    # Which code made them: the digest of the package as imported here, and its git commit
    recorded = json.loads((out / "run.json").read_text())
    assert recorded["code_sha256"] == provenance.code_sha256()
    assert {"humpsim_version", "git_commit", "git_dirty"} <= set(recorded)
    assert not list(out.parent.glob(".out.partial-*"))


def test_crossing_metrics_match_the_ride_model(corridor_run):
    """A crossing's recorded metrics are the ride model's for its own speed trace: re-solving
    at its constant mean speed gives a peak within 15 % (the driver does not hold a perfectly
    constant speed: SUMO's steps and the hold phase)."""
    crossings = corridor_run[0].crossings
    row = crossings[(crossings.ride_class == "passenger")].iloc[0]
    profile = make_profile("sinusoidal", 0.10, 3.7)
    expected = ride.constant_speed(
        profile, get_vehicle("passenger"), row.crossing_speed_mean_kmh / 3.6
    )
    assert row.driver_seat_peak_accel_ms2 == pytest.approx(
        expected["driver_seat_peak_accel_ms2"][0], rel=0.15
    )
    assert row.rated_peak_accel_ms2 == row.driver_seat_peak_accel_ms2  # a car's rated output


def mean_car_speed(tmp_path, name, **design):
    scenario = write_scenario(tmp_path, name=name, duration_s=300, **design)
    result = run_scenario(scenario, tmp_path / f"out-{name}", progress=False)
    return result.crossings


def test_higher_or_shorter_humps_give_lower_speeds(tmp_path):
    base = mean_car_speed(tmp_path, "base", height_m=0.08, length_m=4.0)
    higher = mean_car_speed(tmp_path, "higher", height_m=0.12, length_m=4.0)
    shorter = mean_car_speed(tmp_path, "shorter", height_m=0.08, length_m=3.0)
    v = {
        name: frame.crossing_speed_mean_kmh.median()
        for name, frame in (("base", base), ("higher", higher), ("shorter", shorter))
    }
    assert v["higher"] < v["base"] - 2
    assert v["shorter"] < v["base"] - 1


def test_c2_and_parabola_differ_as_the_ride_model_predicts(tmp_path):
    """Equal size (0.10 x 4 m): the crossing speeds follow each driver's target, and the C2
    profile's jerk is lower at the speeds drivers choose."""
    parabola = mean_car_speed(
        tmp_path, "parabola", profile="parabolic", height_m=0.10, length_m=4.0
    )
    smooth = mean_car_speed(tmp_path, "c2", profile="c2-polynomial", height_m=0.10, length_m=4.0)
    for frame in (parabola, smooth):
        compliant = frame[frame.target_speed_kmh < frame.desired_speed_kmh - 0.5]
        assert len(compliant) > 20

        # Each compliant driver's speed over the hump is the speed its envelope allows
        # (within 2 km/h: SUMO's 0.1 s steps and the speed quantisation of the hold phase).
        assert (compliant.crossing_speed_min_kmh - compliant.target_speed_kmh).abs().median() < 2
    # At the driver's seat the wheelbase and the seat smooth both profiles: the C2 hump's jerk
    # is about 0.8 of the parabola's there (the paper's "about half" is the body over an axle).
    assert smooth.rated_peak_jerk_ms3.median() < 0.9 * parabola.rated_peak_jerk_ms3.median()


def test_a_run_gives_the_v85_the_driver_model_predicts(tmp_path):
    """BRRC reference hump (sinusoidal 0.12 x 4.8 m), cars: the V85 crossing speed that
    ``drivers.crossing_speed_percentile_kmh`` (what `design` and `place` predict) gives is
    what the run gives, within 2 km/h, and the BRRC's observed 30 km/h within 4 km/h. Like a
    spot-speed survey at an isolated hump: free-flowing cars (headway of 5 s or more) at the
    first hump. Further down a one-lane street fast drivers queue behind slow ones, so the
    free-flowing vehicles there are the slow leaders."""
    scenario = write_scenario(
        tmp_path,
        name="c1",
        profile="sinusoidal",
        height_m=0.12,
        length_m=4.8,
        vehicles_per_hour=400,
        spacing_m=300,
        offset_m=150,
        duration_s=1500,
    )
    crossings = run_scenario(scenario, tmp_path / "out", progress=False).crossings
    free = crossings[(crossings.headway_s >= 5.0) & (crossings.hump_id == "h1")]
    assert len(free) > 80
    v85 = np.percentile(free.crossing_speed_mean_kmh, 85)
    predicted = drivers.crossing_speed_percentile_kmh(make_profile("sinusoidal", 0.12, 4.8))
    assert abs(v85 - predicted) <= 2.0, (v85, predicted)
    assert abs(v85 - 30.0) <= 4.0, v85


def test_same_seed_same_results(tmp_path):
    scenario = write_scenario(tmp_path, duration_s=200, mix={"car": 0.9, "bus": 0.1})
    first = run_scenario(scenario, tmp_path / "a", progress=False).crossings
    second = run_scenario(scenario, tmp_path / "b", progress=False).crossings
    pd.testing.assert_frame_equal(first, second)


def test_no_crossings_at_all(tmp_path):
    """Humps only on the westbound edges, traffic only eastbound: empty but complete results."""
    humps_path = tmp_path / "west.add.xml"
    hump_files.place_command(
        CORRIDOR, ["-E3", "-E2"], 150, "sinusoidal", 0.1, 3.7, {}, 80, False, humps_path
    )
    scenario = write_scenario(tmp_path, duration_s=120)
    scenario.write_text(
        scenario.read_text().replace('file = "test.humps.add.xml"', 'file = "west.add.xml"')
    )
    result = run_scenario(scenario, tmp_path / "out", progress=False)
    assert result.crossings.empty
    assert (result.out_dir / "summary_by_design.csv").exists()


def test_stopped_on_hump_teleports_and_unfinished(tmp_path):
    """A vehicle that stops on a hump (a bus stop), a queue behind it, vehicles teleported by
    SUMO and vehicles still on their way at the end: nothing crashes, each is counted."""
    routes = tmp_path / "stop.rou.xml"
    net = hump_files.load_net(CORRIDOR)
    scenario = write_scenario(
        tmp_path,
        duration_s=150,
        offset_m=120,
        spacing_m=300,
        vehicles_per_hour=900,
        routes=routes,
        extra="",
    )
    humps = hump_files.read_humps(tmp_path / "test.humps.add.xml", net)
    first = humps[0]
    routes.write_text(f"""<routes>
    <vehicle id="stopper" depart="5" departSpeed="max">
        <route edges="{" ".join(EASTBOUND)}"/>
        <stop lane="{first.lane_id}" endPos="{first.pos_m + 2:.2f}" duration="40"/>
    </vehicle>
</routes>
""")
    text = scenario.read_text().replace("[corridor]", "[corridor]\n")
    scenario.write_text(text)
    result = run_scenario(scenario, tmp_path / "out", progress=False)
    crossings = result.crossings
    stopper = crossings[(crossings.vehicle_id == "stopper") & (crossings.hump_id == first.id)]
    assert len(stopper) == 1
    assert stopper.crossing_speed_min_kmh.iloc[0] < 1.0
    excluded = result.metadata["excluded"]["humps"]
    assert excluded["unfinished_at_end"] > 0
    assert not crossings.duplicated(["vehicle_id", "hump_id"]).any()


def test_bad_scenario_exit_2_and_no_result_dir(tmp_path):
    scenario = write_scenario(tmp_path, duration_s=100)
    scenario.write_text(
        scenario.read_text().replace("vehicles_per_hour = 500", "vehicles_per_hour = -5")
    )
    out = tmp_path / "out"
    completed = subprocess.run(
        [sys.executable, "-m", "humpsim.cli", "run", str(scenario), "--out", str(out)],
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 2
    lines = completed.stderr.strip().splitlines()
    assert len(lines) == 1 and "vehicles_per_hour" in lines[0] and str(scenario) in lines[0]
    assert "Traceback" not in completed.stderr
    assert not out.exists()
    assert not list(tmp_path.glob(".out.partial-*"))


def test_a_run_without_plots_loads_no_library_it_does_not_use(tmp_path):
    # Every `humpsim run` process pays for what it imports (scipy.signal and scipy.stats
    # alone: about 0.6 s of CPU). A run of sinusoidal humps needs scipy.linalg (the exact
    # discretisation) and nothing of scipy's signal processing, statistics, optimisers,
    # splines or FFT; without plots, no matplotlib.
    unused = ["scipy.signal", "scipy.stats", "scipy.optimize", "scipy.interpolate", "scipy.fft"]
    unused.append("matplotlib")
    scenario = write_scenario(tmp_path, duration_s=100, mix={"car": 0.8, "bus": 0.2})
    out = tmp_path / "out"
    argv = ["run", str(scenario), "--out", str(out), "--quiet", "--no-plots"]
    completed = subprocess.run(
        [
            sys.executable,
            "-c",
            "import json, sys; from humpsim import cli; code = cli.main(sys.argv[1:]); "
            "print(json.dumps([code, sorted(sys.modules)]))",
            *argv,
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    code, modules = json.loads(completed.stdout.strip().splitlines()[-1])
    assert code == 0
    assert len(pd.read_csv(out / "crossings.csv")) > 0  # the ride solver did run
    assert "scipy.linalg" in modules
    assert [name for name in unused if name in modules] == []


def test_users_own_sumocfg(tmp_path):
    """A scenario may point at any existing .sumocfg plus a hump file. One that names no step
    runs at SUMO's default 1 s, as ``sumo -c`` runs it (the user's scenario was made for it);
    only a scenario without a sumocfg gets 0.1 s."""
    from humpsim.traffic import scenario as scenario_files

    generated = write_scenario(tmp_path, name="gen", duration_s=200)
    assert scenario_files.load_scenario(generated).step_length_s == pytest.approx(0.1)
    demand = scenario_files.write_demand(
        scenario_files.load_scenario(generated), tmp_path / "own.rou.xml"
    )
    (tmp_path / "own.sumocfg").write_text(f"""<configuration>
    <input>
        <net-file value="{CORRIDOR}"/>
        <route-files value="{demand.name}"/>
    </input>
</configuration>
""")
    (tmp_path / "own.toml").write_text("""
duration_s = 200
[sumo]
sumocfg = "own.sumocfg"
[humps]
file = "gen.humps.add.xml"
[corridor]
edges = ["E0", "E1", "E2", "E3"]
""")
    assert scenario_files.load_scenario(tmp_path / "own.toml").step_length_s == 1.0
    result = run_scenario(tmp_path / "own.toml", tmp_path / "out", progress=False)
    assert "--step-length 1 " in result.metadata["sumo_command"]
    assert result.metadata["resolved"]["step_length_s"] == 1.0
    assert len(result.crossings) > 20
    crossings = result.crossings
    assert (crossings.crossing_speed_mean_kmh < crossings.baseline_speed_kmh).mean() > 0.8


def test_traci_fallback_gives_the_same_results(tmp_path):
    """The same crossings in the same row order: traffic both ways over humps both ways, so
    several vehicles finish crossings in one step (whose order libsumo and TraCI report
    differently); rows come in order of entry onto the hump."""
    scenario = write_scenario(
        tmp_path,
        duration_s=300,
        both_directions=True,
        westbound=300,
        vehicles_per_hour=700,
        mix={"car": 0.9, "truck": 0.1},
    )
    with_libsumo = run_scenario(scenario, tmp_path / "a", progress=False).crossings
    traci_run = run_scenario(scenario, tmp_path / "b", progress=False, use_traci=True)
    with_traci = traci_run.crossings
    assert len(with_libsumo) > 100
    pd.testing.assert_frame_equal(with_libsumo, with_traci)
    # TraCI's SUMO runs in a process of its own, counted in the simulation's CPU time and in
    # the process's: the parts stay within the whole.
    spent = traci_run.metadata["cpu_s"]
    assert spent["humps_simulation"] > spent["humps_controller"] > 0
    assert spent["baseline_simulation"] + spent["humps_simulation"] < spent["process"]
    entry = with_libsumo[["entry_time_s", "hump_id", "vehicle_id"]]
    assert entry.equals(entry.sort_values(list(entry.columns)).reset_index(drop=True))


def test_two_lanes_lane_changes_and_teleports(tmp_path):
    """A two-lane road (built here with netconvert): slow trucks are overtaken, so vehicles
    change lanes around the humps, and two vehicles stopped side by side make SUMO teleport
    the ones stuck behind them. Every crossing is still captured once, teleports are counted."""
    import sumolib

    (tmp_path / "road.nod.xml").write_text(
        '<nodes><node id="A" x="0" y="0"/><node id="B" x="600" y="0"/>'
        '<node id="C" x="1200" y="0"/></nodes>'
    )
    (tmp_path / "road.edg.xml").write_text(
        '<edges><edge id="AB" from="A" to="B" numLanes="2" speed="13.89"/>'
        '<edge id="BC" from="B" to="C" numLanes="2" speed="13.89"/></edges>'
    )
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "-n",
            "road.nod.xml",
            "-e",
            "road.edg.xml",
            "-o",
            "road.net.xml",
            "--no-turnarounds",
            "true",
        ],
        cwd=tmp_path,
        check=True,
        capture_output=True,
    )
    hump_files.place_command(
        tmp_path / "road.net.xml",
        ["AB", "BC"],
        300,
        "sinusoidal",
        0.1,
        3.7,
        {},
        150,
        False,
        tmp_path / "road.humps.add.xml",
    )
    (tmp_path / "stop.rou.xml").write_text("""<routes>
    <vehicle id="breakdown" depart="20" departLane="0" departSpeed="max">
        <route edges="AB BC"/>
        <stop lane="BC_0" endPos="400" duration="200"/>
    </vehicle>
    <vehicle id="breakdown2" depart="20" departLane="1" departSpeed="max">
        <route edges="AB BC"/>
        <stop lane="BC_1" endPos="400" duration="200"/>
    </vehicle>
</routes>
""")
    (tmp_path / "road.toml").write_text("""
seed = 3
duration_s = 300
[sumo]
net = "road.net.xml"
route_files = ["stop.rou.xml"]
options = ["--time-to-teleport", "20"]
[humps]
file = "road.humps.add.xml"
[[demand.flow]]
edges = ["AB", "BC"]
vehicles_per_hour = 1200
mix = { car = 0.7, truck = 0.3 }
[corridor]
edges = ["AB", "BC"]
""")
    result = run_scenario(tmp_path / "road.toml", tmp_path / "out", progress=False)
    crossings = result.crossings
    assert not crossings.duplicated(["vehicle_id", "hump_id"]).any()
    assert result.metadata["excluded"]["humps"]["teleported"] > 0
    fcd = pd.read_csv(result.out_dir / "sumo" / "humps.fcd.csv", sep=";").dropna()
    lanes = fcd.groupby("vehicle_id").vehicle_lane.nunique()
    assert (lanes > 1).sum() > 10  # lane changes happened
    # Vehicles that changed lanes were captured at every hump they drove over, once each. Who
    # drove over which hump comes from SUMO's own FCD (1 s samples of the front): a sample on
    # the hump's edge ahead of it and a later one past its trailing edge by the wheelbase of
    # the vehicle's ride model (where the controller's trace ends). A vehicle teleported past
    # a hump has no such pair.
    road = hump_files.load_net(tmp_path / "road.net.xml")
    humps = hump_files.read_humps(tmp_path / "road.humps.add.xml", road)
    assert len(humps) == 4  # 1200 m of road, every 300 m from 150 m
    ride_class = dict(zip(crossings.vtype, crossings.ride_class))  # the mix's car and truck
    fcd["edge"] = fcd.vehicle_lane.str.rsplit("_", n=1).str[0]
    fcd = fcd[fcd.vehicle_id.str.startswith("flow0.")]  # the flow's, not the breakdowns
    fcd["wheelbase_m"] = (
        fcd.vehicle_id.str.split(".")
        .str[1]
        .map(lambda vtype: get_vehicle(ride_class[vtype]).state_space().axle_offsets_m.max())
    )
    driven = {}
    for hump in humps:
        on_edge = fcd[fcd.edge == hump.edge_id]
        before = on_edge[on_edge.vehicle_pos < hump.pos_m].groupby("vehicle_id").timestep_time.min()
        past = on_edge[
            on_edge.vehicle_pos > hump.pos_m + hump.profile.length_m + on_edge.wheelbase_m
        ]
        after = past.groupby("vehicle_id").timestep_time.max()
        for vehicle_id in before.index.intersection(after.index):
            if after[vehicle_id] > before[vehicle_id]:
                driven.setdefault(vehicle_id, set()).add(hump.id)
    captured = crossings.groupby("vehicle_id").hump_id.agg(set)
    changed = [v for v in lanes[lanes > 1].index if v in driven]
    assert len(changed) > 10
    missed = {v: driven[v] - captured.get(v, set()) for v in changed}
    assert not any(missed.values()), {v: m for v, m in missed.items() if m}
    # And no crossing was captured that SUMO's FCD does not show, for the vehicles that
    # arrived (the FCD has no sample of the run's last step: vehicles still on the road at the
    # end may have cleared a hump in it).
    tripinfo = ET.parse(result.out_dir / "sumo" / "humps.tripinfo.xml").getroot()
    arrived = {t.get("id") for t in tripinfo.iter("tripinfo")} & set(driven)
    assert len(arrived) > 10
    extra = {v: captured.get(v, set()) - driven[v] for v in arrived}
    assert not any(extra.values()), {v: h for v, h in extra.items() if h}


def test_traces_have_every_step_over_the_hump_and_match_sumo_fcd(tmp_path):
    """Each trace holds every SUMO step from just ahead of the leading edge until the rear axle
    has passed the trailing edge, and its speeds are SUMO's own: its FCD output, written with 2
    decimals (hence the 0.006 m/s tolerance). SUMO labels a step's output with the time the
    step began, while the controller sees the result when ``simulation.getTime()`` already
    reads the next step (TraCI runs before the move: SUMO's docs, Simulation_Loop): sample
    time t is FCD time t - step."""
    from humpsim.traffic import scenario as scenario_files
    from humpsim.traffic.simulate import Simulation, run_simulation

    scenario = scenario_files.load_scenario(write_scenario(tmp_path, duration_s=200))
    net = hump_files.load_net(scenario.net)
    humps = {h.id: h for h in scenario_files.read_scenario_humps(scenario, net)}
    routes = scenario_files.write_demand(scenario, tmp_path / "demand.rou.xml")
    record = run_simulation(
        scenario_files.RunInputs(scenario, net, list(humps.values())),
        Simulation("t.", list(humps.values()), True, routes, tmp_path),
    )
    assert len(record.traces) > 50
    step_s = scenario.step_length_s
    fcd = pd.read_csv(record.fcd, sep=";").set_index(["vehicle_id", "timestep_time"])
    compared = 0
    for trace in record.traces:
        t, x = np.asarray(trace.time_s), np.asarray(trace.position_m)
        # Until the last axle has left: the hump's length plus the car's wheelbase.
        end_m = humps[trace.hump_id].profile.length_m + get_vehicle("passenger").wheelbase_m
        assert trace.end_m == pytest.approx(end_m)
        assert np.allclose(np.diff(t), step_s), trace.vehicle_id
        assert -5.0 < x[0] <= 0.0 and x[-1] >= end_m and x[-2] < end_m
        for time_s, speed in zip(t - step_s, trace.speed_ms):
            key = (trace.vehicle_id, round(time_s))
            if abs(time_s - round(time_s)) < 1e-6 and key in fcd.index:
                assert speed == pytest.approx(fcd.loc[key, "vehicle_speed"], abs=0.006)
                compared += 1
    assert compared > 50


def test_sumo_messages_go_to_the_log_and_progress_to_the_terminal(tmp_path, capfd):
    """SUMO's console output stays in the run's messages log over the whole step loop, while
    each progress call (every 10 simulated s, with the time simulated since the begin) writes
    to the terminal; the log keeps nothing of the progress."""
    import os

    from humpsim.traffic import scenario as scenario_files
    from humpsim.traffic.simulate import PROGRESS_EVERY_S, Simulation, run_simulation

    path = write_scenario(tmp_path, duration_s=60)
    path.write_text(path.read_text().replace("[humps]", 'options = ["--verbose", "true"]\n[humps]'))
    scenario = scenario_files.load_scenario(path)
    inputs = scenario_files.read_run_inputs(scenario)
    routes = scenario_files.write_demand(scenario, tmp_path / "demand.rou.xml")
    reported = []

    def progress(elapsed_s):
        reported.append(elapsed_s)
        os.write(2, f"progress {elapsed_s:g}\n".encode())

    simulation = Simulation("t.", inputs.humps, True, routes, tmp_path)
    run_simulation(inputs, simulation, progress=progress)
    err = capfd.readouterr().err
    assert reported == pytest.approx([PROGRESS_EVERY_S * k for k in range(1, 7)], abs=0.11)
    assert [line.split()[0] for line in err.splitlines()] == ["progress"] * len(reported)
    log = (tmp_path / "t.sumo-messages.log").read_text()
    assert "Loading net-file" in log and "progress" not in log


def test_scenario_chooses_vehicle_models_rated_outputs_and_parameters(tmp_path):
    """``[vehicles]``: the quarter car for every class, or a bus rating only its rear seat,
    or a stiffer car seat, reach both the drivers (their crossing speeds) and the metrics."""
    mix = {"car": 0.8, "bus": 0.2}
    default = run_scenario(
        write_scenario(tmp_path, name="default", duration_s=200, mix=mix),
        tmp_path / "default",
        progress=False,
    ).crossings
    chosen = run_scenario(
        write_scenario(
            tmp_path,
            name="chosen",
            duration_s=200,
            mix=mix,
            extra=(
                "[vehicles]\nrated = { bus = ['rear_seat'] }\n"
                "parameters = { passenger = { 'driver_seat.seat_hz' = 6.0 } }\n"
            ),
        ),
        tmp_path / "chosen",
        progress=False,
    ).crossings
    buses = chosen[chosen.ride_class == "bus"]
    assert len(buses) > 3
    # The bus's summaries rate its rear seat alone, which is among the passengers before.
    assert (buses.rated_peak_accel_g == buses.rear_seat_peak_accel_g).all()
    before = default[default.ride_class == "bus"]
    assert (before.rated_peak_accel_g >= before.rear_seat_peak_accel_g).all()
    # A stiffer seat changes what the car's driver feels, hence the drivers' speeds.
    cars = chosen[chosen.ride_class == "passenger"].set_index(["vehicle_id", "hump_id"])
    cars_before = default[default.ride_class == "passenger"].set_index(["vehicle_id", "hump_id"])
    common = cars.index.intersection(cars_before.index)
    assert len(common) > 20
    assert (cars.loc[common].target_speed_kmh != cars_before.loc[common].target_speed_kmh).any()
    quarter = run_scenario(
        write_scenario(tmp_path, name="quarter", duration_s=200, mix=mix),
        tmp_path / "quarter",
        progress=False,
        vehicle_model="quarter-car",
    )
    assert (
        "body_peak_accel_g" in quarter.crossings
        and "driver_seat_peak_accel_g" not in quarter.crossings
    )
    assert quarter.metadata["resolved"]["vehicles"]["bus"]["kind"] == "quarter-car"


def test_bad_vehicles_table_is_one_line(tmp_path):
    from humpsim.traffic import scenario as scenario_files

    for extra, message in (
        ("[vehicles]\nrated = { bus = ['roof'] }", r"vehicles\.rated\.bus: .*roof"),
        (
            "[vehicles]\nparameters = { passenger = { 'ms_kg' = 300 } }",
            r"vehicles\.parameters\.passenger: .*has no parameter 'ms_kg'",
        ),
        (
            "[vehicles]\nmodel = 'quarter-car'\nrated = { bus = ['front_seat'] }",
            r"vehicles\.rated\.bus: .*cannot be chosen",
        ),
        ("[vehicles]\nmodel = 'tank'", r"vehicles\.model"),
    ):
        path = write_scenario(tmp_path, name="bad", extra=extra)
        with pytest.raises(scenario_files.ScenarioError, match=message):
            scenario_files.load_scenario(path)


def test_trace_batches_cut_in_order_within_the_budget():
    """Runs of consecutive traces spanning at most the budget; a longer trace alone."""
    spans = [3.0, 4.0, 2.0, 9.0, 1.0, 1.0]
    traces = [ride.SpeedTrace(np.array([0.0, s]), np.zeros(2), np.zeros(2)) for s in spans]
    assert run_module.trace_batches([0, 1, 2, 3, 4, 5], traces, 7.0) == [[0, 1], [2], [3], [4, 5]]
    assert run_module.trace_batches([5, 0], traces, 100.0) == [[5, 0]]


def test_crossings_do_not_depend_on_the_batches(tmp_path, monkeypatch):
    """A city's crossings are evaluated in batches of bounded size: cutting the traces into
    batches of one or two crossings each gives the same table as one batch per design and
    class (the solver treats each crossing on its own)."""
    scenario = write_scenario(tmp_path, duration_s=200, mix={"car": 0.9, "bus": 0.1})
    whole = run_scenario(scenario, tmp_path / "whole", progress=False).crossings
    monkeypatch.setattr(run_module, "TRACE_BATCH_S", 1.0)
    cut = run_scenario(scenario, tmp_path / "cut", progress=False).crossings
    assert len(whole) > 20
    pd.testing.assert_frame_equal(whole, cut)
