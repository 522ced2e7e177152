"""The replication loop with real SUMO on the corridor: it stops at the precision or at the
maximum, resumes in the middle after Ctrl-C, and runs every design on the same traffic for
the same seed (common random numbers, what the paired comparisons rest on)."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from cli_helpers import run
from humpsim import ride
from humpsim.profiles import make_profile
from humpsim.result_dirs import MARKER
from humpsim.study.study import load_study
from humpsim.vehicles import RIDE_CLASSES, get_vehicle

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"

GENTLE = {"profile": "sinusoidal", "height_m": 0.02, "length_m": 10.0}
HARSH = {"profile": "parabolic", "height_m": 0.12, "length_m": 3.0}


def loop_study(tmp_path):
    """Two designs on the corridor, 2.5 simulated minutes a run, replications of the share of
    crossings above 0.5 g to within +-0.001: the gentle hump's share is 0 in every run (a
    zero-width interval: converged after min_runs = 2), the harsh hump's varies from seed to
    seed (its buses and trucks exceed, its cars mostly not), so it takes max_runs = 3
    without reaching that precision."""
    path = tmp_path / "loop.toml"
    design = "\n".join(
        f'[[design]]\nname = "{name}"\n'
        + "\n".join(f"{k} = {v!r}".replace("'", '"') for k, v in shape.items())
        for name, shape in (("gentle", GENTLE), ("harsh", HARSH))
    )
    path.write_text(f"""
name = "loop"
base_scenario = "{SCENARIOS / "corridor.toml"}"
seeds = [1]
duration_s = 150
[placement]
spacings_m = [150]
offset_m = 60
both_directions = true
{design}
[replications]
measure = "exceedance_rate_brrc_0.5g"
half_width = 0.001
min_runs = 2
max_runs = 3
""")
    return path


def default_sigint():
    """In a child about to run: Ctrl-C's default action, whatever the test runner inherited."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def wait_for(condition, seconds=300):
    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert condition()


def vehicles(run_dir):
    """Per vehicle of a run's hump simulation: its vType and desired speed at the humps (the
    lane's limit times SUMO's speed factor: crossings), and when it entered the corridor
    (SUMO's FCD)."""
    crossings = pd.read_parquet(run_dir / "result" / "crossings.parquet")
    fcd = pd.read_csv(run_dir / "result" / "sumo" / "humps.fcd.csv", sep=";")
    entered = fcd.dropna(subset=["vehicle_id"]).groupby("vehicle_id").timestep_time.min()
    table = crossings.groupby("vehicle_id")[["vtype", "desired_speed_kmh"]].first()
    return table.join(entered.rename("entered_s"), how="inner")


@pytest.mark.slow
def test_loop_stops_at_precision_or_maximum_and_resumes_mid_loop(tmp_path, capsys):
    # The gentle hump is below 0.5 g for every ride class at any speed up to 100 km/h (the
    # ride model at constant speed), so no crossing of it can exceed the threshold.
    gentle = make_profile(GENTLE["profile"], GENTLE["height_m"], GENTLE["length_m"])
    for ride_class in RIDE_CLASSES:
        peaks = ride.constant_speed(gentle, get_vehicle(ride_class), np.arange(10, 101, 5) / 3.6)
        assert peaks["rated_peak_accel_g"].max() < 0.45, ride_class

    study, out = loop_study(tmp_path), tmp_path / "out"
    expanded = load_study(study)
    assert list(expanded.seeds) == [1, 2, 3]  # the seed given, continued
    key = {(r.factors["design"], r.factors["seed"]): r.key for r in expanded.runs}

    # Round 1 is both designs' seeds 1 and 2; round 2 only the harsh hump's seed 3. Stop the
    # study while that run is in flight.
    process = subprocess.Popen(
        [sys.executable, "-m", "humpsim.cli", "study", str(study), "--out", str(out)]
        + ["--quiet", "--workers", "1"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
    )
    third = out / "runs" / key["harsh", 3]
    wait_for(lambda: list(third.glob(f".result.partial-*/{MARKER}")))
    process.send_signal(signal.SIGINT)
    process.communicate(timeout=120)
    assert process.returncode == 130
    done = {p.parts[-3] for p in out.glob("runs/*/result/run.json")}
    assert done == {key[d, s] for d in ("gentle", "harsh") for s in (1, 2)}
    # The study directory says where the loop stands: the report of it so far.
    planned = json.loads((out / "study.json").read_text())["runs"]
    assert sorted(planned) == sorted([*done, key["harsh", 3]])
    assert run(["report", str(out)], capsys)[0] == 0
    so_far = pd.read_csv(out / "report" / "replications.csv").set_index("design")
    assert so_far.loc["gentle", "status"] == "converged" and so_far.loc["gentle", "runs"] == 2
    assert so_far.loc["harsh", "status"].startswith("incomplete")

    # Resumed: only the harsh hump's third seed runs, and the loop ends there.
    code, stdout, err = run(["study", str(study), "--out", str(out), "--quiet"], capsys)
    assert code == 0, err
    assert "1 runs done, 4 already complete, 0 failed" in stdout
    assert "replications: 1 of 2 configurations within the precision asked for" in stdout
    assert "harsh, spacing 150 m, base: maximum reached after 3 runs" in stdout
    table = pd.read_csv(out / "report" / "replications.csv").set_index("design")
    assert table.loc["gentle"][["runs", "status"]].tolist() == [2, "converged"]
    assert table.loc["gentle", "mean"] == 0.0 and table.loc["gentle", "half_width"] == 0.0
    assert table.loc["harsh"][["runs", "status"]].tolist() == [3, "maximum reached"]
    assert table.loc["harsh", "half_width"] > 0.001
    assert not (out / "runs" / key["gentle", 3]).exists()  # never asked for
    runs = pd.read_csv(out / "report" / "runs.csv")
    assert sorted(runs[runs.design == "harsh"].seed) == [1, 2, 3]

    # Common random numbers: for one seed, the two designs get the same vehicles (type,
    # speed factor, time of entry), whatever the humps did to them afterwards.
    for seed in (1, 2):
        gentle_run = vehicles(out / "runs" / key["gentle", seed])
        harsh_run = vehicles(out / "runs" / key["harsh", seed])
        common = gentle_run.index.intersection(harsh_run.index)
        assert len(common) >= 10 and len(common) >= 0.8 * min(len(gentle_run), len(harsh_run))
        pd.testing.assert_frame_equal(gentle_run.loc[common], harsh_run.loc[common])
