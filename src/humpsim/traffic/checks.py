"""What SUMO would refuse in a scenario, checked before SUMO starts, and SUMO's own refusals
turned into one line naming the scenario file and the field.

SUMO refuses bad input with an exception whose text is often only "Could not parse
commandline options" or "Process Error"; the reason is in the ``Error:`` lines SUMO writes to
the process's stderr. :mod:`.simulate` sends that stderr into a log file, and
:func:`sumo_refusal` reads the reason back from it.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from .scenario import OPEN_END_CAP_S, Scenario, ScenarioError

if TYPE_CHECKING:  # annotations only: sumolib is imported after `import sumo` (simulate)
    import sumolib

SEED_LIMIT = 2**31
"""SUMO parses ``--seed`` as a signed 32-bit integer: seeds are 0 .. 2**31 - 1."""

MAX_DURATION_S = (2**63 - 1) / 1000.0
"""SUMO keeps time as a 64-bit count of milliseconds."""

MIN_STEP_LENGTH_S = 0.001
"""SUMO's time resolution (it refuses a shorter ``--step-length``)."""

SHORT_OPTIONS = {
    "-c": "configuration-file",
    "-n": "net-file",
    "-r": "route-files",
    "-a": "additional-files",
    "-b": "begin",
    "-e": "end",
    "-W": "no-warnings",
}
"""SUMO's one-letter forms of the options humpsim sets itself (``sumo --help``)."""

_SCENARIO_FIELD_OF = {"begin": "begin_s", "end": "duration_s", "step-length": "step_length_s"}
"""SUMO's time options humpsim sets, and the scenario field that sets each."""

# Besides those on its command line, TraCI sets these when it starts SUMO.
_TRACI_OPTIONS = {"remote-port", "num-clients"}


def check_before_sumo(scenario: Scenario, net: sumolib.net.Net, own_options: Iterable[str]) -> None:
    """Refuse, before SUMO starts, what SUMO would refuse or silently misread.

    Parameters
    ----------
    scenario : humpsim.traffic.scenario.Scenario
    net : sumolib.net.Net
        The scenario's network.
    own_options : iterable of str
        The option names (without dashes) humpsim puts on SUMO's command line itself.

    Raises
    ------
    ScenarioError
        Naming the scenario file and the field: a seed or time window outside SUMO's ranges,
        a step shorter than SUMO's resolution or longer than the duration, a ``sumo.options``
        entry that sets an option humpsim sets itself, a flow edge not in the network, a flow
        whose edges no vehicle of its vTypes can drive in that order, two flows generating
        the same vehicle ids.
    """

    def fail(where, message):
        raise ScenarioError(f"{scenario.path}: {where}: {message}")

    if not 0 <= scenario.seed < SEED_LIMIT:
        fail(
            "seed",
            f"must be an integer from 0 to {SEED_LIMIT - 1} (SUMO's range), got {scenario.seed}",
        )
    # Without a duration the run ends when its demand is done, at most a day after its last
    # departure: in SUMO's range for any begin that leaves room for that day.
    duration_s = OPEN_END_CAP_S if scenario.duration_s is None else scenario.duration_s
    if not (math.isfinite(duration_s) and 0 < duration_s <= MAX_DURATION_S):
        fail(
            "duration_s",
            f"must be a finite number of seconds up to {MAX_DURATION_S:.3g} "
            f"(SUMO's time range), got {duration_s}",
        )
    if not scenario.begin_s + duration_s <= MAX_DURATION_S:
        fail(
            "begin_s",
            f"begin_s + duration_s must be at most {MAX_DURATION_S:.3g} s (SUMO's "
            f"time range), got {scenario.begin_s:g} + {duration_s:g}",
        )
    if scenario.step_length_s > duration_s:
        fail(
            "step_length_s",
            f"a step of {scenario.step_length_s:g} s is longer than the "
            f"{duration_s:g} s simulated (duration_s)",
        )
    if scenario.step_length_s < MIN_STEP_LENGTH_S:
        fail(
            "step_length_s",
            f"must be at least {MIN_STEP_LENGTH_S} s (SUMO's time "
            f"resolution), got {scenario.step_length_s}",
        )
    reserved = set(own_options) | _TRACI_OPTIONS
    for i, option in enumerate(scenario.sumo_options):
        name = option_name(option)
        if name in _SCENARIO_FIELD_OF:
            fail(
                f"sumo.options[{i}]",
                f"{option!r} sets an option humpsim sets itself: give the scenario's "
                f"{_SCENARIO_FIELD_OF[name]} (or the sumocfg's <{name}>)",
            )
        if name in reserved:
            fail(
                f"sumo.options[{i}]",
                f"{option!r} sets an option humpsim sets itself "
                f"(reserved: {', '.join(sorted(reserved))})",
            )
    if scenario.sumocfg is not None:
        try:
            ET.parse(scenario.sumocfg)
        except ET.ParseError as error:
            fail("sumo.sumocfg", f"{scenario.sumocfg}: not well-formed XML ({error})")
    generated = {}
    for i, flow in enumerate(scenario.flows):
        where = f"demand.flow[{i}]"
        for j, edge in enumerate(flow.edges):
            if not net.hasEdge(edge):
                fail(
                    f"{where}.edges[{j}]",
                    f"edge {edge!r} is not in the network {Path(scenario.net).name}",
                )
        for vtype, share in flow.mix.items():
            if share <= 0:
                continue
            vclass = scenario.vtypes[vtype].get("vClass")
            for a, b in zip(flow.edges, flow.edges[1:]):
                path, _ = net.getShortestPath(net.getEdge(a), net.getEdge(b), vClass=vclass)
                if path is None:
                    fail(
                        f"{where}.edges",
                        f"no route from edge {a!r} to edge {b!r} for "
                        f"vType {vtype!r} (vClass {vclass})",
                    )
            vehicle_ids = f"{flow.id}.{vtype}"
            if vehicle_ids in generated:
                fail(
                    f"{where}.id",
                    f"{flow.id!r} makes flow ids {vehicle_ids!r} again, as "
                    f"{generated[vehicle_ids]} does: give each flow its own id",
                )
            generated[vehicle_ids] = where


def option_name(option: str) -> str | None:
    """The long name (no dashes) of a command-line word that names a SUMO option, else None
    (an option's value)."""
    if option in SHORT_OPTIONS:
        return SHORT_OPTIONS[option]
    if option.startswith("--"):
        return option[2:].split("=", 1)[0]
    return None


def sumo_error_lines(log_path: str | Path) -> str:
    """SUMO's ``Error:`` messages in the stderr log at ``log_path``, as one line."""
    try:
        text = Path(log_path).read_text(errors="replace")
    except OSError:
        return ""
    parts, in_error = [], False
    for line in text.splitlines():
        if line.startswith("Error:"):
            in_error = True
            parts.append(line[len("Error:") :].strip())
        elif in_error and line.startswith(" ") and line.strip():
            parts.append(line.strip())  # an error's continuation lines are indented
        else:
            in_error = False
    return " ".join(p for p in parts if p)


def sumo_refusal(
    scenario: Scenario, error: Exception, log_path: str | Path, demand: Path | None = None
) -> ScenarioError:
    """SUMO's refusal (``error``: the exception libsumo or TraCI raised) as a ScenarioError
    naming the scenario file, the field that most likely holds the refused value, and SUMO's
    reason (from its stderr log at ``log_path``); ``demand`` is the route file humpsim wrote
    from the scenario (:func:`.scenario.write_demand`), if any."""
    reason = sumo_error_lines(log_path)
    raised = " ".join(str(error).split())
    if raised and raised not in reason:
        reason = f"{reason} ({raised})" if reason else raised
    reason = reason or type(error).__name__
    return ScenarioError(
        f"{scenario.path}: {_field_of(scenario, reason, demand)}: SUMO refused it: {reason}"
    )


def _field_of(scenario, reason, demand):
    """The scenario field SUMO's ``reason`` points at; ``sumo`` when it cannot be told."""
    at = re.search(r"In file '([^']+)' At line/column (\d+)/(\d+)", reason)
    if demand is not None and at and Path(at.group(1)).resolve() == Path(demand).resolve():
        field = _demand_field(scenario, demand, int(at.group(2)), int(at.group(3)))
        if field:
            return field
    files = [
        ("sumo.sumocfg", scenario.sumocfg),
        ("sumo.net", scenario.net),
        *((f"sumo.route_files[{i}]", p) for i, p in enumerate(scenario.route_files)),
        *((f"sumo.additional_files[{i}]", p) for i, p in enumerate(scenario.additional_files)),
    ]
    for field, path in files:
        if path is not None and str(path) in reason:
            return field
    option = re.search(r"option '-*([^']+)'", reason)
    if option:
        names = [option_name(o) for o in scenario.sumo_options]
        if option.group(1) in names:
            return f"sumo.options[{names.index(option.group(1))}]"
        return "sumo.options"
    flow = re.search(r"(?:flow|vehicle|route) '([^']+)'", reason)
    if flow:
        for i, f in enumerate(scenario.flows):
            if flow.group(1).startswith(f"{f.id}."):
                return f"demand.flow[{i}]"
        if scenario.route_files:  # not one of the generated flows: the user's own routes
            return "sumo.route_files"
    attribute = re.search(r"[Aa]ttribute '?(\w+)", reason)
    if attribute:
        for name, attrs in scenario.vtypes.items():
            if attribute.group(1) in attrs:
                return f"vtypes.{name}.{attribute.group(1)}"
    if "vtype" in reason.lower():
        return "vtypes"
    return "sumo"


def _demand_field(scenario, demand, line, column):
    """The field behind the attribute at ``line``/``column`` (1-based) of the route file
    humpsim wrote (one element a line); None if that is not a vType or flow."""
    lines = Path(demand).read_text().splitlines()
    if not 0 < line <= len(lines):
        return None
    try:
        element = ET.fromstring(lines[line - 1].strip())
    except ET.ParseError:
        return None
    before = [m.group(1) for m in re.finditer(r'([\w:]+)="', lines[line - 1][:column])]
    attribute = before[-1] if before else "id"
    if element.tag == "vType":
        return f"vtypes.{element.get('id')}" + ("" if attribute == "id" else f".{attribute}")
    if element.tag == "flow":
        for i, flow in enumerate(scenario.flows):
            if element.get("id", "").startswith(f"{flow.id}."):
                return f"demand.flow[{i}]"
    return None
