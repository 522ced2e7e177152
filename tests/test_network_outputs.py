"""Network outputs of a run (traffic, emissions, noise per edge, street and design; maps), with
real SUMO on the corridor network, checked against hand reasoning and SUMO's own emission tool.

The flat-speed run: cars that never vary their speed (``sigma`` 0, speed factor exactly 1,
inserted at the limit) on the corridor, 10 eastbound over the humped chain and 40 westbound on
the unhumped opposite edges, far apart (24 s and 6 s headways), all arrived before the end. In
the baseline every car drives at the limit, 50 km/h = 13.889 m/s, everywhere.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import matplotlib.image
import matplotlib.pyplot
import numpy as np
import pandas as pd
import pytest
import sumolib

from humpsim.profiles import make_profile
from humpsim.traffic import humps as hump_files
from humpsim.traffic import maps, network_outputs
from humpsim.traffic.run import run_scenario

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
EASTBOUND = ["E0", "E1", "E2", "E3"]
LANE_M = {"E0": 222.8, "E1": 245.6, "E2": 255.6, "E3": 232.8}  # networks/README.md
LIMIT_MS = 50 / 3.6
EAST, WEST = 10, 40
CAR_CLASS = "HBEFA4/PC_petrol_Euro-4"  # SUMO 1.23+'s default for vClass passenger

ROUTES = """<routes>
    <vType id="steady" vClass="passenger" sigma="0" speedFactor="1" speedDev="0"/>
    <flow id="east" type="steady" from="E0" to="E3" via="E1 E2" begin="0" end="240"
          period="24" departSpeed="max" departLane="best"/>
    <flow id="west" type="steady" from="-E3" to="-E0" via="-E2 -E1" begin="0" end="240"
          period="6" departSpeed="max" departLane="best"/>
</routes>
"""


@pytest.fixture(scope="module")
def flat_run(tmp_path_factory):
    """Humps along the eastbound chain only; demand from a route file, no [corridor]."""
    tmp = tmp_path_factory.mktemp("flat")
    (tmp / "steady.rou.xml").write_text(ROUTES)
    hump_files.place_command(
        CORRIDOR, EASTBOUND, 200.0, "sinusoidal", 0.10, 3.7, {}, 120.0, False,
        tmp / "east.humps.add.xml",
    )  # fmt: skip
    (tmp / "flat.toml").write_text(
        f"""name = "flat"
seed = 3
duration_s = 400
[sumo]
net = "{CORRIDOR}"
route_files = ["steady.rou.xml"]
[humps]
file = "east.humps.add.xml"
"""
    )
    return run_scenario(tmp / "flat.toml", tmp / "out", progress=False)


def edges_table(result):
    return pd.read_csv(result.out_dir / "network_edges.csv").set_index("edge_id")


def test_vehicle_km_and_hours_are_vehicles_times_length(flat_run):
    """A vehicle driving a whole edge covers its length: vehicle-km = vehicles x length, and
    at the limit vehicle-h = vehicle-km / 50 km/h."""
    edges = edges_table(flat_run)
    for edge in ("E1", "E2"):  # driven end to end (not the departure or arrival edge)
        row = edges.loc[edge]
        assert row.baseline_vehicles == EAST and row.vehicles == EAST
        # 1e-4: SUMO writes distances with two decimals
        assert row.baseline_vehicle_km == pytest.approx(EAST * LANE_M[edge] / 1000, rel=1e-4)
        assert row.vehicle_km == pytest.approx(EAST * LANE_M[edge] / 1000, rel=1e-4)
        # 1e-3: SUMO writes the mean speed with two decimals (13.89 for 13.8889 m/s)
        assert row.baseline_vehicle_h == pytest.approx(
            EAST * LANE_M[edge] / LIMIT_MS / 3600, rel=1e-3
        )
        assert row.baseline_speed_kmh == pytest.approx(50.0, rel=1e-3)
    assert edges.loc["-E1"].baseline_vehicle_km == pytest.approx(WEST * 0.2456, rel=1e-4)
    # The network: every car drove the whole 1000 m of its direction (edges and junctions,
    # networks/README.md) but the length it stands in at departure (its front starts one car
    # length, 5 m, into the first edge).
    totals = pd.read_csv(flat_run.out_dir / "network_totals.csv").set_index("run")
    expected_km = (EAST + WEST) * (1000.0 - 5.0) / 1000
    # 1e-3: the two-decimal distances, and the front's first step on the departure lane
    assert totals.loc["baseline", "vehicle_km"] == pytest.approx(expected_km, rel=1e-3)


def driving_cycle_g_per_km(tmp_path, emission_class, speed_ms):
    """SUMO's emission tool at a constant speed: (CO2, NOx, PMx, fuel) [g/km]."""
    cycle = tmp_path / "steady.cycle"
    cycle.write_text("".join(f"{t} {speed_ms} 0\n" for t in range(60)))
    summed = tmp_path / "steady.sum.csv"
    subprocess.run(
        [
            sumolib.checkBinary("emissionsDrivingCycle"),
            "-t", str(cycle), "--timeline-file.separator", " ", "-e", emission_class,
            "-o", str(tmp_path / "steady.out"), "--sum-output", str(summed),
        ],
        check=True,
        capture_output=True,
    )  # fmt: skip
    row = pd.read_csv(summed).iloc[0]
    return {"co2": row.CO2, "nox": row.NOx, "pmx": row.PM, "fuel": row.FC}


def test_emissions_per_km_at_constant_speed_match_hbefa(flat_run, tmp_path):
    """At a constant 50 km/h the edge's emissions per vehicle-km are HBEFA's (SUMO's
    HBEFA 4.2 fit for the cars' default class) at 50 km/h and no acceleration, as SUMO's
    emissionsDrivingCycle computes it outside any simulation."""
    reference = driving_cycle_g_per_km(tmp_path, CAR_CLASS, LIMIT_MS)
    assert reference["co2"] == pytest.approx(148, abs=5)  # a petrol Euro 4 car, urban
    edges = edges_table(flat_run)
    for edge in ("E1", "E2", "-E1"):
        row = edges.loc[edge]
        for name, grams_per_km in reference.items():
            # 1 %: two-decimal mg outputs of small PMx and NOx amounts per edge
            assert row[f"baseline_{name}_g"] / row.baseline_vehicle_km == pytest.approx(
                grams_per_km, rel=0.01
            ), (edge, name)


def test_humps_raise_co2_per_vehicle_km_on_the_humped_street_only(flat_run):
    """Humps make every car brake to its crossing speed and accelerate back to the limit:
    the accelerations ask for engine power that steady driving does not, and HBEFA's
    consumption per km rises as urban speeds fall, so CO2 per vehicle-km on the humped
    chain rises. The westbound cars meet no hump and nobody else: theirs does not change."""
    by_design = pd.read_csv(flat_run.out_dir / "summary_by_design.csv").iloc[0]
    assert by_design.street_co2_g_per_vkm > 1.1 * by_design.baseline_street_co2_g_per_vkm
    edges = edges_table(flat_run)
    west = edges.loc[["-E0", "-E1", "-E2", "-E3"]]
    # 1e-3: the same cars at the same speeds: only output rounding differs
    assert west.co2_g.sum() == pytest.approx(west.baseline_co2_g.sum(), rel=1e-3)
    streets = pd.read_csv(flat_run.out_dir / "network_streets.csv").set_index("street")
    assert list(streets.index) == ["(other unnamed edges)", "(unnamed) J0 - J4"]
    humped = streets.loc["(unnamed) J0 - J4"]
    assert humped.humped_edges == 4 and humped.length_m == pytest.approx(sum(LANE_M.values()))
    assert humped.change_co2_g_per_vkm > 0 and humped.change_travel_time_s > 0


def test_per_street_figures_without_a_corridor(flat_run):
    """No [corridor] and no flows: the corridor figures are left out, the humped streets' are
    there. Baseline travel time along the humped chain: its length at the limit."""
    by_design = pd.read_csv(flat_run.out_dir / "summary_by_design.csv").iloc[0]
    assert "mean_travel_time_s" not in by_design.index
    street = [c for c in by_design.index if c.startswith(("street_", "baseline_street_"))]
    assert len(street) == len(network_outputs.STREET_COLUMNS)
    assert np.isfinite(by_design[street].astype(float)).all()
    # 1e-3: the two-decimal mean speeds
    assert by_design.baseline_street_travel_time_s == pytest.approx(
        sum(LANE_M.values()) / LIMIT_MS, rel=1e-3
    )
    assert by_design.street_delay_s > 0
    network = json.loads((flat_run.out_dir / "run.json").read_text())["network"]
    assert network["designs"][0]["baseline_travel_time_s"] == pytest.approx(
        by_design.baseline_street_travel_time_s
    )
    moved = network["diversion"]
    assert moved["humped_baseline_vehicles"] == 4 * EAST  # 10 cars on each of 4 edges
    assert moved["share_left_humped_streets"] == 0.0  # fixed routes, all arrived
    assert moved["edges_gaining_vehicles"] == 0


def test_noise_adds_energetically(flat_run):
    """Four times the cars at the same speed on an edge of the same length is four times the
    sound energy: +10 lg 4 = 6.02 dB. The two directions together, per metre of road:
    energies (1 + 4) over twice the length, 10 lg(5/2) = 3.98 dB above the eastbound edge
    alone (an arithmetic mean of the levels would say 3.01 dB)."""
    edges = edges_table(flat_run)
    east, west = edges.loc["E1"], edges.loc["-E1"]  # both 245.6 m
    # 0.02 dB: SUMO writes levels with two decimals
    assert west.baseline_noise_dba - east.baseline_noise_dba == pytest.approx(6.02, abs=0.02)
    pair = edges.loc[["E1", "-E1"]]
    both = network_outputs.level_per_m_db(pair.baseline_noise_dba, pair.length_m.sum())
    assert both - east.baseline_noise_per_m_dba == pytest.approx(3.98, abs=0.02)
    # Measured on the humped street's edges in both directions only (SUMO's costliest output)
    assert edges.humped.sum() == 4 and edges.baseline_noise_dba.notna().sum() == 8
    assert np.isnan(edges.loc["N1"].baseline_noise_dba)  # a side street: not silence, unknown
    assert network_outputs.energetic_sum_db([60.0, 60.0]) == pytest.approx(63.0103, abs=1e-4)
    assert network_outputs.energetic_sum_db([0.0]) != network_outputs.energetic_sum_db([0.0] * 2)


def test_maps_render_with_the_humps(flat_run):
    """The maps decode as images; each hump sits where its lane position puts it (on E1,
    pos 0 is at x = 237.2 m, networks/README.md), is drawn there in black and labelled with
    its number (ids h1, h2, ...: the prefix h named once)."""
    for name in ("network_map.png", "volume_change_map.png", "speed_change_map.png"):
        image = matplotlib.image.imread(flat_run.out_dir / name)
        assert image.ndim == 3 and min(image.shape[:2]) > 200, name
    net = hump_files.load_net(CORRIDOR)
    humps = hump_files.read_humps(flat_run.metadata["resolved"]["humps_files"][0], net)
    points = maps.hump_points(net, humps)
    on_e1 = [i for i, h in enumerate(humps) if h.edge_id == "E1"]
    assert on_e1
    for i in on_e1:
        # 0.01 m: the shape is the straight lane; the direction shift is across it
        assert points[i, 0] == pytest.approx(237.2 + humps[i].pos_m + 3.7 / 2, abs=0.01)
        assert points[i, 1] < -1.6  # the eastbound lane (y = -1.6 m), shifted to its right

    fig = maps.map_figure(net, humps, edges_table(flat_run).reset_index(), "change_vehicles", "")
    map_ax, bar_ax = fig.axes
    labels = sorted(t.get_text() for t in map_ax.texts)
    assert labels == sorted(h.id.removeprefix("h") for h in humps)
    # the colour bar as tall as the map
    assert bar_ax.get_position().height == pytest.approx(map_ax.get_position().height)
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())[..., :3]
    for x, y in map_ax.transData.transform(points):
        row, column = int(round(image.shape[0] - y)), int(round(x))
        around = image[row - 2 : row + 3, column - 2 : column + 3]
        assert (around.max(axis=2) < 60).any(), (x, y)  # a black tick across the lane
    matplotlib.pyplot.close(fig)


def test_maps_show_the_humped_area():
    """A map of humps on E1 alone shows E1 and a margin, not the whole 1 km corridor, and no
    thinner than ASPECT_RANGE allows; without humps, the whole network."""
    net = hump_files.load_net(CORRIDOR)
    humps = hump_files.place_humps(net, ["E1"], 100.0, make_profile("sinusoidal", 0.1, 3.7)).humps
    (nx0, ny0), (nx1, ny1) = net.getBBoxXY()
    frame = maps.map_frame(net, humps)
    e1 = np.asarray(net.getEdge("E1").getShape())
    assert nx0 < frame.x0 < e1[:, 0].min() - maps.MIN_MARGIN_M
    assert e1[:, 0].max() + maps.MIN_MARGIN_M < frame.x1 < nx1
    assert maps.ASPECT_RANGE[0] <= frame.aspect <= maps.ASPECT_RANGE[1]
    whole = maps.map_frame(net, [])
    assert whole.x0 < nx0 and whole.x1 > nx1 and whole.y0 < ny0 and whole.y1 > ny1


def test_direction_weights_and_along():
    """A two-way street counts its length once and averages its directions."""
    weights = network_outputs.direction_weights(["a", "b", "c"], {"a": "b", "b": "a", "c": "x"})
    assert list(weights) == [0.5, 0.5, 1.0]
    table = pd.DataFrame(
        {"length_m": [100.0, 100.0, 50.0], "vehicle_km": [1.0, 2.0, 0.5], "q": [10.0, 40.0, 5.0]},
        index=["a", "b", "c"],
    )
    # per vehicle: a 0.1 km x 10/km, b 0.1 km x 20/km, averaged: 1.5; c 0.05 km x 10/km
    assert network_outputs.along(table, weights, "q") == pytest.approx(1.5 + 0.5)


def test_emissions_and_noise_can_be_left_out(flat_run, tmp_path):
    """`[outputs] emissions = false, noise = false`: SUMO is asked for traffic only, and the
    tables say "not measured" (NaN), not "nothing emitted" (0), while the traffic figures are
    those of the run with every output (same seed, same vehicles)."""
    scenario = (flat_run.out_dir.parent / "flat.toml").read_text()
    (tmp_path / "steady.rou.xml").write_text(ROUTES)
    (tmp_path / "east.humps.add.xml").write_text(
        (flat_run.out_dir.parent / "east.humps.add.xml").read_text()
    )
    (tmp_path / "quiet.toml").write_text(scenario + "[outputs]\nemissions = false\nnoise = false\n")
    lean = run_scenario(tmp_path / "quiet.toml", tmp_path / "out", progress=False)
    requested = (lean.out_dir / "sumo" / "humps.edgedata.add.xml").read_text()
    assert 'type="emissions"' not in requested and "harmonoise" not in requested
    full, lean_edges = edges_table(flat_run), edges_table(lean)
    assert lean_edges.co2_g.isna().all() and lean_edges.noise_dba.isna().all()
    assert full.loc["E1", "co2_g"] > 0
    pd.testing.assert_series_equal(lean_edges.vehicle_km, full.vehicle_km)
    totals = pd.read_csv(lean.out_dir / "network_totals.csv")
    assert totals.filter(like="co2").isna().all().all()
