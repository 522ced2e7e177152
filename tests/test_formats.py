"""The scenario and study formats (humpsim.formats): unknown fields refused at every level,
wrong types as one-line errors naming file, field and value, several hump files, a sumocfg's
own inputs kept and checked, studies validated whole before anything runs, generated docs."""

from __future__ import annotations

import copy
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from cli_helpers import run
from humpsim import formats
from humpsim.calibrate import site
from humpsim.calibrate.site import SITE_TABLES
from humpsim.study.study import StudyError, load_study
from humpsim.traffic import humps as hump_files
from humpsim.traffic import scenario as scenario_files
from humpsim.traffic.run import run_scenario

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
EASTBOUND = ["E0", "E1", "E2", "E3"]


def corridor_raw():
    return scenario_files.read_toml(SCENARIOS / "corridor.toml")


def study_raw():
    raw = scenario_files.read_toml(SCENARIOS / "study-small.toml")
    raw["base_scenario"] = str(SCENARIOS / "corridor.toml")
    raw.setdefault("demand", [{"name": "base"}, {"name": "peak", "scale": 1.6}])  # indexed below
    return raw


def _set(path, value):
    """A change to a raw dict: ``path`` of keys/indices, the last one set to ``value``."""

    def change(raw):
        table = raw
        for key in path[:-1]:
            table = table.setdefault(key, {}) if isinstance(key, str) else table[key]
        table[path[-1]] = value

    return change


# Typos inside tables were silently accepted before (capture, comfort, corridor,
# ride_classes, flows); wrong types gave TypeError tracebacks (by_vtype = 5).
SCENARIO_PROBLEMS = [
    (
        ("capture", "approch_m"),
        60,
        "capture.approch_m: unknown field (known: approach_m, radius_m)",
    ),
    (("comfort", "threshold"), ["brrc_0.5g"], "comfort.threshold: unknown field"),
    (("corridor", "edge"), ["E0"], "corridor.edge: unknown field"),
    (("ride_classes", "by_vtpye"), {"bus": "bus"}, "ride_classes.by_vtpye: unknown field"),
    (
        ("ride_classes", "by_vtype"),
        5,
        "ride_classes.by_vtype: input should be a valid dictionary, got 5",
    ),
    (("demand", "flow", 2, "vehicle_per_hour"), 60, "demand.flow[2].vehicle_per_hour: unknown"),
    (
        ("demand", "flow", 1, "mix"),
        {"car": 0.9, "bus": 0.2},
        "demand.flow[1].mix: shares must sum to 1, got 1.1",
    ),
    (
        ("demand", "flow", 0, "edges"),
        "E0",
        "demand.flow[0].edges: input should be a valid list, got 'E0'",
    ),
    (
        ("demand", "flow", 0, "vehicles_per_hour"),
        "360",
        "demand.flow[0].vehicles_per_hour: input should be a valid number",
    ),
    (("sumo", "nett"), "x.net.xml", "sumo.nett: unknown field"),
    (("humps", "fiel"), "x.add.xml", "humps.fiel: unknown field"),
    (("driver", "tolerance_median"), 0.5, "driver.tolerance_median: unknown field"),
    (
        ("driver", "tolerance_median_g"),
        -0.5,
        "driver: driver model: tolerance_median_g must be positive",
    ),
    (("vtypes", "minibus"), {"length": 7}, "vtypes.minibus: needs a vClass"),
    (
        ("vtypes", "minibus"),
        {"vClass": "bus", "length": [7]},
        "vtypes.minibus: length: must be a text, a finite number or a boolean, got [7]",
    ),
    (("seed",), True, "seed: input should be a valid integer, got True"),
    (("duration_s",), float("inf"), "duration_s: input should be a finite number, got inf"),
    (("step_length_s",), 0.0, "step_length_s: input should be greater than 0"),
    (("begin_s",), -1.0, "begin_s: input should be greater than or equal to 0"),
    (("capture", "radius_m"), 60, "capture: radius_m must exceed approach_m + 20 m (70)"),
    (("comfort", "thresholds"), ["brrc"], "comfort.thresholds[0]: unknown threshold 'brrc'"),
]


@pytest.mark.parametrize(
    "path, value, message",
    SCENARIO_PROBLEMS,
    ids=[".".join(map(str, p[0])) for p in SCENARIO_PROBLEMS],
)
def test_scenario_problems_are_one_line_naming_file_and_field(path, value, message):
    raw = corridor_raw()
    _set(path, value)(raw)
    with pytest.raises(scenario_files.ScenarioError) as caught:
        scenario_files.scenario_from_dict(raw, SCENARIOS / "corridor.toml")
    text = str(caught.value)
    assert text.startswith(f"{SCENARIOS / 'corridor.toml'}: {message}")
    assert "\n" not in text


STUDY_PROBLEMS = [
    (
        ("ranking", "treshold"),
        "brrc_0.5g",
        "ranking.treshold: unknown field (known: design_speed_kmh, limit_g, ride_class, threshold)",
    ),
    (("ranking", "ride_class"), "tank", "ranking.ride_class: unknown ride class 'tank'"),
    (("base_scenario",), 5, "base_scenario: must be a file path, got 5"),
    (("placement", "spacing_m"), [100], "placement.spacing_m: unknown field"),
    (("placement", "edges"), ["E0", "E9"], "placement.edges: edge 'E9' is not in the network"),
    (("design", 1, "plateau"), 2.0, "design[1].plateau: unknown field"),
    (("design", 0, "height_m"), "0.1", "design[0].height_m: input should be a valid number"),
    (("demand", 1, "scal"), 2.0, "demand[1].scal: unknown field"),
    (("demand", 1, "name"), "base", "demand: duplicate name 'base' (demand[1])"),
    (("seeds",), [1, -2], "seeds[1]: input should be greater than or equal to 0, got -2"),
    (("mix",), [{"name": "buses", "mixx": {"bus": 1.0}}], "mix[0].mixx: unknown field"),
    (("driver",), [{"name": "rude", "non_compliant": 0.2}], "driver[0].non_compliant: unknown"),
    (("seeds",), [1, 1], "seeds: a seed given twice, got [1, 1]"),
    (("seeds",), list(range(11)), "seeds: 11 seeds, more than replications.max_runs (10)"),
    (("replications", "half_widht"), 1.0, "replications.half_widht: unknown field"),
    (
        ("replications", "max_runs"),
        1,
        "replications.max_runs: input should be greater than or equal to 2, got 1",
    ),
    (("replications", "min_runs"), 20, "replications: max_runs (10) is below min_runs (20)"),
    (("replications", "confidence"), 1.0, "replications.confidence: input should be less than 1"),
    (
        ("replications", "measure"),
        "v85",
        "replications.measure: unknown measure 'v85' (known: crossings, mean_crossing_speed_kmh",
    ),
]


@pytest.mark.parametrize(
    "path, value, message", STUDY_PROBLEMS, ids=[".".join(map(str, p[0])) for p in STUDY_PROBLEMS]
)
def test_study_problems_are_one_line_naming_file_and_field(tmp_path, path, value, message):
    raw = study_raw()
    _set(path, value)(raw)
    study = tmp_path / "study.toml"
    study.write_text(_toml(raw))
    with pytest.raises(StudyError) as caught:
        load_study(study)
    assert str(caught.value).startswith(f"{study}: {message}")
    assert "\n" not in str(caught.value)


def _toml(raw):
    """TOML of a dict: one line per top-level key, tables written inline."""
    return "".join(f"{key} = {_value(value)}\n" for key, value in raw.items())


def _value(value):
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, dict):
        return "{ " + ", ".join(f'"{k}" = {_value(v)}' for k, v in value.items()) + " }"
    if isinstance(value, list):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    return json.dumps(value)


def test_bad_scenario_through_the_cli_exits_2_with_one_line(tmp_path, capsys):
    """Before, `by_vtype = 5` ended in a TypeError traceback."""
    text = (
        (SCENARIOS / "corridor.toml")
        .read_text()
        .replace(
            'file = "corridor.humps.add.xml"', f'file = "{SCENARIOS / "corridor.humps.add.xml"}"'
        )
    )
    text = text.replace('net = "../networks/corridor.net.xml"', f'net = "{CORRIDOR}"')
    scenario = tmp_path / "s.toml"
    scenario.write_text(text + "\n[ride_classes]\nby_vtype = 5\n")
    code, out, err = run(["run", str(scenario), "--out", str(tmp_path / "out")], capsys)
    assert code == 2
    assert err.strip() == (
        f"humpsim run: error: {scenario}: ride_classes.by_vtype: input "
        "should be a valid dictionary, got 5"
    )
    assert not (tmp_path / "out").exists()


# --- several hump files ----------------------------------------------------------------------


def _two_hump_files(tmp_path, clash=False):
    """Humps on the eastbound chain (ids h1, h2, ...) and on the westbound one (k1, ... or,
    with ``clash``, h1, ... again)."""
    east, west = tmp_path / "east.add.xml", tmp_path / "west.add.xml"
    hump_files.place_command(
        CORRIDOR, EASTBOUND, 300.0, "sinusoidal", 0.1, 3.7, {}, 150.0, False, east
    )
    hump_files.place_command(
        CORRIDOR,
        ["-E3", "-E2", "-E1", "-E0"],
        400.0,
        "parabolic",
        0.08,
        4.0,
        {},
        200.0,
        False,
        west,
    )
    if not clash:
        west.write_text(west.read_text().replace('id="h', 'id="k'))
    return east, west


def _scenario_with(tmp_path, humps_table, duration_s=120):
    path = tmp_path / "two.toml"
    path.write_text(f"""
seed = 5
duration_s = {duration_s}
[sumo]
net = "{CORRIDOR}"
[humps]
{humps_table}
[[demand.flow]]
id = "east"
edges = {EASTBOUND!r}
vehicles_per_hour = 800
[[demand.flow]]
id = "west"
edges = ["-E3", "-E2", "-E1", "-E0"]
vehicles_per_hour = 800
[corridor]
edges = {EASTBOUND!r}
""")
    return path


def test_several_hump_files_are_loaded_together(tmp_path):
    _two_hump_files(tmp_path)
    scenario = scenario_files.load_scenario(
        _scenario_with(tmp_path, 'files = ["east.add.xml", "west.add.xml"]')
    )
    result = run_scenario(scenario, tmp_path / "out", progress=False, plots=False)
    # east: 150, 450, 750 m along the eastbound chain; west: 200, 600 m along the westbound
    designs = result.crossings.groupby("hump_id").design.first()
    assert set(designs.index) == {"h1", "h2", "h3", "k1", "k2"}
    assert designs["h1"].startswith("sinusoidal") and designs["k1"].startswith("parabolic")
    assert (result.crossings.groupby("hump_id").vehicle_id.count() > 3).all()


def test_a_hump_id_in_two_files_names_both(tmp_path, capsys):
    east, west = _two_hump_files(tmp_path, clash=True)
    path = _scenario_with(tmp_path, 'files = ["east.add.xml", "west.add.xml"]')
    code, out, err = run(["run", str(path), "--out", str(tmp_path / "out")], capsys)
    assert code == 2
    first = err.strip().splitlines()[0]
    assert first == (
        f"humpsim run: error: {west}: hump 'h1': id 'h1' is used by more than one "
        f"hump (also in {east})"
    )
    assert not (tmp_path / "out").exists()


def test_humps_file_and_files_together_is_an_error(tmp_path):
    _two_hump_files(tmp_path)
    path = _scenario_with(tmp_path, 'file = "east.add.xml"\nfiles = ["west.add.xml"]')
    with pytest.raises(
        scenario_files.ScenarioError,
        match=r"two.toml: humps: give humps.file or humps.files, not both",
    ):
        scenario_files.load_scenario(path)


# --- a user's own sumocfg --------------------------------------------------------------------


def _own_sumocfg(tmp_path, route_file="own.rou.xml"):
    """A sumocfg in its own folder naming a route file of 20 vehicles (ids own0..own19,
    eastbound) by a path relative to it, and a scenario adding a westbound flow."""
    folder = tmp_path / "cfg"
    folder.mkdir()
    vehicles = "".join(
        f'    <vehicle id="own{i}" depart="{3 * i}" departSpeed="max">'
        f'<route edges="E0 E1 E2 E3"/></vehicle>\n'
        for i in range(20)
    )
    (folder / "own.rou.xml").write_text(f"<routes>\n{vehicles}</routes>\n")
    (folder / "own.sumocfg").write_text(f"""<configuration>
    <input>
        <net-file value="{CORRIDOR}"/>
        <route-files value="{route_file}"/>
    </input>
</configuration>
""")
    hump_files.place_command(
        CORRIDOR, EASTBOUND, 300.0, "sinusoidal", 0.1, 3.7, {}, 150.0, True, tmp_path / "h.add.xml"
    )
    path = tmp_path / "own.toml"
    path.write_text("""
duration_s = 120
[sumo]
sumocfg = "cfg/own.sumocfg"
[humps]
file = "h.add.xml"
[[demand.flow]]
id = "west"
edges = ["-E3", "-E2", "-E1", "-E0"]
vehicles_per_hour = 600
[corridor]
edges = ["E0", "E1", "E2", "E3"]
""")
    return path


def test_sumocfg_routes_are_kept_beside_generated_demand(tmp_path):
    """Fails before: the generated demand's -r replaced the sumocfg's route-files, so the
    sumocfg's own vehicles never drove."""
    result = run_scenario(_own_sumocfg(tmp_path), tmp_path / "out", progress=False, plots=False)
    vehicles = pd.Series(result.crossings.vehicle_id.unique())
    assert vehicles.str.startswith("own").sum() >= 15  # 20 depart by 57 s; 1 km at <= 50 km/h
    assert vehicles.str.startswith("west").sum() >= 5  # Poisson, 10 per minute


def test_missing_file_in_a_sumocfg_names_the_sumocfg_and_field(tmp_path, capsys):
    path = _own_sumocfg(tmp_path, route_file="own.rou.xml,gone.rou.xml")
    code, out, err = run(["run", str(path), "--out", str(tmp_path / "out")], capsys)
    assert code == 2
    assert err.strip() == (
        f"humpsim run: error: {path}: sumo.sumocfg: "
        f"{tmp_path / 'cfg' / 'own.sumocfg'}: "
        "route-files: no such file: gone.rou.xml"
    )


# --- studies are validated whole ---------------------------------------------------------------


def _study_with_driver_levels(tmp_path, second_level):
    path = tmp_path / "levels.toml"
    path.write_text(f"""
base_scenario = "{SCENARIOS / "corridor.toml"}"
seeds = [1]
duration_s = 60
[placement]
spacings_m = [200]
[[design]]
profile = "sinusoidal"
height_m = 0.1
length_m = 3.7
[[driver]]
name = "default"
[[driver]]
{second_level}
""")
    return path


def test_a_bad_level_stops_the_study_before_any_run(tmp_path):
    """Fails before: the study started, every run of the bad level failed, exit 1."""
    study = _study_with_driver_levels(tmp_path, 'name = "reckless"\nnon_compliant_share = 1.5')
    out = tmp_path / "out"
    completed = subprocess.run(
        [sys.executable, "-m", "humpsim.cli", "study", str(study), "--out", str(out), "--quiet"],
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 2
    assert completed.stderr.strip() == (
        f"humpsim study: error: {study}: demand 'base', mix 'base', driver 'reckless': "
        f"{SCENARIOS / 'corridor.toml'}: driver: driver model: non_compliant_share must be "
        "in [0, 1], got 1.5"
    )
    assert not out.exists()


def test_a_mix_level_naming_an_unknown_vtype_is_refused(tmp_path):
    raw = study_raw()
    raw["mix"] = [{"name": "bikes", "mix": {"car": 0.5, "bike": 0.5}}]
    study = tmp_path / "study.toml"
    study.write_text(_toml(raw))
    with pytest.raises(
        StudyError,
        match=r"mix 'bikes'.*demand.flow\[0\].mix.bike: unknown "
        r"vType",
    ):
        load_study(study)


# --- the schema and its documentation ------------------------------------------------------------


def test_every_shipped_file_validates_unchanged():
    for path in SCENARIOS.glob("*.toml"):
        raw = scenario_files.read_toml(path)
        model = formats.StudyFile if "base_scenario" in raw else formats.ScenarioFile
        formats.validate(model, copy.deepcopy(raw), path)


def test_every_field_is_described():
    for _, model in formats.SCENARIO_TABLES + formats.STUDY_TABLES + SITE_TABLES:
        for name, info in model.model_fields.items():
            assert info.description, f"{model.__name__}.{name} has no description"


@pytest.mark.parametrize(
    "doc, tables, begin",
    [
        ("scenario-format.md", formats.SCENARIO_TABLES, formats.DOC_BEGIN),
        ("study-format.md", formats.STUDY_TABLES, formats.DOC_BEGIN),
        ("calibration.md", SITE_TABLES, site.DOC_BEGIN),
    ],
)
def test_docs_field_tables_are_up_to_date(doc, tables, begin):
    """Regenerate with ``python -c 'from humpsim import formats; formats.write_docs("docs")'``
    and, for docs/calibration.md, ``humpsim.calibrate.site.write_docs("docs")``."""
    text = (ROOT / "docs" / doc).read_text()
    block = text.split(begin, 1)[1].split("<!-- END generated -->", 1)[0]
    assert block.strip() == formats.field_tables(tables).strip()
