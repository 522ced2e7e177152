"""One no-hump baseline per traffic: cached by content, reused by repeated runs and shared by a
study's designs, with results identical to a baseline simulated afresh."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import pandas as pd
import pytest

from humpsim.study.study import load_study, materialise, run_study, share_baselines
from humpsim.traffic import run as run_module
from humpsim.traffic.run import run_scenario
from test_run import write_scenario
from test_study import SCENARIOS


@pytest.fixture
def simulations(monkeypatch):
    """Counts the SUMO simulations run_scenario starts in this process, by kind."""
    counted = {"baseline": 0, "humps": 0}
    real = run_module.run_simulation

    def counting(*args, **kwargs):
        counted["humps" if args[1].control else "baseline"] += 1  # the Simulation
        return real(*args, **kwargs)

    monkeypatch.setattr(run_module, "run_simulation", counting)
    return counted


def tables(out_dir):
    return {
        name: pd.read_csv(out_dir / f"{name}.csv")
        for name in ("crossings", "summary_by_design", "speed_along_corridor", "network_edges")
    }


def assert_same_results(a, b):
    for name, table in tables(a).items():
        pd.testing.assert_frame_equal(table, tables(b)[name], check_exact=True, obj=name)


def test_repeated_run_reuses_the_baseline_with_identical_results(tmp_path, simulations):
    scenario = write_scenario(tmp_path, duration_s=200, westbound=150, both_directions=True)
    cache = tmp_path / "cache"
    first = run_scenario(
        scenario, tmp_path / "a", progress=False, plots=False, baseline_cache=cache
    )
    assert simulations == {"baseline": 1, "humps": 1} and not first.metadata["baseline"]["cached"]
    again = run_scenario(
        scenario, tmp_path / "b", progress=False, plots=False, baseline_cache=cache
    )
    assert simulations == {"baseline": 1, "humps": 2} and again.metadata["baseline"]["cached"]
    run_scenario(scenario, tmp_path / "c", progress=False, plots=False)  # no cache given
    assert simulations == {"baseline": 2, "humps": 3}
    assert len(first.crossings) > 20 and first.crossings.baseline_speed_kmh.notna().all()
    assert_same_results(tmp_path / "a", tmp_path / "b")
    assert_same_results(tmp_path / "a", tmp_path / "c")
    # Where the CPU went: a cached baseline took none; every part within the process's time.
    spent, cached_spent = first.metadata["cpu_s"], again.metadata["cpu_s"]
    assert cached_spent["baseline_simulation"] is None is cached_spent["baseline_controller"]
    for part in spent, cached_spent:
        assert 0 < part["humps_controller"] < part["humps_simulation"]
        measured = [v for k, v in part.items() if k != "process" and "controller" not in k and v]
        assert all(v > 0 for v in measured) and sum(measured) < part["process"]
    assert 0 < spent["baseline_controller"] < spent["baseline_simulation"]
    # The reused baseline's SUMO outputs are in the run's own folder, as SUMO wrote them
    # (the tripinfo's header comment holds the time it was written).
    assert (tmp_path / "b" / "sumo" / "baseline.fcd.csv").read_bytes() == (
        tmp_path / "c" / "sumo" / "baseline.fcd.csv"
    ).read_bytes()
    trips = [
        [e.attrib for e in ET.parse(tmp_path / run / "sumo" / "baseline.tripinfo.xml").getroot()]
        for run in ("b", "c")
    ]
    assert len(trips[0]) > 10 and trips[0] == trips[1]


def test_what_the_baseline_depends_on_is_in_its_key(tmp_path, simulations):
    """Another seed or demand is another baseline; another driver model is not (nobody is
    slowed in the baseline), and then its baseline speeds are the fresh baseline's."""
    cache = tmp_path / "cache"

    def run(name, seed=7, **kwargs):
        folder = tmp_path / name
        folder.mkdir()
        path = write_scenario(folder, duration_s=150, **kwargs)
        path.write_text(path.read_text().replace("seed = 7", f"seed = {seed}"))
        return run_scenario(
            path, folder / "out", progress=False, plots=False, baseline_cache=cache
        ).metadata["baseline"]["cached"]

    assert not run("base")
    assert not run("demand", vehicles_per_hour=400)
    assert not run("seed", seed=8)
    assert simulations["baseline"] == 3
    driver = "[driver]\ntolerance_median_g = 0.3\n"
    assert run("driver", extra=driver)
    fresh = tmp_path / "driver-fresh"
    fresh.mkdir()
    path = write_scenario(fresh, duration_s=150, extra=driver)
    run_scenario(path, fresh / "out", progress=False, plots=False)
    assert_same_results(tmp_path / "driver" / "out", fresh / "out")


def test_unreadable_cache_entry_is_simulated_again(tmp_path, simulations):
    scenario = write_scenario(tmp_path, duration_s=120)
    cache = tmp_path / "cache"
    result = run_scenario(
        scenario, tmp_path / "a", progress=False, plots=False, baseline_cache=cache
    )
    entry = cache / result.metadata["baseline"]["key"]
    (entry / "meta.json").write_text("{not json")
    again = run_scenario(
        scenario, tmp_path / "b", progress=False, plots=False, baseline_cache=cache
    )
    assert not again.metadata["baseline"]["cached"] and simulations["baseline"] == 2
    assert_same_results(tmp_path / "a", tmp_path / "b")
    assert json.loads((entry / "meta.json").read_text())["motion"] == "euler"  # replaced


def designs_study(tmp_path):
    """Three designs of different lengths at one spacing, one demand and seed."""
    path = tmp_path / "designs.toml"
    path.write_text(f"""
base_scenario = "{SCENARIOS / "corridor.toml"}"
seeds = [3]
duration_s = 150
[placement]
spacings_m = [150]
offset_m = 60
[[design]]
name = "short"
profile = "sinusoidal"
height_m = 0.08
length_m = 3.0
[[design]]
name = "long"
profile = "sinusoidal"
height_m = 0.08
length_m = 5.0
[[design]]
name = "table"
profile = "flat-top"
height_m = 0.075
length_m = 7.0
plateau_m = 3.0
""")
    return path


def test_study_of_n_designs_runs_n_plus_one_simulations(tmp_path):
    """N designs on one traffic: one run simulates the baseline, the others reuse it (N + 1
    simulations); each run's results are those of the same run with its own fresh baseline."""
    study_path = designs_study(tmp_path)
    outcome = run_study(study_path, tmp_path / "out", workers=2, progress=False)
    assert len(outcome.done) == 3 and not outcome.failed
    runs = tmp_path / "out" / "runs"
    cached = [
        json.loads((runs / o["key"] / "result" / "run.json").read_text())["baseline"]
        for o in outcome.done
    ]
    assert sorted(c["cached"] for c in cached) == [False, True, True]
    assert len({c["key"] for c in cached}) == 1
    # A follower's results equal a run of its scenario with a fresh baseline of its own humps.
    follower = next(o["key"] for o, c in zip(outcome.done, cached) if c["cached"])
    spec = json.loads((runs / follower / "spec.json").read_text())
    scenario = materialise(spec, tmp_path)
    run_scenario(scenario, tmp_path / "alone", progress=False, plots=False)
    assert_same_results(runs / follower / "result", tmp_path / "alone")


def test_shared_baseline_key_is_stable_across_resumes(tmp_path):
    study = load_study(designs_study(tmp_path))
    first = share_baselines(study.runs, tmp_path / "out")
    again = share_baselines(study.runs, tmp_path / "out")
    assert [s.baseline for s in first] == [s.baseline for s in again]
    assert len({json.dumps(s.baseline) for s in first}) == 1  # one traffic, one baseline
    assert len(first[0].baseline["humps"]) == 3
