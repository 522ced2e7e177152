"""Executing studies safely: one study process per directory, failures kept are still
failures, stopped runs are "interrupted" (and rerun), run processes die with the study
process, and broken study files are named in one line."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from cli_helpers import run
from humpsim.result_dirs import MARKER
from humpsim.study.study import STUDY_LOCK

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"


def tiny_study(tmp_path, *, spacings=(150,), seeds=(1,), duration_s=150, name="tiny"):
    """1 design x ``spacings`` x ``seeds`` on the corridor (a 3 m spacing cannot hold the
    3.7 m humps: that run fails when it places them)."""
    path = tmp_path / f"{name}.toml"
    path.write_text(f"""
name = "{name}"
base_scenario = "{SCENARIOS / "corridor.toml"}"
seeds = {list(seeds)}
duration_s = {duration_s}
[placement]
spacings_m = {list(spacings)}
offset_m = 60
[[design]]
name = "sin"
profile = "sinusoidal"
height_m = 0.10
length_m = 3.7
""")
    return path


def default_sigint():
    """In a child about to run: Ctrl-C's default action, whatever the test runner inherited (a
    shell without job control starts background commands with SIGINT ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def study_process(study, out, *extra):
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "humpsim.cli",
            "study",
            str(study),
            "--out",
            str(out),
            "--quiet",
            *extra,
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=default_sigint,
    )


def wait_for(condition, seconds=120):
    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.1)
    assert condition()


def run_in_flight(out):
    """(run directory, pid of its process) once a run's process has started writing."""
    markers = list(out.glob("runs/*/.result.partial-*/" + MARKER))
    if not markers:
        return None
    return markers[0].parents[1], json.loads(markers[0].read_text())["pid"]


def alive(pid):
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_second_study_process_on_one_directory_is_refused(tmp_path, capsys):
    study, out = tiny_study(tmp_path), tmp_path / "out"
    first = study_process(study, out)
    wait_for(lambda: run_in_flight(out))
    code, _, err = run(["study", str(study), "--out", str(out), "--quiet"], capsys)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(
        f"humpsim study: error: {out}: another humpsim study is running in this directory "
        f"(pid {first.pid})"
    )
    stdout, stderr = first.communicate(timeout=300)
    assert first.returncode == 0, stderr
    assert "1 runs done" in stdout and "0 failed" in stdout
    assert not (out / STUDY_LOCK).exists()  # the refused study left the first one's lock be


def test_keep_failed_still_exits_nonzero_and_broken_files_are_named(tmp_path, capsys):
    study, out = tiny_study(tmp_path, spacings=(3,)), tmp_path / "out"
    code, _, err = run(["study", str(study), "--out", str(out), "--quiet"], capsys)
    assert code == 1 and "spacing_m" in err
    code, stdout, err = run(
        ["study", str(study), "--out", str(out), "--quiet", "--keep-failed"], capsys
    )
    assert code == 1
    assert "1 failed before and kept" in stdout
    assert "failed run" in err and "spacing_m" in err
    error_json = next(out.glob("runs/*/error.json"))
    error_json.write_text('{"error": "cut off')
    code, _, err = run(["report", str(out)], capsys)
    assert code == 2
    assert err.strip().splitlines() == [
        f"humpsim report: error: {error_json}: not valid JSON (Unterminated string starting at: "
        "line 1 column 11 (char 10)); delete it to start that part of the study afresh"
    ]
    (out / "study.json").write_bytes(b"\xff\xfe")
    code, _, err = run(["report", str(out)], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert err.startswith(f"humpsim report: error: {out / 'study.json'}: not valid JSON")


def test_interrupted_run_is_recorded_so_and_rerun(tmp_path, capsys):
    """Ctrl-C (SIGINT) to the study process: the run in flight stops, is recorded
    "interrupted" (not "failed"), and the next study (even with --keep-failed) reruns it."""
    study, out = tiny_study(tmp_path), tmp_path / "out"
    process = study_process(study, out, "--workers", "1")
    wait_for(lambda: run_in_flight(out))
    run_dir, _ = run_in_flight(out)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130
    assert "the same command resumes the study" in stderr or "rerun to resume" in stderr
    assert not (out / STUDY_LOCK).exists()
    assert (run_dir / "interrupted.json").is_file() and not (run_dir / "error.json").exists()
    assert not list(run_dir.glob(".result.partial-*"))
    code, _, err = run(["study", str(study), "--out", str(out), "--quiet", "--keep-failed"], capsys)
    assert code == 0, err
    runs = pd.read_csv(out / "report" / "runs.csv")
    assert list(runs.status) == ["done"]
    assert not (run_dir / "interrupted.json").exists()


def test_run_processes_end_when_the_study_process_dies(tmp_path, capsys):
    study, out = tiny_study(tmp_path), tmp_path / "out"
    process = study_process(study, out, "--workers", "1")
    wait_for(lambda: run_in_flight(out))
    _, child = run_in_flight(out)
    process.send_signal(signal.SIGKILL)
    process.communicate()
    wait_for(lambda: not alive(child), seconds=60)
    # Nothing the killed study left blocks the next one.
    code, _, err = run(["study", str(study), "--out", str(out), "--quiet"], capsys)
    assert code == 0, err
    assert not list(out.glob("runs/*/.result.partial-*"))


def test_a_run_process_does_not_load_the_studys_statistics():
    # Each run of a study is a process of humpsim.study.study, which pays for what that module
    # imports; the t quantiles (scipy.stats, 0.5 s to load) are the pooling study process's.
    # What the run itself loads is tested in test_run.py.
    completed = subprocess.run(
        [
            sys.executable,
            "-c",
            "import json, sys, humpsim.study.study; print(json.dumps(sorted(sys.modules)))",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    modules = json.loads(completed.stdout)
    assert "humpsim.study.statistics" in modules
    assert "scipy.stats" not in modules
