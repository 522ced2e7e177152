"""The shipped real scenario, Bologna "Pasubio" (scenarios/bologna/README.md), run through the
command line as a user runs it, shortened to its first 600 s by the scenario file's own
``duration_s`` (none of the scenario's files edited).

A copy of scenarios/bologna/ and scenarios/bologna.toml in a temporary folder, with two
additions in the copied scenario file only: one more hump on edge 56[0], a two-lane street of
several bus lines (so that buses cross a hump: the shipped humps keep off bus routes), and the
scenario's "ignoring" vClass mapped to ride class "none" (so that vehicles without a ride
model occur: the scenario has no bicycles). Expected values come from the scenario's files
(its detectors, its routes, its vTypes), not from the code.
"""

import contextlib
import hashlib
import io
import json
import shutil
import stat
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest

from humpsim import cli
from humpsim.traffic import humps as hump_files

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "scenarios" / "bologna"
WINDOW_S = 600
BUS_EDGE = "56[0]"


def _folder_state(folder):
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def bologna(tmp_path_factory):
    """(folder, its state before, the result dir, run.json, crossings, stdout) of one CLI
    run, the folder read-only meanwhile."""
    tmp = tmp_path_factory.mktemp("bologna")
    shutil.copytree(SHIPPED, tmp / "bologna")
    before = _folder_state(tmp / "bologna")
    _set_writable(tmp / "bologna", False)  # root may write anyway: the hashes are compared
    scenario = (ROOT / "scenarios" / "bologna.toml").read_text()
    assert 'file = "bologna/humps.add.xml"' in scenario and "[ride_classes]" in scenario
    scenario = f"duration_s = {WINDOW_S}\n" + scenario
    scenario = scenario.replace(
        'file = "bologna/humps.add.xml"', 'files = ["bologna/humps.add.xml", "bus.humps.add.xml"]'
    )
    scenario = scenario.replace(
        "[ride_classes]", '[ride_classes]\nby_vclass = { ignoring = "none" }'
    )
    (tmp / "bologna.toml").write_text(scenario)
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(tmp)
        code, _, err = _cli(
            [
                "place",
                "--net",
                "bologna/pasubio/pasubio_buslanes.net.xml",
                "--edges",
                BUS_EDGE,
                "--spacing-m",
                "200",
                "--offset-m",
                "100",
                "--profile",
                "sinusoidal",
                "--height-m",
                "0.08",
                "--length-m",
                "3.7",
                "--id-prefix",
                "bus-",
                "-o",
                "bus.humps.add.xml",
            ]
        )
        assert code == 0, err
        code, out, err = _cli(["run", "bologna.toml", "--out", "res", "--quiet", "--no-plots"])
        assert code == 0, err
    result = tmp / "res"
    meta = json.loads((result / "run.json").read_text())
    yield tmp / "bologna", before, result, meta, pd.read_parquet(result / "crossings.parquet"), out
    _set_writable(tmp / "bologna", True)


def _set_writable(folder, writable):
    for path in [folder, *folder.rglob("*")]:
        mode = path.stat().st_mode
        path.chmod(mode | stat.S_IWUSR if writable else mode & ~0o222)


def _cli(argv):
    """(exit code, stdout, stderr) of ``humpsim argv`` in this process (cli_helpers.run needs
    a function-scoped capture fixture; this fixture is module-scoped)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(argv)
        except SystemExit as stop:
            code = stop.code
    return code, out.getvalue(), err.getvalue()


def test_the_scenario_folder_is_left_as_it_was(bologna):
    folder, before, *_ = bologna
    assert _folder_state(folder) == before
    assert not (folder / "pasubio" / "e1_output.xml").exists()


def test_its_own_outputs_are_in_the_result_for_both_runs(bologna):
    folder, _, result, meta, *_ = bologna
    detectors = ET.parse(folder / "pasubio" / "pasubio_detectors.add.xml").getroot()
    declared = {d.get("id") for d in detectors.iter("e1Detector")}  # the uncommented ones
    assert len(declared) > 20
    for run_name in ("baseline", "humps"):
        e1 = ET.parse(result / "sumo" / f"{run_name}.e1_output.xml").getroot()
        intervals = list(e1.iter("interval"))
        assert {i.get("id") for i in intervals} == declared
        # freq 1800 s, cut at the end of the 600 s run
        assert {(float(i.get("begin")), float(i.get("end"))) for i in intervals} == {
            (0.0, float(WINDOW_S))
        }
        log = (result / "sumo" / f"{run_name}.sumo_log.txt").read_text()
        assert "Loading net-file" in log
        trips = ET.parse(result / "sumo" / f"{run_name}.tripinfo.xml").getroot()
        # about 1,440 departures in 600 s (8,664 cars in an hour), most trips a few minutes
        assert sum(1 for _ in trips.iter("tripinfo")) > 500
        assert meta["window"]["ended_s"][run_name] == WINDOW_S
        # no corridor: no FCD output (SUMO's FCD device would look at every vehicle)
        assert not (result / "sumo" / f"{run_name}.fcd.csv").exists()
    assert "--fcd-output" not in meta["sumo_command"]


def test_crossings_are_captured_and_buses_are_buses(bologna):
    *_, meta, crossings, _ = bologna
    assert len(crossings) == meta["crossings"] > 500
    buses = crossings[crossings.vtype == "bus"]
    assert len(buses) > 0 and set(buses.ride_class) == {"bus"}
    assert set(buses.hump_id) <= {h for h in crossings.hump_id if h.startswith("bus-")}
    # the scenario file's by_vtype: the van and delivery shapes are vans, the other cars cars
    by_vtype = crossings.groupby("vtype").ride_class.agg(set).to_dict()
    assert by_vtype.get("passenger4", {"van"}) == {"van"} == by_vtype.get("passenger5", {"van"})
    assert by_vtype["passenger1"] == {"passenger"}
    # the shipped humps: a car's crossing there is slower than the same car's pass in the
    # baseline for most of them
    shipped = crossings[~crossings.hump_id.str.startswith("bus-")]
    assert (shipped.crossing_speed_mean_kmh < shipped.baseline_speed_kmh).mean() > 0.7


def test_vehicles_without_a_ride_model_are_left_out_and_counted(bologna):
    folder, _, result, meta, crossings, out = bologna
    # by_vtype is looked up first: the van and delivery shapes of vClass "ignoring" stay vans
    vans = {"ignoring4", "ignoring5"}
    ignoring = crossings[crossings.vclass == "ignoring"]
    assert set(ignoring.vtype) <= vans and set(ignoring.ride_class) <= {"van"}
    counted = meta["no_ride_model_by_vclass"]["humps"]
    assert set(counted) == {"ignoring"}
    assert meta["excluded"]["humps"]["no_ride_model"] == counted["ignoring"]
    assert f"no_ride_model {counted['ignoring']}" in out
    # Pairs: the humps on each "none" vehicle's route. At least those of the ones that
    # arrived, at most those of all "ignoring" vehicles due to depart in the window.
    net = hump_files.load_net(folder / "pasubio" / "pasubio_buslanes.net.xml")
    humps = hump_files.read_hump_files(
        [folder / "humps.add.xml", folder.parent / "bus.humps.add.xml"], net
    )
    humps_on = pd.Series([h.edge_id for h in humps]).value_counts().to_dict()
    routes = ET.parse(folder / "pasubio" / "pasubio.rou.xml").getroot()
    pairs = {
        v.get("id"): sum(
            humps_on.get(e, 0) for e in dict.fromkeys(v.find("route").get("edges").split())
        )
        for v in routes.iter("vehicle")
        if v.get("type") == "ignoring" and float(v.get("depart")) < WINDOW_S
    }
    trips = ET.parse(result / "sumo" / "humps.tripinfo.xml").getroot()
    arrived = [
        t.get("id")
        for t in trips.iter("tripinfo")
        if t.get("vType").startswith("ignoring") and t.get("vType") not in vans
    ]
    assert arrived
    assert 0 < sum(pairs[v] for v in arrived) <= counted["ignoring"] <= sum(pairs.values())


def test_every_hump_of_the_scheme_has_its_row_and_the_counts_agree(bologna):
    """Every POI of the two hump files (both directions twice) is a row of
    summary_by_hump.csv, those nobody crossed in the 600 s with 0 crossings; run.json and the
    terminal count the same; without a corridor nothing corridor-shaped is written."""
    folder, _, result, meta, crossings, out = bologna
    declared, directional = [], set()
    for path in (folder / "humps.add.xml", folder.parent / "bus.humps.add.xml"):
        for poi in ET.parse(path).getroot().iter("poi"):
            declared.append(poi.get("id"))
            directional.add(poi.get("id"))
            params = {p.get("key"): p.get("value") for p in poi.iter("param")}
            if params.get("both_directions") == "true":
                directional.add(f"{poi.get('id')}@reverse")
    by_hump = pd.read_csv(result / "summary_by_hump.csv")
    assert len(by_hump) == len(directional) and set(by_hump.hump_id) == directional
    assert by_hump.crossings.sum() == len(crossings) == meta["crossings"]
    idle = set(by_hump.hump_id[by_hump.crossings == 0])
    assert idle == directional - set(crossings.hump_id) and idle  # some see no car in 600 s
    assert meta["humps"]["declared"] == len(declared)
    assert meta["humps"]["directional"] == len(directional)
    assert meta["humps"]["crossed"] == len(directional) - len(idle)
    assert set(meta["humps"]["no_traffic"]) == idle
    assert (
        f"humps: {len(declared)} in the hump file(s), {len(directional)} directional "
        f"({len(directional) - len(declared)} serve both directions); "
        f"{len(directional) - len(idle)} of the {len(directional)} crossed by traffic, "
        f"{len(idle)} carried none"
    ) in out
    assert not list(result.glob("speed_along_corridor.*"))
    assert "NaN" not in out and "no [corridor] edges in the scenario" in out
