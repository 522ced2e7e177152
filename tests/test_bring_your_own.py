"""A user's own SUMO scenario run as it is: without an end it runs until its demand is done,
its outputs land in the result directory (its folder untouched), vehicles without a ride model
are left out and counted, and SUMO's messages stay out of the terminal.

On the corridor (networks/README.md): a sumocfg with no end, a route file of cars and
bicycles (the last car departing after the 1800 s humpsim used to run such a scenario for),
a detector in an additional file and a log, all in a folder made read-only (which does not
stop root: the files' hashes are compared too). Expected
counts come from the files written here and the hump file, not from the code.
"""

import hashlib
import json
import os
import shutil
import stat
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest
import sumo  # noqa: F401  before sumolib, so SUMO_HOME is the wheel's
import sumolib

from cli_helpers import run
from humpsim.traffic.simulate import SUBFOLDER_MARGIN

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
HUMPS = ROOT / "scenarios" / "corridor.humps.add.xml"
EASTBOUND = "E0 E1 E2 E3"
CARS = [f"car{i}" for i in range(6)] + ["late"]
BIKES = [f"bike{i}" for i in range(4)]
LATE_DEPART_S = 2000


def _folder_state(folder):
    """Every file under ``folder`` with its SHA-256."""
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def _read_only(folder):
    for path in [folder, *folder.rglob("*")]:
        mode = path.stat().st_mode
        path.chmod(mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))


def _writable(folder):
    for path in [folder, *folder.rglob("*")]:
        path.chmod(path.stat().st_mode | stat.S_IWUSR)


@pytest.fixture
def own_scenario(tmp_path, monkeypatch):
    """tmp_path/own/: run.sumocfg (no end), routes.rou.xml, detectors.add.xml, read-only;
    tmp_path/own.toml names it and the corridor's humps; the current directory is tmp_path."""
    folder = tmp_path / "own"
    folder.mkdir()
    vehicles = [(f"car{i}", "car", 6 * i) for i in range(6)] + [("late", "car", LATE_DEPART_S)]
    vehicles += [(f"bike{i}", "bike", 3 + 6 * i) for i in range(4)]
    (folder / "routes.rou.xml").write_text(
        "<routes>\n"
        '  <vType id="car" vClass="passenger"/>\n'
        '  <vType id="bike" vClass="bicycle"/>\n'
        f'  <route id="east" edges="{EASTBOUND}"/>\n'
        + "".join(
            f'  <vehicle id="{v}" type="{t}" route="east" depart="{d}"/>\n'
            for v, t, d in sorted(vehicles, key=lambda v: v[2])
        )
        + "</routes>\n"
    )
    (folder / "detectors.add.xml").write_text(
        '<additional>\n  <inductionLoop id="loop" lane="E2_0" pos="100" period="60" '
        'file="loop.xml"/>\n</additional>\n'
    )
    (folder / "run.sumocfg").write_text(f"""<configuration>
    <input>
        <net-file value="{CORRIDOR}"/>
        <route-files value="routes.rou.xml"/>
        <additional-files value="detectors.add.xml"/>
    </input>
    <output><tripinfo-output value="trips.xml"/></output>
    <report><log value="own_log.txt"/></report>
</configuration>
""")
    _read_only(folder)
    (tmp_path / "own.toml").write_text(
        f'[sumo]\nsumocfg = "own/run.sumocfg"\n[humps]\nfile = "{HUMPS}"\n'
    )
    monkeypatch.chdir(tmp_path)
    yield folder
    _writable(folder)  # so pytest can clean up


def _eastbound_humps():
    """Humps on the eastbound edges, from the hump file: its POIs' lanes E0_0 .. E3_0."""
    lanes = [p.get("lane") for p in ET.parse(HUMPS).getroot().iter("poi")]
    return sum(lane.rsplit("_", 1)[0] in EASTBOUND.split() for lane in lanes)


def test_own_scenario_runs_until_its_demand_is_done_and_keeps_its_folder(own_scenario, capfd):
    before = _folder_state(own_scenario)
    code, out, err = run(["run", "own.toml", "--out", "res", "--quiet", "--no-plots"], capfd)
    assert code == 0, err
    assert err == "" and "Loading" not in out  # SUMO's messages went to the log
    assert _folder_state(own_scenario) == before  # read-only too: SUMO wrote nothing there
    result = Path("res")
    meta = json.loads((result / "run.json").read_text())
    # No end: as `sumo -c` runs it, until every vehicle has arrived, the late car included.
    assert meta["window"]["rule"] == "until the demand is done"
    assert meta["window"]["last_departure_s"] == LATE_DEPART_S
    for run_name in ("baseline", "humps"):
        trips = ET.parse(result / "sumo" / f"{run_name}.tripinfo.xml").getroot()
        arrived = {t.get("id"): float(t.get("arrival")) for t in trips.iter("tripinfo")}
        assert set(arrived) == set(CARS + BIKES)
        assert meta["window"]["ended_s"][run_name] >= max(arrived.values()) > LATE_DEPART_S
        assert not meta["window"]["capped"][run_name]
        # The scenario's own outputs, of this run, in the result: its detector's and its log.
        loop = ET.parse(result / "sumo" / f"{run_name}.loop.xml").getroot()
        counted = sum(int(i.get("nVehEntered")) for i in loop.iter("interval"))
        assert counted == len(CARS + BIKES)  # each passes the loop on E2 once
        log = (result / "sumo" / f"{run_name}.own_log.txt").read_text()
        assert "Loading net-file" in log
    # Cars are evaluated at every eastbound hump; bicycles have no ride model: left out and
    # counted, one pair per hump on their route.
    humps = _eastbound_humps()
    assert humps == 8
    crossings = meta["crossings"]
    assert crossings == len(CARS) * humps
    excluded = meta["excluded"]["humps"]
    assert excluded["no_ride_model"] == len(BIKES) * humps
    assert meta["no_ride_model_by_vclass"]["humps"] == {"bicycle": len(BIKES) * humps}
    assert sum(excluded.values()) == excluded["no_ride_model"]  # nothing else lost
    assert "no_ride_model 32" in out  # the summary says so


def test_baseline_ends_as_plain_sumo_ends(own_scenario, tmp_path, capfd):
    """The baseline (nobody slowed) is the user's scenario as `sumo -c` runs it: the same
    arrival times as plain sumo on a writable copy of the folder, which ends by itself when
    the demand is done."""
    code, _, err = run(["run", "own.toml", "--out", "res", "--quiet", "--no-plots"], capfd)
    assert code == 0, err
    plain = tmp_path / "plain"
    shutil.copytree(own_scenario, plain)
    _writable(plain)
    sumo_binary = sumolib.checkBinary("sumo")
    # SUMO's own step (the sumocfg names none) and humpsim's seed (docs/scenario-format.md)
    command = [sumo_binary, "-c", str(plain / "run.sumocfg"), "--seed", "42"]
    subprocess.run(command, check=True, capture_output=True)

    def arrivals(path):
        return {t.get("id"): t.get("arrival") for t in ET.parse(path).getroot().iter("tripinfo")}

    assert arrivals(plain / "trips.xml") == arrivals(Path("res/sumo/baseline.tripinfo.xml"))
    assert "All vehicles have left the simulation" in (plain / "own_log.txt").read_text()


def test_sumo_prints_nothing_and_progress_is_a_line_per_phase(own_scenario, tmp_path, capfd):
    """A sumocfg asking for verbose output and statistics: none of it reaches the terminal,
    all of it is in the run's messages log. Without --quiet and with stderr not a terminal
    (as here, captured), progress is a few whole lines, not a bar redrawn in place."""
    (tmp_path / "loud.toml").write_text(
        (tmp_path / "own.toml")
        .read_text()
        .replace(
            "[humps]",
            'options = ["--verbose", "true", "--duration-log.statistics", "true"]\n[humps]',
        )
    )
    code, out, err = run(["run", "loud.toml", "--out", "res", "--no-plots"], capfd)
    assert code == 0, err
    assert "Loading" not in out + err and "Statistics" not in out + err
    messages = Path("res/sumo/humps.sumo-messages.log").read_text()
    assert "Loading net-file" in messages and "Statistics (avg of" in messages
    assert "\r" not in err
    lines = err.splitlines()
    # baseline, humps, ride evaluation (and one a minute in between: this run takes seconds)
    assert [line.split(":")[1].strip() for line in lines] == [
        "baseline (until done; last departure 2000 s)",
        "humps (until done; last departure 2000 s)",
        "ride evaluation",
    ]


def test_end_is_set_with_duration_s_not_sumo_options(own_scenario, tmp_path, capfd):
    """--end is humpsim's to set (duration_s), also for a scenario that has none."""
    (tmp_path / "ended.toml").write_text(
        (tmp_path / "own.toml")
        .read_text()
        .replace("[humps]", 'options = ["--end", "100"]\n[humps]')
    )
    code, _, err = run(["run", "ended.toml", "--out", "res", "--quiet"], capfd)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "sumo.options[0]: '--end' sets an option humpsim sets itself" in err
    assert "give the scenario's duration_s (or the sumocfg's <end>)" in err
    assert not Path("res").exists()


def test_generated_flows_without_an_end_depart_for_1800_s(tmp_path):
    """Flows need a window: without an end they depart for 1800 s from begin_s, and the run
    lasts until their last vehicles have arrived."""
    from humpsim.traffic import scenario as scenario_files

    raw = {
        "begin_s": 100.0,
        "sumo": {"net": str(CORRIDOR)},
        "humps": {"file": str(HUMPS)},
        "demand": {"flow": [{"edges": ["E0", "E3"], "vehicles_per_hour": 60}]},
    }
    scenario = scenario_files.scenario_from_dict(raw, tmp_path / "flows.toml")
    assert scenario.end_s is None
    demand = scenario_files.write_demand(scenario, tmp_path / "demand.rou.xml")
    flows = list(ET.parse(demand).getroot().iter("flow"))
    assert [(f.get("begin"), f.get("end")) for f in flows] == [("100", "1900")]
    assert scenario_files.last_departure_s(scenario) == 1900


def test_last_departure_of_every_kind_of_demand(tmp_path):
    """The latest departure a route file names, read as SUMO reads it: vehicle and trip
    `depart` (also as h:m:s), a flow's `end`, or begin + (number - 1) period without one; a
    triggered departure has no time. Then the run's window: a day's cap after it."""
    from humpsim.traffic import scenario as scenario_files
    from humpsim.traffic.simulate import run_window

    routes = tmp_path / "mixed.rou.xml"
    routes.write_text(
        "<routes>\n"
        '  <vehicle id="a" depart="10"><route edges="E0"/></vehicle>\n'
        '  <trip id="b" depart="0:05:00" from="E0" to="E3"/>\n'
        '  <flow id="c" begin="100" end="700" period="10" from="E0" to="E3"/>\n'
        '  <flow id="d" begin="200" number="61" period="12" from="E0" to="E3"/>\n'
        '  <vehicle id="e" depart="triggered"><route edges="E0"/></vehicle>\n'
        "</routes>\n"
    )
    raw = {
        "sumo": {"net": str(CORRIDOR), "route_files": [str(routes)]},
        "humps": {"file": str(HUMPS)},
    }
    scenario = scenario_files.scenario_from_dict(raw, tmp_path / "mixed.toml")
    # d: 200 + 60 x 12 = 920 s, later than c's 700 s, b's 300 s and a's 10 s
    assert scenario_files.last_departure_s(scenario) == 920
    assert run_window(scenario, 920) == (0.0, 920 + 86400.0, 920)


def _declared_humps():
    """(id, both_directions) of every POI of the corridor's hump file."""
    return [
        (p.get("id"), any(q.get("key") == "both_directions" for q in p.iter("param")))
        for p in ET.parse(HUMPS).getroot().iter("poi")
    ]


def test_every_hump_is_accounted_for_and_no_corridor_is_left_out_not_empty(own_scenario, capfd):
    """The scenario has no [corridor] and drives eastbound only: every directional hump of
    the file has its row of summary_by_hump.csv (the westbound ones with 0 crossings), the
    counts of run.json and the terminal agree with the rows, and what needs a corridor is
    left out with one note saying why, not written empty or as NaN rows."""
    code, out, err = run(["run", "own.toml", "--out", "res", "--quiet"], capfd)
    assert code == 0, err
    result = Path("res")
    declared = _declared_humps()
    assert len(declared) == 8 and all(both for _, both in declared)
    expected = {h for h, _ in declared} | {f"{h}@reverse" for h, _ in declared}
    by_hump = pd.read_csv(result / "summary_by_hump.csv")
    assert len(by_hump) == 16 and set(by_hump.hump_id) == expected
    crossings = pd.read_csv(result / "crossings.csv")
    assert by_hump.crossings.sum() == len(crossings)
    counted = crossings.hump_id.value_counts()
    for row in by_hump.itertuples():
        assert row.crossings == counted.get(row.hump_id, 0)
        assert row.declared_as == row.hump_id.removesuffix("@reverse")
    westbound = by_hump[by_hump.hump_id.str.endswith("@reverse")]
    assert (westbound.crossings == 0).all() and westbound.mean_crossing_speed_kmh.isna().all()
    meta = json.loads((result / "run.json").read_text())
    assert meta["humps"] == {
        "declared": 8,
        "directional": 16,
        "crossed": 8,
        "no_traffic": westbound.hump_id.tolist(),
    }
    assert (
        "humps: 8 in the hump file(s), 16 directional (8 serve both directions); 8 of the 16 "
        "crossed by traffic, 8 carried none (0 crossings in summary_by_hump.csv)"
    ) in out
    # No corridor: no speed profile, no corridor columns, no NaN rows, one note.
    assert not (result / "speed_along_corridor.csv").exists()
    assert not (result / "speed_along_corridor.png").exists()
    assert (result / "crossing_speeds_by_class.png").is_file()
    by_design = pd.read_csv(result / "summary_by_design.csv")
    assert not {"corridor_vehicles", "mean_delay_s", "v85_midway_speed_kmh"} & set(by_design)
    assert "NaN" not in out
    notes = [line for line in out.splitlines() if line.startswith("note: ")]
    assert notes == [f"note: {meta['left_out'][0]}"]
    assert "no [corridor] edges in the scenario" in notes[0]


def test_sumo_command_pastes_from_anywhere_and_results_are_readable(own_scenario, tmp_path, capfd):
    """run.json's sumo_command, pasted into a shell in another folder, runs SUMO on the
    scenario and writes its outputs (the sumocfg's, the detector's, humpsim's) into the
    result's sumo/ as pasted.<name>, none into the scenario's folder; its output prefix climbs
    no more folders than it needs. Result directories and files get the umask's modes."""
    previous = os.umask(0o022)
    try:
        code, _, err = run(["run", "own.toml", "--out", "res", "--quiet", "--no-plots"], capfd)
    finally:
        os.umask(previous)
    assert code == 0, err
    result = Path("res").absolute()
    for path in [result, result / "sumo"]:
        assert stat.S_IMODE(path.stat().st_mode) == 0o755, path
    assert stat.S_IMODE((result / "run.json").stat().st_mode) == 0o644
    before = _folder_state(own_scenario)
    command = json.loads((result / "run.json").read_text())["sumo_command"]
    prefix = command.split("--output-prefix ", 1)[1].split()[0]
    deepest = max(len(own_scenario.parts), len((result / "sumo").parts)) - 1
    assert prefix.count("../") == deepest + SUBFOLDER_MARGIN
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    pasted = subprocess.run(command, shell=True, cwd=elsewhere, capture_output=True, text=True)
    assert pasted.returncode == 0, pasted.stderr
    written = sorted(p.name for p in (result / "sumo").glob("pasted.*"))
    assert written == [
        "pasted.edgedata.xml",
        "pasted.loop.xml",
        "pasted.own_log.txt",
        "pasted.tripinfo.xml",  # humpsim's tripinfo output replaces the sumocfg's
    ]
    assert list(elsewhere.iterdir()) == []
    assert _folder_state(own_scenario) == before
