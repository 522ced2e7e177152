"""Batch studies: expansion, execution, resuming, failures, the Dask backend and the report."""

from __future__ import annotations

import json
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from humpsim.study.report import html_table, write_report
from humpsim.study.study import StudyError, load_study, run_study

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"


def default_sigint():
    """In a child about to run: Ctrl-C's default action, whatever the test runner inherited (a
    shell without job control starts background commands with SIGINT ignored, and Python then
    installs no KeyboardInterrupt)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def tiny_study(tmp_path, *, spacings=(100, 250), seeds=(1, 2), extra_design="", name="tiny"):
    """A 4-run study on the corridor: 1 design x 2 spacings x 2 seeds, 2.5 simulated minutes."""
    path = tmp_path / f"{name}.toml"
    path.write_text(f"""
name = "{name}"
base_scenario = "{SCENARIOS / "corridor.toml"}"
seeds = {list(seeds)}
duration_s = 150

[placement]
spacings_m = {list(spacings)}
offset_m = 60

[[design]]
name = "sin"
profile = "sinusoidal"
height_m = 0.08
length_m = 4.0
{extra_design}
""")
    return path


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("study")
    study = tiny_study(tmp)
    outcome = run_study(study, tmp / "out", workers=2, progress=False)
    return study, outcome, tmp


def test_shipped_study_expands_to_the_right_runs():
    study = load_study(SCENARIOS / "study-small.toml")
    factors = pd.DataFrame([r.factors for r in study.runs])
    # Every run the replication rule may ask for: 2 designs x 3 spacings x max_runs seeds,
    # the seed given continued by consecutive integers.
    assert len(study.runs) == 2 * 3 * 10
    assert list(study.seeds) == list(range(1, 11))
    assert factors.design.nunique() == 2 and factors.placement.nunique() == 3
    assert not factors.duplicated().any()
    assert len({r.key for r in study.runs}) == len(study.runs)
    assert study.replications.min_runs == 3 and study.replications.half_width == 1.5
    # Keys come from the resolved configuration: the same file expands to the same keys.
    assert [r.key for r in load_study(SCENARIOS / "study-small.toml").runs] == [
        r.key for r in study.runs
    ]
    designs = load_study(SCENARIOS / "study-designs.toml")
    assert len(designs.configurations()) == 6 * 5 * 3 * 2
    peak = next(r for r in designs.runs if r.factors["demand"] == "peak")
    base = next(r for r in designs.runs if r.factors["demand"] == "base")
    assert peak.config["scenario"]["demand"]["flow"][0]["vehicles_per_hour"] == pytest.approx(
        1.6 * base.config["scenario"]["demand"]["flow"][0]["vehicles_per_hour"]
    )


def test_study_file_errors_name_the_field(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(
        f'base_scenario = "{SCENARIOS / "corridor.toml"}"\n'
        "[placement]\nspacings_m = [100]\n[[design]]\nprofile = 'sinus'\n"
        "height_m = 0.1\nlength_m = 3\n"
    )
    with pytest.raises(StudyError, match=r"bad.toml: design\[0\]: unknown profile 'sinus'"):
        load_study(bad)
    bad.write_text('base_scenario = "nowhere.toml"\n')
    with pytest.raises(StudyError, match="base_scenario: no such file"):
        load_study(bad)


def test_runs_complete_and_report_matches_the_runs(finished):
    study, outcome, tmp = finished
    assert len(outcome.done) == 4 and not outcome.failed
    out = outcome.out_dir
    summary = pd.read_parquet(out / "report" / "summary.parquet")
    # Recompute one reported number from the per-run tables: the cars' V85 crossing speed at
    # 100 m spacing, mean over the two seeds.
    v85 = []
    for spec_path in (out / "runs").glob("*/spec.json"):
        spec = json.loads(spec_path.read_text())
        if spec["factors"]["placement"] == "spacing 100 m":
            crossings = pd.read_parquet(spec_path.parent / "result" / "crossings.parquet")
            cars = crossings[crossings.ride_class == "passenger"]
            v85.append(cars.crossing_speed_mean_kmh.quantile(0.85))
    row = summary[
        (summary.placement == "spacing 100 m")
        & (summary.ride_class == "passenger")
        & (summary.metric == "v85_crossing_speed_kmh")
    ]
    assert len(v85) == 2 and len(row) == 1
    assert row["mean"].iloc[0] == pytest.approx(np.mean(v85), rel=1e-9)
    assert row["seeds"].iloc[0] == 2
    # And a corridor figure from the run's own design summary.
    delays = [
        pd.read_csv(p.parent / "result" / "summary_by_design.csv").mean_delay_s.iloc[0]
        for p in (out / "runs").glob("*/spec.json")
        if json.loads(p.read_text())["factors"]["placement"] == "spacing 250 m"
    ]
    row = summary[(summary.placement == "spacing 250 m") & (summary.metric == "mean_delay_s")]
    assert row["mean"].iloc[0] == pytest.approx(np.mean(delays), rel=1e-9)
    ranking = pd.read_csv(out / "report" / "ranking.csv")
    assert len(ranking) == 2 and ranking["rank"].notna().all()


def test_rerun_skips_finished_runs_with_the_same_tables(finished):
    study, outcome, _ = finished
    before = pd.read_csv(outcome.out_dir / "report" / "summary.csv")
    again = run_study(study, outcome.out_dir, workers=2, progress=False)
    assert len(again.skipped) == 4 and not again.done and not again.failed
    pd.testing.assert_frame_equal(before, pd.read_csv(outcome.out_dir / "report" / "summary.csv"))


@pytest.mark.slow
def test_interrupted_study_resumes(tmp_path):
    """Kill the study after its first finished run; the rerun skips it and completes."""
    study = tiny_study(tmp_path, seeds=(3, 4), name="interrupted")
    out = tmp_path / "out"
    process = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "humpsim.cli",
            "study",
            str(study),
            "--out",
            str(out),
            "--workers",
            "1",
            "--quiet",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        preexec_fn=default_sigint,
    )
    deadline = time.monotonic() + 120
    while not list(out.glob("runs/*/result/run.json")) and time.monotonic() < deadline:
        time.sleep(0.2)
    process.send_signal(signal.SIGINT)
    process.wait(timeout=60)
    finished_before = {p.parts[-3] for p in out.glob("runs/*/result/run.json")}
    assert 1 <= len(finished_before) < 4
    assert not list(out.glob("runs/*/.result.partial-*"))
    resumed = run_study(study, out, workers=2, progress=False)
    assert set(resumed.skipped) >= finished_before
    assert len(resumed.done) + len(resumed.skipped) == 4 and not resumed.failed


def test_failing_run_is_reported_while_the_rest_complete(tmp_path):
    """A 3 m spacing cannot hold 4 m humps: that run fails, the others complete, the CLI
    exits non-zero and names the failure."""
    study = tiny_study(tmp_path, spacings=(3, 150), seeds=(1,), name="failing")
    completed = subprocess.run(
        [
            sys.executable,
            "-m",
            "humpsim.cli",
            "study",
            str(study),
            "--out",
            str(tmp_path / "out"),
            "--quiet",
        ],
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 1
    assert "1 runs done" in completed.stdout and "1 failed" in completed.stdout
    assert "failed run" in completed.stderr and "spacing_m" in completed.stderr
    runs = pd.read_csv(tmp_path / "out" / "report" / "runs.csv")
    assert sorted(runs.status) == ["done", "failed"]
    html = (tmp_path / "out" / "report" / "report.html").read_text()
    assert "Failed runs" in html


@pytest.mark.slow
def test_dask_backend_gives_identical_results(finished, tmp_path):
    pytest.importorskip("dask.distributed")
    study, outcome, _ = finished
    dask_out = tmp_path / "dask"
    result = run_study(study, dask_out, workers=2, dask_address="local", progress=False)
    assert len(result.done) == 4
    local = pd.read_csv(outcome.out_dir / "report" / "summary.csv")
    remote = pd.read_csv(dask_out / "report" / "summary.csv")
    pd.testing.assert_frame_equal(local, remote)
    for spec_path in (outcome.out_dir / "runs").glob("*/spec.json"):
        key = spec_path.parent.name
        pd.testing.assert_frame_equal(
            pd.read_parquet(spec_path.parent / "result" / "crossings.parquet"),
            pd.read_parquet(dask_out / "runs" / key / "result" / "crossings.parquet"),
        )


def test_report_command_rewrites_the_report(finished):
    _, outcome, _ = finished
    (outcome.out_dir / "report" / "report.html").unlink()
    completed = subprocess.run(
        [sys.executable, "-m", "humpsim.cli", "report", str(outcome.out_dir)],
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 0, completed.stderr
    assert (outcome.out_dir / "report" / "report.html").stat().st_size > 10_000
    completed = subprocess.run(
        [sys.executable, "-m", "humpsim.cli", "report", "/nonexistent"],
        capture_output=True,
        text=True,
    )
    assert completed.returncode == 2 and len(completed.stderr.splitlines()) == 1


def test_report_in_a_real_browser(finished):
    """The HTML page in headless Debian chromium at 1400 px: tables and images shown, no
    console errors, nothing wider than the window, headers in words, no 1e+04 numbers."""
    chromium, driver_path = shutil.which("chromium"), shutil.which("chromedriver")
    if not (chromium and driver_path):
        pytest.skip(
            "Debian's chromium and chromium-driver are not installed (.ci/run installs them)"
        )
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    _, outcome, _ = finished
    page = outcome.out_dir / "report" / "report.html"
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--disable-dev-shm-usage",
    ):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    browser = webdriver.Chrome(service=Service(driver_path), options=options)
    try:
        browser.set_window_size(1400, 1000)
        browser.get(page.as_uri())
        tables = browser.find_elements("css selector", "table")
        assert len(tables) >= 4
        assert all(t.is_displayed() for t in tables)
        width = browser.execute_script("return window.innerWidth")
        assert 1300 < width <= 1400
        assert browser.execute_script("return document.documentElement.scrollWidth") <= width
        headers = [h.text for h in browser.find_elements("css selector", "th")]
        # no identifiers (v85_midway_speed_kmh_high, shares_rank), only the threshold's name
        raw = [h for h in headers if "_" in h.replace("brrc_0.5g", "") or not h.strip()]
        assert headers and not raw
        assert "85th-percentile speed midway between humps [km/h]" in [
            " ".join(h.split()) for h in headers
        ]
        cells = " ".join(t.text for t in tables)
        assert not re.search(r"\de[+-]?\d", cells)
        loaded = browser.execute_script(
            "return Array.from(document.images).map(i => i.complete && i.naturalWidth > 0)"
        )
        assert len(loaded) >= 2 and all(loaded)
        errors = [entry for entry in browser.get_log("browser") if entry["level"] == "SEVERE"]
        assert errors == []
        assert "Ranking" in browser.find_element("tag name", "body").text
    finally:
        browser.quit()


def test_report_tables_are_written_for_people():
    """Headers in words with units; counts whole with thousands separated, shares in
    percent, intervals below their mean, tiny p-values as such: never 1.234e+04."""
    frame = pd.DataFrame(
        {
            "design": ["a"],
            "crossings": [12345.4],
            "exceedance_rate_brrc_0.5g": [(0.157, 0.1, 0.2)],
            "v85_midway_speed_kmh": [36.7736],
            "p_value": [1.2e-5],
            "passenger:exceedance_rate_at_design_speed": [0.5],
            "feasible": [True],
        }
    )
    page = html_table(frame, ranking={"design_speed_kmh": 30, "threshold": "brrc_0.5g"})
    cells = re.findall(r"<td[^>]*>(.*?)</td>", page)
    assert cells == [
        "a",
        "12,345",
        '15.7<br><span class="ci">[10.0, 20.0]</span>',
        "36.8",
        "&lt; 0.001",
        "50.0",
        "yes",
    ]
    headers = re.findall(r"<th(?: [^>]*)?>(.*?)</th>", page)
    assert headers == [
        "design",
        "hump crossings in the run",
        "crossings exceeding brrc_0.5g [%]",
        "85th-percentile speed midway between humps [km/h]",
        "p (paired t test)",
        "passenger: crossings at or below 30 km/h exceeding brrc_0.5g [%]",
        "feasible",
    ]
    assert page.startswith('<div class="wide">')  # scrolls within its box, not the page


@pytest.mark.slow
def test_shipped_example_study_runs(tmp_path):
    """scenarios/study-small.toml end to end (the shipped example; CI runs it): every
    configuration reaches the precision asked for or the maximum, and the results are
    ordered as the physics of the corridor says."""
    outcome = run_study(SCENARIOS / "study-small.toml", tmp_path / "out", progress=False)
    assert outcome.done and not outcome.failed
    html = write_report(tmp_path / "out").read_text()
    # the three plots, and one map of the change in vehicles per design and placement (2 x 3)
    assert html.count("<img") == 3 + 2 * 3
    assert html.count("Change in vehicles per edge: ") == 2 * 2 * 3  # heading and alt text
    report = tmp_path / "out" / "report"
    summary = pd.read_parquet(report / "summary.parquet")
    fleet = summary[summary.ride_class == "all"]

    # The replication rule, checked on the per-run values: a converged configuration's
    # 95 % t interval is within +-1.5 km/h, computed here with SciPy from its runs.
    replications = pd.read_csv(report / "replications.csv")
    assert len(replications) == 6
    assert replications.status.isin(["converged", "maximum reached"]).all()
    assert replications.runs.between(3, 10).all()
    long = pd.read_parquet(report / "run_metrics.parquet")
    v85 = long[(long.ride_class == "all") & (long.metric == "v85_midway_speed_kmh")]
    for row in replications.itertuples():
        values = v85[(v85.design == row.design) & (v85.placement == row.placement)].value
        assert len(values) == row.runs
        half = stats.t.ppf(0.975, row.runs - 1) * values.std(ddof=1) / np.sqrt(row.runs)
        assert (half <= 1.5) == (row.status == "converged")

    def by_spacing(metric):
        """The metric's mean over runs, one row per design, one column per spacing."""
        table = fleet[fleet.metric == metric].pivot_table(
            index="design", columns="placement", values="mean"
        )
        assert table.shape == (2, 3) and table.notna().all().all(), metric
        return table[["spacing 80 m", "spacing 120 m", "spacing 200 m"]].to_numpy()

    # Closer humps leave less road to speed up between them (v^2 = v_hump^2 + 2 a d: from
    # 20 km/h at 1 m/s^2, the 40 m to midway give 38 km/h, 100 m the 50 km/h limit), and
    # cost more delay (about 12 humps a direction instead of 5).
    assert np.all(np.diff(by_spacing("v85_midway_speed_kmh"), axis=1) > 2.0)
    assert np.all(np.diff(by_spacing("mean_delay_s"), axis=1) < -5.0)
    # 10 cm humps slow the fleet well below the 50 km/h of the road without them.
    assert np.all(by_spacing("mean_speed_reduction_kmh") > 10.0)
    # The ranking: both designs are comfortable enough at 30 km/h (0.44 and 0.36 g at the
    # driver's seat), so all six alternatives are ranked; at every spacing the harsher
    # parabolic hump (crossed slower) leaves slower traffic midway than the longer
    # sinusoidal one, or ties with it, and 80 m beats 200 m for each design.
    ranking = pd.read_csv(report / "ranking.csv").set_index(["design", "placement"])["rank"]
    assert ranking.notna().all()
    for spacing in ("spacing 80 m", "spacing 120 m", "spacing 200 m"):
        assert ranking["parabolic 0.10x4", spacing] <= ranking["sinusoidal 0.10x4.8", spacing]
    for design in ("parabolic 0.10x4", "sinusoidal 0.10x4.8"):
        assert ranking[design, "spacing 80 m"] < ranking[design, "spacing 200 m"]
    differences = pd.read_csv(report / "differences.csv")
    assert len(differences) == 15  # 6 alternatives, one traffic condition
    # Intervals keep to their bounds: no speed below 0, no share outside [0, 1].
    speeds = summary[summary.metric.str.endswith("_speed_kmh")]
    assert (speeds.ci_low.dropna() >= 0).all()
    rates = summary[summary.metric.str.startswith("exceedance_rate")]
    assert len(rates) and rates["mean"].between(0.0, 1.0).all()
    assert rates.ci_low.dropna().ge(0).all() and rates.ci_high.dropna().le(1).all()
    # A car's crossings at or below the design speed exceed the comfort threshold no more
    # often than all its crossings: its response grows with speed on both humps, so it
    # exceeds above some speed v* and P(v > v* | v <= 30) <= P(v > v*). (Not so over the
    # whole fleet: trucks and fire engines exceed 0.5 g from about 20 km/h and make up more
    # of the slow crossings.)
    cars = summary[summary.ride_class == "passenger"]
    rate = cars.pivot_table(index=["design", "placement"], columns="metric", values="mean")
    assert len(rate) == 6
    assert np.all(rate["exceedance_rate_at_design_speed"] <= rate["exceedance_rate_brrc_0.5g"])
    assert np.all(by_spacing("exceedance_rate_brrc_0.5g") > 0.0)  # the non-compliant drivers
