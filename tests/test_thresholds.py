"""User-defined comfort thresholds: from a scenario file to the per-hump, per-class and
per-design outputs, the study's per-run values and the terminal summary, with values checked
by hand on the crossings; bad thresholds as one-line errors; the reference hump's typical
share against a sampled population of drivers."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from cli_helpers import run
from humpsim import comfort, drivers, ride
from humpsim.profiles import make_profile
from humpsim.study.measures import run_metrics
from humpsim.study.study import StudyError, load_study
from humpsim.traffic import scenario as scenario_files
from humpsim.vehicles import get_vehicle
from test_formats import SCENARIOS, corridor_raw, study_raw
from test_run import write_scenario

THRESHOLDS_TOML = """
[comfort]
thresholds = [
  "brrc_0.5g",
  { name = "brrc_copy", metric = "peak_accel", value = 0.5, unit = "g" },
  { name = "brrc_in_ms2", metric = "peak_accel", value = 4.903325, unit = "m/s^2" },
  { name = "zero", metric = "peak_accel", value = 0, unit = "g" },
  { name = "huge", metric = "vdv", value = 1e6, unit = "m/s^1.75" },
  { name = "local_0.3g", metric = "peak_accel", value = 0.3, unit = "g" },
  { name = "seat_0.3g", metric = "peak_accel", value = 0.3, unit = "g", on = "driver_seat" },
  { name = "vdv_1", metric = "vdv", value = 1.0, unit = "m/s^1.75" },
  { name = "weighted_0.1g", metric = "peak_weighted_accel", value = 0.980665, unit = "m/s^2" },
]
"""
NAMES = [
    "brrc_0.5g",
    "brrc_copy",
    "brrc_in_ms2",
    "zero",
    "huge",
    "local_0.3g",
    "seat_0.3g",
    "vdv_1",
    "weighted_0.1g",
]


@pytest.fixture(scope="module")
def threshold_run(tmp_path_factory):
    """One corridor run of cars, buses and trucks with the thresholds above, by the CLI."""
    tmp = tmp_path_factory.mktemp("thresholds")
    scenario = write_scenario(
        tmp,
        duration_s=300,
        mix={"car": 0.7, "bus": 0.15, "truck": 0.15},
        extra=THRESHOLDS_TOML,
        name="thresholds",
    )
    return scenario, tmp / "out"


@pytest.fixture(scope="module")
def run_output(threshold_run):
    """(stdout, exit code, result directory) of ``humpsim run`` on the scenario."""
    import contextlib
    import io

    from humpsim import cli

    scenario, out = threshold_run
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        code = cli.main(["run", str(scenario), "--out", str(out), "--quiet"])
    return printed.getvalue(), code, out


def test_user_thresholds_reach_every_summary_with_hand_checked_values(run_output):
    _, code, out = run_output
    assert code == 0
    crossings = pd.read_parquet(out / "crossings.parquet")
    assert {"passenger", "bus", "heavy-truck"} <= set(crossings.ride_class)
    by_hump = pd.read_csv(out / "summary_by_hump.csv").set_index("hump_id")
    by_class = pd.read_csv(out / "summary_by_class.csv").set_index("ride_class")
    by_design = pd.read_csv(out / "summary_by_design.csv")
    for table in (by_hump, by_class, by_design):
        assert [c for c in table.columns if c.startswith("exceedance_rate_")] == [
            f"exceedance_rate_{n}" for n in NAMES
        ]
    # 0 g: every crossing moves its occupants; 1e6 m/s^1.75: none comes near.
    assert (by_hump["exceedance_rate_zero"] == 1.0).all()
    assert (by_hump["exceedance_rate_huge"] == 0.0).all()
    # The built-in threshold and the same limit written again (in g, and in m/s^2) agree.
    assert crossings["exceeds_brrc_copy"].equals(crossings["exceeds_brrc_0.5g"])
    assert crossings["exceeds_brrc_in_ms2"].equals(crossings["exceeds_brrc_0.5g"])
    for name in ("brrc_copy", "brrc_in_ms2"):
        assert by_hump[f"exceedance_rate_{name}"].equals(by_hump["exceedance_rate_brrc_0.5g"])
    # By hand from the crossings' metric columns.
    by = crossings.groupby("hump_id")
    expected = {
        "local_0.3g": by.rated_peak_accel_g.apply(lambda g: (g > 0.3).mean()),
        "vdv_1": by.rated_vdv_ms175.apply(lambda v: (v > 1.0).mean()),
        # 0.980665 m/s^2 is 0.1 g: the ride gives the weighted peak in g only.
        "weighted_0.1g": by.rated_peak_weighted_accel_g.apply(lambda g: (g > 0.1).mean()),
    }
    for name, rates in expected.items():
        assert by_hump[f"exceedance_rate_{name}"].to_numpy() == pytest.approx(
            rates.reindex(by_hump.index).to_numpy(), abs=1e-6
        ), name  # CSV keeps 6 significant digits
    # At the driver's seat: buses have none and are not counted; cars and trucks are.
    seat = crossings["exceeds_seat_0.3g"]
    buses = crossings.ride_class == "bus"
    assert seat[buses].isna().all() and seat[~buses].notna().all()
    assert np.isnan(by_class.loc["bus", "exceedance_rate_seat_0.3g"])
    has_seat = crossings[~buses]
    assert by_class.loc["passenger", "exceedance_rate_seat_0.3g"] == pytest.approx(
        (has_seat[has_seat.ride_class == "passenger"].driver_seat_peak_accel_g > 0.3).mean(),
        abs=1e-6,
    )
    assert by_design["exceedance_rate_seat_0.3g"].iloc[0] == pytest.approx(
        (has_seat.driver_seat_peak_accel_g > 0.3).mean(), abs=1e-6
    )
    # run.json says what each threshold is measured on.
    recorded = json.loads((out / "run.json").read_text())["resolved"]["thresholds"]
    assert list(recorded) == NAMES
    assert recorded["seat_0.3g"]["column"] == "driver_seat_peak_accel_g"
    assert "driver_seat" in recorded["seat_0.3g"]["measured_on"]
    assert recorded["brrc_in_ms2"]["column"] == "rated_peak_accel_ms2"
    assert "rated occupants" in recorded["brrc_0.5g"]["measured_on"]


def test_a_study_reads_user_thresholds_from_a_run(run_output):
    """A study's per-run values (what its aggregation and ranking use) carry every threshold
    of the run and the ranking threshold's rate at the design speed."""
    _, _, out = run_output
    # run_metrics reads <run>/result: the run directory's parent layout of a study
    run_dir = out.parent / "as-study-run"
    (run_dir).mkdir(exist_ok=True)
    if not (run_dir / "result").exists():
        (run_dir / "result").symlink_to(out, target_is_directory=True)
    metrics = run_metrics(run_dir, {"threshold": "local_0.3g", "design_speed_kmh": 30.0})
    fleet = metrics[metrics.ride_class == "all"].set_index("metric").value
    crossings = pd.read_parquet(out / "crossings.parquet")
    assert fleet["exceedance_rate_local_0.3g"] == pytest.approx(
        (crossings.rated_peak_accel_g > 0.3).mean()
    )
    assert fleet["exceedance_rate_zero"] == 1.0
    slow = crossings[crossings.crossing_speed_mean_kmh <= 30.0]
    assert fleet["exceedance_rate_at_design_speed"] == pytest.approx(
        (slow.rated_peak_accel_g > 0.3).mean()
    )


def test_terminal_summary_names_each_threshold_and_what_is_typical(run_output):
    printed, _, _ = run_output
    for name in NAMES:
        assert f"exceedance_rate_{name}" in printed  # the per-class table's columns
    lines = printed.splitlines()
    brrc = next(line for line in lines if line.strip().startswith("brrc_0.5g:"))
    assert "above 0.5 g at the rated occupants" in brrc
    assert "BRRC reference hump" in brrc and "typical: 10 % of free-flowing cars" in brrc
    seat = next(line for line in lines if line.strip().startswith("seat_0.3g:"))
    assert "driver_seat output" in seat
    truck = next(line for line in lines if line.strip().startswith("heavy-truck:"))
    assert "assumed cab" in truck and "near 100 %" in truck


BAD_THRESHOLDS = [
    (
        {"name": "t", "metric": "vdw", "value": 1.0, "unit": "m/s^1.75"},
        "comfort.thresholds[0].metric: unknown metric 'vdw' (known: peak_accel,",
    ),
    (
        {"name": "t", "metric": "peak_accel", "value": -0.3, "unit": "g"},
        "comfort.thresholds[0].value: input should be greater than or equal to 0, got -0.3",
    ),
    (
        {"name": "t", "metric": "vdv", "value": 1.0, "unit": "g"},
        "comfort.thresholds[0]: unit 'g' is not a unit of vdv (give m/s^1.75)",
    ),
    (
        {"name": "t", "metric": "peak_accel", "value": 0.3, "unit": "G"},
        "comfort.thresholds[0].unit: unknown unit 'G' (known: g, m/s^2, m/s^3, m/s^1.75)",
    ),
    (
        {"name": "t", "metric": "peak_accel", "value": 0.3, "unit": "g", "on": "roof"},
        "comfort.thresholds[0].on: unknown occupant output 'roof' (known: rated, body,",
    ),
    (
        {"name": "t", "metric": "peak_accel", "unit": "g"},
        "comfort.thresholds[0]: threshold 't': value: missing",
    ),
    (
        {"name": "brrc_0.5g", "value": 0.3},
        "comfort.thresholds[0]: 'brrc_0.5g' is a built-in threshold: give yours another name",
    ),
    (
        {"name": "a b", "metric": "peak_accel", "value": 0.3, "unit": "g"},
        "comfort.thresholds[0].name: string should match pattern",
    ),
    ("brrc_0.3g", "comfort.thresholds[0]: unknown threshold 'brrc_0.3g' (built in: brrc_0.5g;"),
]


@pytest.mark.parametrize("threshold, message", BAD_THRESHOLDS, ids=[m for _, m in BAD_THRESHOLDS])
def test_bad_thresholds_are_one_line(threshold, message):
    raw = corridor_raw()
    raw["comfort"] = {"thresholds": [threshold]}
    with pytest.raises(scenario_files.ScenarioError) as caught:
        scenario_files.scenario_from_dict(raw, SCENARIOS / "corridor.toml")
    text = str(caught.value)
    assert text.startswith(f"{SCENARIOS / 'corridor.toml'}: {message}")
    assert "\n" not in text


def test_duplicate_threshold_names_are_refused():
    raw = corridor_raw()
    raw["comfort"] = {"thresholds": ["brrc_0.5g", {"name": "brrc_0.5g"}]}
    with pytest.raises(scenario_files.ScenarioError, match=r"duplicate threshold name"):
        scenario_files.scenario_from_dict(raw, SCENARIOS / "corridor.toml")


def test_bad_threshold_from_the_command_line_exits_2_and_writes_nothing(tmp_path, capsys):
    scenario = write_scenario(
        tmp_path,
        extra='[comfort]\nthresholds = [{ name = "t", metric = "vdv", value = 1, unit = "g" }]',
    )
    code, out, err = run(["run", str(scenario), "--out", str(tmp_path / "out")], capsys)
    assert code == 2
    assert err.strip().count("\n") == 0 and "Traceback" not in err
    assert "comfort.thresholds[0]: unit 'g' is not a unit of vdv" in err
    assert not (tmp_path / "out").exists()


def test_existing_scenarios_keep_the_built_in_threshold():
    raw = corridor_raw()
    raw.pop("comfort", None)
    scenario = scenario_files.scenario_from_dict(raw, SCENARIOS / "corridor.toml")
    assert scenario.thresholds == (comfort.THRESHOLDS["brrc_0.5g"],)


def test_the_ranking_threshold_is_one_of_the_base_scenarios(tmp_path):
    base = corridor_raw()
    base["comfort"] = {
        "thresholds": [{"name": "local_0.3g", "metric": "peak_accel", "value": 0.3, "unit": "g"}]
    }
    base["sumo"]["net"] = str(SCENARIOS / base["sumo"]["net"])
    base["humps"]["file"] = str(SCENARIOS / base["humps"]["file"])
    base_path = tmp_path / "base.toml"
    base_path.write_text(_toml(base))
    raw = study_raw()
    raw["base_scenario"] = str(base_path)
    raw.get("ranking", {}).pop("threshold", None)
    study_path = tmp_path / "study.toml"
    study_path.write_text(_toml(raw))
    study = load_study(study_path)
    assert study.ranking["threshold"] == "local_0.3g"  # the base scenario's first
    assert [t.name for t in study.thresholds] == ["local_0.3g"]
    raw["ranking"] = {"threshold": "brrc_0.5g"}
    study_path.write_text(_toml(raw))
    with pytest.raises(StudyError) as caught:
        load_study(study_path)
    assert str(caught.value) == (
        f"{study_path}: ranking.threshold: 'brrc_0.5g' is not one of the base scenario's "
        "[comfort] thresholds (local_0.3g)"
    )


def _toml(raw: dict) -> str:
    """A TOML text of ``raw`` (nested tables, lists of tables, inline values), enough here."""

    def value(v):
        if isinstance(v, bool):
            return str(v).lower()
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, dict):
            return "{ " + ", ".join(f"{json.dumps(k)} = {value(x)}" for k, x in v.items()) + " }"
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)

    lines = [f"{json.dumps(k)} = {value(v)}" for k, v in raw.items()]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize(
    "threshold_g, ride_class", [(0.5, "passenger"), (0.3, "passenger"), (0.5, "bus")]
)
def test_typical_share_matches_a_sampled_population(threshold_g, ride_class):
    """The reference hump's share of free-flowing drivers above a threshold, integrated over
    the model's speed distribution, against 40 000 drivers drawn from the same model, each
    crossing at its own speed (the lower of its tolerated and desired speeds) at constant
    speed. Tolerance 0.01: the sample's standard error is at most 0.0025, the 0.25 km/h
    integration grid adds less than 0.002."""
    model = drivers.default_model()
    profile = make_profile(**comfort.BRRC_REFERENCE_HUMP)
    threshold = comfort.Threshold("t", "peak_accel", threshold_g, "g")
    vehicle = get_vehicle(ride_class)
    share = drivers.threshold_exceedance_share(profile, threshold, ride_class)
    rng = np.random.default_rng(1)
    n = 40_000
    population = model.draw(rng, n, ride_class)
    desired_kmh = 50.0 * (1 + 0.1 * rng.standard_normal(n))
    speed_kmh = np.minimum(model.crossing_speed_kmh(profile, vehicle, population), desired_kmh)
    speed_kmh = np.clip(speed_kmh, 1.0, None)
    peaks = ride.constant_speed(profile, vehicle, speed_kmh / 3.6)["rated_peak_accel_g"]
    assert share == pytest.approx(np.mean(peaks > threshold_g), abs=0.01)
    # 0 g and a huge limit bound it.
    for limit_g, expected in ((0.0, 1.0), (99.0, 0.0)):
        bound = comfort.Threshold("b", "peak_accel", limit_g, "g")
        assert drivers.threshold_exceedance_share(profile, bound, ride_class) == expected


def test_the_documented_reference_numbers_are_the_models():
    """README, docs/study-format.md and `humpsim design --help` quote these two numbers."""
    from humpsim.study.report import ranking_limit_g

    limit = ranking_limit_g({"design_speed_kmh": 30.0, "ride_class": "passenger"})
    assert f"{limit:.3f}" == "0.438"
    profile = make_profile(**comfort.BRRC_REFERENCE_HUMP)
    share = drivers.threshold_exceedance_share(profile, comfort.THRESHOLDS["brrc_0.5g"])
    assert f"{100 * share:.0f}" == "10"


def test_a_study_aggregates_ranks_and_reports_user_thresholds(tmp_path):
    """A 1-run study on a base scenario with its own thresholds: the study's summary carries
    each threshold's rate (the run's own), the ranking table the ranking threshold's rate at
    the design speed, and the report says what each threshold is measured on and what is
    typical."""
    from humpsim.study.study import run_study

    text = (SCENARIOS / "corridor.toml").read_text()
    text = text.replace('"../networks/', f'"{SCENARIOS.parent / "networks"}/')
    text = text.replace('"corridor.humps.add.xml"', f'"{SCENARIOS / "corridor.humps.add.xml"}"')
    text = text.replace(
        'thresholds = ["brrc_0.5g"]',
        'thresholds = ["brrc_0.5g", '
        '{ name = "local_0.3g", metric = "peak_accel", value = 0.3, unit = "g" }]',
    )
    (tmp_path / "base.toml").write_text(text)
    study = tmp_path / "study.toml"
    study.write_text(f"""
name = "user-thresholds"
base_scenario = "{tmp_path / "base.toml"}"
seeds = [1]
duration_s = 150
[placement]
spacings_m = [120]
offset_m = 60
[[design]]
name = "sin"
profile = "sinusoidal"
height_m = 0.08
length_m = 4.0
[ranking]
threshold = "local_0.3g"
""")
    outcome = run_study(study, tmp_path / "out", workers=1, progress=False)
    assert len(outcome.done) == 1 and not outcome.failed
    out = outcome.out_dir
    (run_dir,) = [p.parent for p in (out / "runs").glob("*/spec.json")]
    by_class = pd.read_csv(run_dir / "result" / "summary_by_class.csv").set_index("ride_class")
    summary = pd.read_parquet(out / "report" / "summary.parquet")
    cars = summary[(summary.ride_class == "passenger")].set_index("metric")["mean"]
    for name in ("brrc_0.5g", "local_0.3g"):
        assert cars[f"exceedance_rate_{name}"] == pytest.approx(
            by_class.loc["passenger", f"exceedance_rate_{name}"], abs=1e-6
        )
    crossings = pd.read_parquet(run_dir / "result" / "crossings.parquet")
    slow_cars = crossings[
        (crossings.ride_class == "passenger") & (crossings.crossing_speed_mean_kmh <= 30.0)
    ]
    ranking = pd.read_csv(out / "report" / "ranking.csv")
    assert ranking["passenger:exceedance_rate_at_design_speed"].iloc[0] == pytest.approx(
        (slow_cars.rated_peak_accel_g > 0.3).mean(), abs=1e-6
    )  # CSV keeps 6 significant digits
    recorded = json.loads((out / "study.json").read_text())["thresholds"]
    assert list(recorded) == ["brrc_0.5g", "local_0.3g"]
    page = (out / "report" / "report.html").read_text()
    assert "local_0.3g: peak absolute vertical acceleration (unweighted) above 0.3 g" in page
    assert "BRRC reference hump" in page
    if "heavy-truck" in set(crossings.ride_class):  # the corridor's trucks
        assert "heavy-truck: its occupants sit in an assumed cab" in page
