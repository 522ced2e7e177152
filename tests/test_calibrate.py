"""`humpsim calibrate`: parameter recovery on surveys simulated by `humpsim run` with known
drivers, the driver-model file in runs and designs, the sample-size formula, bad input."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cli_helpers import run as run_cli
from humpsim.calibrate.surveys import ite_sample_size, summary_standard_error_kmh

ROOT = Path(__file__).resolve().parents[1]
KNOWN = {"tolerance_median_g": 0.36, "accel_median_ms2": 0.6}
"""The drivers of the simulated surveys (the field model otherwise: tolerance_sigma 0.2)."""
CENTRES_M = {
    "h1": 61.85,
    "h2": 181.85,
    "h3": 301.85,
    "h4": 421.85,
    "h5": 541.85,
    "h6": 661.85,
    "h7": 789.05,
    "h8": 901.85,
}
"""Centres of the corridor's humps along E0-E3 [m] (scenarios/corridor.humps.add.xml: each
POI's position on its edge plus the edge's start on the chain plus half the 3.7 m length)."""


def _humps_toml():
    return "\n".join(
        f'[[site.hump]]\nname = "{h}"\nposition_m = {c}\nprofile = "sinusoidal"\n'
        "height_m = 0.1\nlength_m = 3.7\n"
        for h, c in CENTRES_M.items()
    )


def _site(tmp_path, surveys, fit="bootstrap = 30", name="site.toml"):
    """A site file of the corridor street with ``surveys`` (TOML of [[site.survey]] tables)."""
    text = (
        f'[fit]\n{fit}\n\n[[site]]\nname = "corridor"\nspeed_limit_kmh = 50\n'
        f"length_m = 956.8\n\n{_humps_toml()}\n{textwrap.dedent(surveys)}"
    )
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def simulated(tmp_path_factory):
    """A run of the corridor with known drivers at a low flow (70 cars/h one way, 90 min):
    its crossings.csv (at each hump) and spot_speeds_midway.csv (midway, both runs) are the
    surveys."""
    root = tmp_path_factory.mktemp("simulated")
    scenario = root / "known.toml"
    scenario.write_text(
        textwrap.dedent(
            f"""
            name = "known-drivers"
            seed = 5
            duration_s = 5400
            step_length_s = 0.2
            [sumo]
            net = "{ROOT / "networks/corridor.net.xml"}"
            [humps]
            file = "{ROOT / "scenarios/corridor.humps.add.xml"}"
            [[demand.flow]]
            id = "east"
            edges = ["E0", "E1", "E2", "E3"]
            vehicles_per_hour = 70
            [corridor]
            edges = ["E0", "E1", "E2", "E3"]
            [driver]
            model = "field"
            tolerance_median_g = {KNOWN["tolerance_median_g"]}
            accel_median_ms2 = {KNOWN["accel_median_ms2"]}
            [outputs]
            emissions = false
            noise = false
            """
        )
    )
    code = __import__("humpsim.cli", fromlist=["main"]).main(
        ["run", str(scenario), "--out", str(root / "out"), "--quiet", "--no-plots"]
    )
    assert code == 0
    return root / "out"


PER_VEHICLE_SURVEYS = """
    [[site.survey]]
    name = "before"
    period = "before"
    midway = ["h3", "h4"]
    file = "{out}/spot_speeds_midway.csv"
    where = {{ run = "baseline", after_hump = "h3" }}
    columns = {{ time = "time_s" }}

    [[site.survey]]
    name = "at-h4"
    period = "after"
    at_hump = "h4"
    file = "{out}/crossings.csv"
    where = {{ hump_id = "h4" }}
    columns = {{ speed_kmh = "crossing_speed_mean_kmh", time = "entry_time_s" }}

    [[site.survey]]
    name = "midway-h5-h6"
    period = "after"
    midway = ["h5", "h6"]
    file = "{out}/spot_speeds_midway.csv"
    where = {{ run = "humps", after_hump = "h5" }}
    columns = {{ time = "time_s" }}
"""


def _calibrate(site, tmp_path, capsys, out="cal"):
    code, stdout, err = run_cli(
        ["calibrate", str(site), "--out", str(tmp_path / out), "--json"], capsys
    )
    assert code == 0, err
    return json.loads(stdout)


def _inside(result, name, value):
    p = result["parameters"][name]
    return p["low"] <= value <= p["high"], p


@pytest.mark.slow
def test_known_drivers_recovered_from_per_vehicle_surveys(simulated, tmp_path, capsys):
    """Before, at a hump and midway, as per-vehicle records: the tolerance, its spread and
    the re-acceleration the run was given lie inside their 95 % intervals, and the free
    speeds are SUMO's default speedFactor N(1, 0.1) to within the drivers' dawdling (SUMO's
    Krauss sigma slows free driving by a few per cent)."""
    site = _site(tmp_path, PER_VEHICLE_SURVEYS.format(out=simulated))
    result = _calibrate(site, tmp_path, capsys)
    assert set(result["parameters"]) == {
        "tolerance_median_g",
        "tolerance_sigma",
        "accel_median_ms2",
    }
    for name, value in (KNOWN | {"tolerance_sigma": 0.2}).items():
        inside, p = _inside(result, name, value)
        assert inside, (name, value, p)
    free = result["free_speed"]["corridor"]
    assert free["speed_factor_mean"]["value"] == pytest.approx(1.0, abs=0.04)
    assert free["speed_factor_sd"]["value"] == pytest.approx(0.1, abs=0.025)
    assert (tmp_path / "cal" / "driver.toml").is_file()
    assert (tmp_path / "cal" / "report.md").read_text().count("|") > 20


def _binned(frame, column, path):
    """5 km/h bins of ``frame[column]`` written as a binned survey file."""
    low = (frame[column] // 5 * 5).astype(int)
    bins = low.value_counts().sort_index()
    pd.DataFrame(
        {"speed_low_kmh": bins.index, "speed_high_kmh": bins.index + 5, "count": bins.values}
    ).to_csv(path, index=False)


@pytest.mark.slow
def test_known_drivers_recovered_from_binned_counts(simulated, tmp_path, capsys):
    """The same hump's crossings and the speeds midway between h5 and h6 as 5 km/h bins of
    the free-flowing vehicles (the counter's headway filter stated): the known median
    tolerance and re-acceleration lie inside their intervals."""
    crossings = pd.read_csv(simulated / "crossings.csv")
    at_h4 = crossings[(crossings.hump_id == "h4") & ~(crossings.headway_s <= 4)]
    _binned(at_h4, "crossing_speed_mean_kmh", tmp_path / "bins.csv")
    spot = pd.read_csv(simulated / "spot_speeds_midway.csv")
    midway = spot[(spot.run == "humps") & (spot.after_hump == "h5")].sort_values("time_s")
    _binned(midway[~(midway.time_s.diff() <= 4)], "speed_kmh", tmp_path / "midway.csv")
    flow = 3600 * (len(crossings[crossings.hump_id == "h4"]) - 1) / np.ptp(at_h4.entry_time_s)
    site = _site(
        tmp_path,
        f"""
        [[site.survey]]
        period = "after"
        at_hump = "h4"
        file = "bins.csv"
        vehicles_per_hour = {flow:.0f}
        min_headway_s = 4

        [[site.survey]]
        period = "after"
        midway = ["h5", "h6"]
        file = "midway.csv"
        vehicles_per_hour = {flow:.0f}
        min_headway_s = 4
        """,
    )
    result = _calibrate(site, tmp_path, capsys)
    for name, value in KNOWN.items():
        inside, p = _inside(result, name, value)
        assert inside, (name, p)
    assert "no before survey" in " ".join(result["warnings"])


@pytest.mark.slow
def test_intervals_shrink_with_the_sample(simulated, tmp_path, capsys):
    """The median tolerance's interval from a quarter of the vehicles at a hump is wider than
    from all of them (about twice: the width goes as 1/sqrt(n))."""
    crossings = pd.read_csv(simulated / "crossings.csv")
    at_h4 = crossings[crossings.hump_id == "h4"]
    at_h4.iloc[: len(at_h4) // 4].to_csv(tmp_path / "quarter.csv", index=False)
    widths = []
    for name, file in (("quarter", "quarter.csv"), ("all", f"{simulated}/crossings.csv")):
        site = _site(
            tmp_path,
            f"""
            [[site.survey]]
            period = "after"
            at_hump = "h4"
            file = "{file}"
            where = {{ hump_id = "h4" }}
            columns = {{ speed_kmh = "crossing_speed_mean_kmh", time = "entry_time_s" }}
            """,
            fit='bootstrap = 30\nfree = ["tolerance_median_g"]',
            name=f"{name}.toml",
        )
        p = _calibrate(site, tmp_path, capsys, out=name)["parameters"]["tolerance_median_g"]
        widths.append(p["high"] - p["low"])
    assert widths[0] > 1.4 * widths[1]


def test_a_midway_survey_alone_fixes_the_acceleration_with_a_warning(tmp_path, capsys):
    """One midblock after survey cannot separate the tolerance from the re-acceleration: the
    acceleration is fixed at the model's value, and the warning says why."""
    site = _site(
        tmp_path,
        """
        [[site.survey]]
        period = "after"
        midway = ["h3", "h4"]
        v85_kmh = 38.0
        mean_kmh = 33.0
        n = 120
        """,
        fit="bootstrap = 5",
    )
    result = _calibrate(site, tmp_path, capsys)
    assert "accel_median_ms2" not in result["parameters"]
    assert "tolerance_median_g" in result["parameters"]
    warning = next(w for w in result["warnings"] if w.startswith("accel_median_ms2"))
    assert "cannot separate the tolerance from the re-acceleration" in warning
    survey = result["surveys"][0]
    assert survey["predicted"]["v85_kmh"] == pytest.approx(38.0, abs=1.0)


def test_the_driver_file_reaches_run_and_design(tmp_path, capsys):
    """driver.toml's parameters are the model of `run --driver`, of `[driver] file`, of
    `design --driver` (a more tolerant driver crosses faster: a higher V85) and of
    `place --driver` (so its V85 target needs closer humps)."""
    driver = tmp_path / "driver.toml"
    driver.write_text('[driver]\nmodel = "field"\ntolerance_median_g = 0.6\n')
    from humpsim import formats
    from humpsim.traffic.scenario import load_scenario

    assert formats.load_driver_file(driver).tolerance_median_g == 0.6
    scenario = tmp_path / "s.toml"
    scenario.write_text(
        (ROOT / "scenarios/corridor.toml")
        .read_text()
        .replace("../networks/", f"{ROOT}/networks/")
        .replace('file = "corridor.humps', f'file = "{ROOT}/scenarios/corridor.humps')
        + f'\n[driver]\nfile = "{driver}"\naccel_median_ms2 = 0.7\n'
    )
    model = load_scenario(scenario).driver
    assert (model.tolerance_median_g, model.accel_median_ms2) == (0.6, 0.7)

    def v85(extra):
        code, out, err = run_cli(
            [
                "design",
                "--target-speed-kmh",
                "25",
                "--limit-g",
                "0.5",
                "--length-m",
                "3.7",
                "--family",
                "parabolic",
                "--vehicle",
                "passenger",
                "--json",
                *extra,
            ],
            capsys,
        )
        assert code == 0, err
        return json.loads(out)["designs"][0]["v85_cars_kmh"]

    assert v85(["--driver", str(driver)]) > v85([]) + 3

    def spacing(extra):
        code, out, err = run_cli(
            ["place", "--net", str(ROOT / "networks/corridor.net.xml"), "--edges", "E0", "E1",
             "--profile", "sinusoidal", "--height-m", "0.1", "--length-m", "3.7",
             "--target-v85-kmh", "40", "-o", str(tmp_path / "h.add.xml"), "--json", *extra],
            capsys,
        )  # fmt: skip
        assert code == 0, err
        return json.loads(out)["streets"][0]["spacing_m"]

    # drivers who tolerate more cross faster: humps must be closer for the same V85
    moderate = tmp_path / "moderate.toml"
    moderate.write_text('[driver]\nmodel = "field"\ntolerance_median_g = 0.36\n')
    assert spacing(["--driver", str(moderate)]) < spacing([]) - 10


def test_ite_sample_size_formula():
    """ITE's worked example: S = 5.3 mph, E = 3 mph, 85th percentile at 95 % needs 18."""
    assert ite_sample_size(5.3, 85.0, 3.0) == 18
    # its standard error solved back: E / 1.96 at N = 18
    assert summary_standard_error_kmh(5.3, 18, 85.0) * 1.96 == pytest.approx(3.0, rel=0.03)


BAD = [
    ("wrong_columns", "time,velocity\n1,30\n", "columns: no speed_kmh column"),
    ("text_speed", "speed_kmh\n30\nfast\n", "speed_kmh: row 3 is not a number: 'fast'"),
    ("all_slow", "speed_kmh\n5\n10\n12\n", "no vehicles left after the filters"),
    (
        "overlap",
        "speed_low_kmh,speed_high_kmh,count\n20,30,4\n25,35,6\n",
        "bins 20-30 and 25-35 km/h overlap",
    ),
]


@pytest.mark.parametrize(("name", "content", "message"), BAD, ids=[b[0] for b in BAD])
def test_bad_survey_files_are_one_line_errors(tmp_path, capsys, name, content, message):
    (tmp_path / f"{name}.csv").write_text(content)
    site = _site(
        tmp_path,
        f'[[site.survey]]\nperiod = "after"\nat_hump = "h2"\nfile = "{name}.csv"\n',
    )
    code, out, err = run_cli(["calibrate", str(site), "--out", str(tmp_path / "o")], capsys)
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert f"{name}.csv" in err and message in err, err
    assert not (tmp_path / "o").exists()


def test_a_position_off_the_street_is_named(tmp_path, capsys):
    site = _site(tmp_path, '[[site.survey]]\nperiod = "after"\nposition_m = 1200\nv85_kmh = 30\n')
    code, _, err = run_cli(["calibrate", str(site), "--out", str(tmp_path / "o")], capsys)
    assert code == 2
    assert "site[0]: survey[0].position_m: 1200 m is off the street (length_m 956.8)" in err


@pytest.mark.slow
def test_worked_example_recovers_its_tolerance(tmp_path, capsys):
    """scenarios/calibration: the camera export, tube bins and a report line of a street
    simulated with known drivers (simulate_surveys.py) give back its median tolerance, its
    spread and its free speeds (5 % over the limit)."""
    import sys

    sys.path.insert(0, str(ROOT / "scenarios/calibration"))
    from simulate_surveys import KNOWN as EXAMPLE_KNOWN

    result = _calibrate(ROOT / "scenarios/calibration/site.toml", tmp_path, capsys)
    for name, value in (
        ("tolerance_median_g", EXAMPLE_KNOWN["tolerance_median_g"]),
        ("tolerance_sigma", 0.2),  # the field model's, not changed by the simulation
    ):
        inside, p = _inside(result, name, value)
        assert inside, (name, p)
    free = result["free_speed"]["elm-street"]
    assert free["speed_factor_mean"]["value"] == pytest.approx(1.05, abs=0.02)
    toml = (tmp_path / "cal" / "driver.toml").read_text()
    assert "[calibration.parameters.tolerance_median_g]" in toml


@pytest.mark.slow
def test_sites_share_parameters_and_a_held_out_site_is_predicted(simulated, tmp_path, capsys):
    """Two sites (two humps of the simulated street as separate surveys) share one fit; a
    third, held out, is predicted from it: its observed median at the hump within 1.5 km/h, and it
    is not among the surveys the parameters were fitted to."""
    sites = []
    for name, hump, hold_out in (("a", "h3", False), ("b", "h5", False), ("c", "h7", True)):
        sites.append(
            f"""
[[site]]
name = "{name}"
speed_limit_kmh = 50
length_m = 956.8
hold_out = {str(hold_out).lower()}
{_humps_toml()}
[[site.survey]]
period = "after"
at_hump = "{hump}"
file = "{simulated}/crossings.csv"
where = {{ hump_id = "{hump}" }}
columns = {{ speed_kmh = "crossing_speed_mean_kmh", time = "entry_time_s" }}
"""
        )
    site = tmp_path / "sites.toml"
    site.write_text("[fit]\nbootstrap = 5\n" + "".join(sites))
    result = _calibrate(site, tmp_path, capsys)
    held = next(s for s in result["surveys"] if s["site"] == "c")
    assert not held["fitted"]
    # the median: the V85 of the 40-60 free-flowing vehicles a hump keeps varies by +-2 km/h
    assert held["predicted"]["median_kmh"] == pytest.approx(held["observed"]["median_kmh"], abs=1.5)
    fitted_to = result["parameters"]["tolerance_median_g"]["fitted_to"]
    assert "a/" in fitted_to and "b/" in fitted_to and "c/" not in fitted_to


def test_a_study_takes_driver_files_in_its_levels_and_from_the_command_line(tmp_path):
    """A `[[driver]]` level with `file` replaces the base scenario's driver model in its runs
    (the file's content is part of each run's identity), and `--driver` replaces the base's."""
    from humpsim.study.study import load_study

    calibrated = tmp_path / "driver.toml"
    calibrated.write_text('[driver]\nmodel = "field"\ntolerance_median_g = 0.5\n')
    study = tmp_path / "study.toml"
    study.write_text(
        textwrap.dedent(
            f"""
            base_scenario = "{ROOT / "scenarios/corridor.toml"}"
            seeds = [1]
            duration_s = 60
            [placement]
            hump_files = ["{ROOT / "scenarios/corridor.humps.add.xml"}"]
            [[driver]]
            name = "default"
            [[driver]]
            name = "calibrated"
            file = "driver.toml"
            """
        )
    )
    runs = {run.factors["driver"]: run.config for run in load_study(study).runs}
    assert "driver" not in runs["default"]["scenario"] or not runs["default"]["scenario"]["driver"]
    assert runs["calibrated"]["scenario"]["driver"] == {"file": str(calibrated)}
    assert str(calibrated) in runs["calibrated"]["inputs_sha256"]
    other = tmp_path / "other.toml"
    other.write_text('[driver]\nmodel = "field"\ntolerance_median_g = 0.4\n')
    replaced = {r.factors["driver"]: r.config for r in load_study(study, other).runs}
    assert replaced["default"]["scenario"]["driver"] == {"file": str(other.resolve())}
    assert replaced["calibrated"]["scenario"]["driver"] == {"file": str(calibrated)}
