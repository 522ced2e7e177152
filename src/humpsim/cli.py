"""The ``humpsim`` command line: argument parsing and printing only.

Every subcommand maps to one library call. Bad input (ValueError, OSError from the library)
becomes one line on stderr and exit code 2, never a traceback.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .ride import DEFAULT_DT_S
from .traffic.humps import DEFAULT_CLEARANCE_M

BASELINE_CACHE = ".humpsim-baselines"
"""The folder beside a run's --out directory where `humpsim run` keeps no-hump baselines."""

if TYPE_CHECKING:  # the subcommands import what they need when they run
    from .profiles import Profile
    from .vehicles import HalfCar, QuarterCar

EXIT_BAD_INPUT = 2

DESCRIPTION = (
    "Speed humps in SUMO traffic simulations: place humps on a network, run a scenario with "
    "drivers who slow down for them, and rate every crossing's ride comfort (ISO 2631) for "
    "cars, vans, buses and trucks; compare hump designs in batch studies. "
    "`humpsim COMMAND --help` describes each command."
)
"""What ``humpsim --help`` opens with: what the tool does, for its users."""


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (usage is one ``--help`` away)."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message}\n")


def _positive(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not np.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be positive, got {text}")
    return value


def _non_negative(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not np.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"must be zero or more, got {text}")
    return value


def _edge_ids_as_values(argv):
    """``place --edges -E3 -E2 E1``: argparse reads ``-E3`` as an unknown option. Every token
    after ``--edges`` up to the next long option (``--...``) or ``-o``/``-h`` is an edge id,
    passed on as ``--edges=ID``; an id that itself starts with ``--`` needs ``--edges=ID``."""
    if "place" not in argv[:1] + [a for a in argv if not a.startswith("-")][:1]:
        return argv
    out, i = [], 0
    while i < len(argv):
        out.append(argv[i])
        if argv[i] == "--edges":
            ids = []
            while i + 1 < len(argv) and not (
                argv[i + 1].startswith("--") or argv[i + 1] in ("-o", "-h")
            ):
                i += 1
                ids.append(argv[i])
            if ids:
                out[-1:] = [f"--edges={edge_id}" for edge_id in ids]
        i += 1
    return out


def _print_json(payload):
    print(json.dumps(payload, indent=2, default=_json_default))


def _json_default(value):
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


def _print_table(frame, float_format="{:.4g}".format):
    print(frame.to_string(index=False, float_format=float_format))


# --- profiles and vehicles as options, shared by ride and later commands -------------------

PROFILE_OPTION_FLAGS = {
    "plateau_m": _positive,
    "ramp_shape": str,
    "fillet_m": _positive,
    "points_csv": str,
    "smoothing": _positive,
    "shape": str,
}


def add_profile_arguments(parser: argparse.ArgumentParser, required: bool = True) -> None:
    """--profile, --height-m, --length-m and every profile option of profiles.PROFILES."""
    from .profiles import PROFILES

    parser.add_argument("--profile", required=required, help=f"one of: {', '.join(PROFILES)}")
    parser.add_argument("--height-m", type=_positive, help="hump height [m]")
    parser.add_argument("--length-m", type=_positive, help="hump length along the road [m]")
    group = parser.add_argument_group("profile options (where the profile has them)")
    group.add_argument("--plateau-m", type=_positive, help="flat-top: plateau length [m]")
    group.add_argument(
        "--ramp-shape", choices=("straight", "sinusoidal"), help="flat-top: ramp shape"
    )
    group.add_argument(
        "--fillet-m",
        type=_positive,
        help="parabolic-filleted: C2 transition length at each end [m]",
    )
    group.add_argument("--points-csv", help="measured: CSV of surveyed offsets x_m, z_m [m]")
    group.add_argument(
        "--smoothing",
        type=_positive,
        help="measured: r.m.s. survey error [m] the spline may leave at the "
        "points (default: through every point)",
    )
    group.add_argument(
        "--shape",
        help="c2-spline: comma-separated offsets z/h of the rising "
        "half (default: the shape optimised for 30 km/h)",
    )


def profile_from_args(args: argparse.Namespace) -> Profile:
    """The profile the arguments describe (make_profile rejects options it lacks)."""
    from .profiles import make_profile

    given = {
        name: getattr(args, name)
        for name in PROFILE_OPTION_FLAGS
        if getattr(args, name, None) is not None
    }
    return make_profile(args.profile, args.height_m, args.length_m, **given)


def add_vehicle_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--vehicle",
        default="passenger",
        help="ride class preset (see `humpsim vehicles`); default passenger",
    )
    add_model_argument(parser)
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a parameter of the chosen model (keys as in "
        "`humpsim vehicles --json`, e.g. driver_seat.seat_hz=4.5); "
        "repeat for more",
    )


def add_model_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--model",
        choices=("half-car", "quarter-car"),
        default=None,
        help="vehicle model kind (default: the ride class's own, half-car "
        "where it has one; quarter-car is the seed paper's)",
    )


def add_driver_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--driver",
        metavar="FILE",
        help="a driver-model file (`humpsim calibrate` writes driver.toml): the drivers "
        "whose speeds are predicted (replaces a scenario's [driver]; default: humpsim's "
        "default model)",
    )


def _driver_model(args):
    """The model of ``--driver FILE``, or None."""
    if args.driver is None:
        return None
    from .formats import load_driver_file

    return load_driver_file(args.driver)


def _vehicle_models(args):
    """The vehicle models of the ride classes ``args.vehicle`` of kind ``args.model``."""
    from .vehicles import get_vehicle

    return [get_vehicle(name, args.model) for name in args.vehicle]


def vehicle_from_args(args: argparse.Namespace) -> QuarterCar | HalfCar:
    from .vehicles import get_vehicle

    overrides = {}
    for item in args.set:
        key, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"--set {item!r}: expected KEY=VALUE")
        overrides[key.strip()] = value.strip()
    return get_vehicle(args.vehicle, args.model, overrides)


# --- subcommands -------------------------------------------------------------------------


def cmd_ride(args: argparse.Namespace) -> None:
    from . import ride

    profile = profile_from_args(args)
    vehicle = vehicle_from_args(args)
    speeds_kmh = np.asarray(args.speed_kmh, dtype=float)
    result = ride.constant_speed(profile, vehicle, speeds_kmh / 3.6, dt_s=args.dt_s)
    rigid_a, rigid_j = ride.rigid_peaks(profile, speeds_kmh / 3.6)
    rows = []
    for i, record in enumerate(result.records()):
        rows.append(
            {
                "speed_kmh": speeds_kmh[i],
                "profile": profile.name,
                "design": profile.describe(),
                "continuity": f"C{profile.continuity}",
                "vehicle": vehicle.name,
                "model": vehicle.kind,
                **record,
                "rigid_peak_accel_ms2": rigid_a[i],
                "rigid_peak_jerk_ms3": rigid_j[i],
            }
        )
    if args.json:
        _print_json(rows[0] if len(rows) == 1 else rows)
        return
    import pandas as pd

    print(
        f"{profile.describe()} (C{profile.continuity}), vehicle {vehicle.name} "
        f"({vehicle.kind}); ISO 2631 window from the leading edge to "
        f"{result.window_s[0] - result.crossing_time_s[0]:.2f} s after the last axle left "
        "the hump"
    )
    frame = pd.DataFrame(rows)
    per_output = [
        "peak_accel_g",
        "peak_upward_accel_g",
        "peak_weighted_accel_g",
        "peak_jerk_ms3",
        "wk_rms_ms2",
        "vdv_ms175",
    ]
    for occupant in result.occupants:
        rated = " (rated)" if occupant in result.rated else ""
        print(f"\n{occupant}{rated}:")
        table = frame[["speed_kmh", *(f"{occupant}_{m}" for m in per_output)]]
        prefix = f"{occupant}_"
        _print_table(table.rename(columns=lambda c, prefix=prefix: c.removeprefix(prefix)))
    print("\naxles:")
    _print_table(
        frame[
            [
                "speed_kmh",
                *(
                    f"{a}_{m}"
                    for a in result.axles
                    for m in ("suspension_travel_m", "wheel_lift_off")
                ),
            ]
        ]
    )
    print(
        "\nrigid follower: "
        + ", ".join(f"{v:g} km/h {a:.3g} m/s^2" for v, a in zip(speeds_kmh, rigid_a))
    )


def cmd_comfort(args: argparse.Namespace) -> None:
    import pandas as pd

    from . import comfort

    path = Path(args.record)
    try:
        # A blank line in a one-column record is a missing sample, not nothing: keep it
        frame = pd.read_csv(path, skip_blank_lines=False)
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as error:
        reason = str(error).strip().splitlines()[0]  # pandas' messages run over several lines
        raise ValueError(f"{path}: cannot read as CSV ({reason})") from None
    column = args.column
    if column is None:
        if len(frame.columns) != 1:
            raise ValueError(
                f"{path}: {len(frame.columns)} columns "
                f"({', '.join(map(str, frame.columns))}); choose one with --column"
            )
        column = frame.columns[0]
    if column not in frame.columns:
        raise ValueError(
            f"{path}: no column {column!r} (columns: {', '.join(map(str, frame.columns))})"
        )
    values = pd.to_numeric(frame[column], errors="coerce").to_numpy(dtype=float)
    bad = ~np.isfinite(values)  # text, empty cells, nan and inf
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"{path}: column {column!r}, data row {row + 1}: not a finite "
            f"number: {str(frame[column].iloc[row])!r}"
        )
    accel = values
    if accel.size < 2:
        raise ValueError(f"{path}: column {column!r} has fewer than 2 samples")
    if comfort.weighting_samples(accel.size, args.fs) > comfort.MAX_WEIGHTING_SAMPLES:
        raise ValueError(
            f"argument --fs: {args.fs:g} Hz with {accel.size} samples needs "
            f"{comfort.weighting_samples(accel.size, args.fs):.3g} samples to "
            f"weight, more than {comfort.MAX_WEIGHTING_SAMPLES:.0e}: is it in Hz?"
        )
    if not args.keep_offset:
        # A filter at rest sees a static offset (gravity in a phone record) as a step.
        accel = accel - accel.mean()
    dt = 1.0 / args.fs
    metrics = comfort.iso2631_metrics(comfort.weight_record(accel, args.fs), dt)
    result = {
        "record": str(path),
        "column": str(column),
        "fs_hz": args.fs,
        "duration_s": accel.size * dt,
        "offset_removed": not args.keep_offset,
        "peak_accel_ms2": float(np.max(np.abs(accel))),
        **metrics,
        "comfort_band": comfort.comfort_band(metrics["wk_rms_ms2"]),
    }
    if args.json:
        _print_json(result)
        return
    for key, value in result.items():
        print(f"{key:>24}  {value:.4g}" if isinstance(value, float) else f"{key:>24}  {value}")


def cmd_paper(args: argparse.Namespace) -> None:
    from . import paper

    written = paper.write_outputs(args.out)
    tables = paper.reproduce_tables()
    print(
        "Seed paper Tables 1-2: printed vs humpsim (exact) vs the paper's method "
        "(forward Euler, 0.5 ms)"
    )
    view = tables[
        [
            "table",
            "height_m",
            "length_m",
            "speed_kmh",
            "paper_accel_ms2",
            "humpsim_accel_ms2",
            "paper_method_accel_ms2",
            "accel_rel_diff",
            "paper_jerk_ms3",
            "humpsim_jerk_ms3",
            "jerk_rel_diff",
        ]
    ]
    _print_table(view, float_format="{:.4g}".format)
    comparison, _ = paper.profile_comparison()
    print("\nEqual size (0.10 m x 4 m), C0 parabola versus smooth profiles:")
    _print_table(
        comparison[
            ["profile", "continuity", "speed_kmh", "peak_accel_ms2", "peak_jerk_ms3", "vdv_ms175"]
        ]
    )
    print("\nwritten: " + ", ".join(str(p) for p in written))


def cmd_vehicles(args: argparse.Namespace) -> None:
    from .vehicles import RIDE_CLASSES, flat_parameters

    rows = []
    for ride_class, presets in RIDE_CLASSES.items():
        for kind, vehicle in presets.items():
            modes = vehicle.state_space().modes()
            rows.append(
                {
                    "class": ride_class,
                    "model": kind,
                    "parameters": flat_parameters(vehicle),
                    "occupant_outputs": list(vehicle.state_space().occupants),
                    "rated_outputs": list(vehicle.state_space().rated),
                    "modes_hz": [round(f, 3) for f, _ in modes],
                    "mode_damping_ratios": [round(z, 3) for _, z in modes],
                    "source": vehicle.source,
                }
            )
    if args.json:
        _print_json(rows)
        return
    for row in rows:
        print(
            f"{row['class']} ({row['model']}): outputs {', '.join(row['occupant_outputs'])}; "
            f"rated {', '.join(row['rated_outputs'])}; modes "
            + ", ".join(f"{f:.2f} Hz" for f in row["modes_hz"])
        )
        print(
            "    "
            + ", ".join(
                f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}"
                for k, v in row["parameters"].items()
            )
        )
        print(f"    source: {row['source']}")


def _street_filter(args):
    """The street selection of ``place``'s options, or None for a chain given by --edges."""
    from .traffic import streets

    chosen = {
        "--edges-file": args.edges_file,
        "--street": args.street,
        "--road-type": args.road_type,
        "--max-speed-kmh": args.max_speed_kmh,
        "--max-lanes": args.max_lanes,
        "--zone-poly": args.zone_poly,
        "--bbox": args.bbox,
    }
    given = [flag for flag, value in chosen.items() if value is not None]
    if args.edges is not None:
        if given:
            raise ValueError(
                f"--edges gives the chain itself; it cannot be combined with {', '.join(given)}"
            )
        return None, []
    if not given:
        raise ValueError(
            "choose the streets: --edges (a chain in driving order), or any of "
            "--edges-file, --street, --road-type, --max-speed-kmh, --max-lanes, "
            "--zone-poly, --bbox"
        )
    if args.zone_poly is not None and args.bbox is not None:
        raise ValueError("give either --zone-poly or --bbox, not both")
    notes, edge_ids, zone = [], None, None
    if args.edges_file is not None:
        edge_ids, notes = streets.read_edge_list(args.edges_file)
    if args.bbox is not None:
        zone = streets.bbox_polygon(args.bbox)
    selection = streets.StreetFilter(
        streets=tuple(args.street or ()),
        road_types=tuple(args.road_type or ()),
        max_speed_kmh=args.max_speed_kmh,
        max_lanes=args.max_lanes,
        zone=zone,
        edge_ids=None if edge_ids is None else tuple(edge_ids),
    )
    return selection, notes


def cmd_place(args: argparse.Namespace) -> None:
    from .traffic import streets

    selection, notes = _street_filter(args)
    edges = None if args.edges is None else [i for text in args.edges for i in text.split()]
    report = streets.place_command(
        args.net,
        args.output,
        profile_from_args(args),
        edges=edges,
        selection=selection,
        spacing_m=args.spacing_m,
        target_v85_kmh=args.target_v85_kmh,
        offset_m=args.offset_m,
        both_directions=args.both_directions,
        clearance_m=args.clearance_m,
        id_prefix=args.id_prefix,
        zone_poly=args.zone_poly,
        bus_stop_files=args.bus_stops or (),
        bus_route_files=args.bus_routes or (),
        avoid_bus_routes=args.avoid_bus_routes,
        model=_driver_model(args),
    )
    notes += list(report.notes)
    for note in notes:
        print(f"note: {note}", file=sys.stderr)
    rows = [row.record() for row in report.rows]
    if args.json:
        _print_json(
            {
                "output": args.output,
                "humps": [
                    {
                        "id": h.id,
                        "edge": h.edge_id,
                        "lane": h.lane_id,
                        "pos_m": h.pos_m,
                        "design": h.design,
                    }
                    for h in report.humps
                ],
                "streets": rows,
                "notes": notes,
            }
        )
        return
    import pandas as pd

    table = pd.DataFrame(rows)
    table["edges"] = table["edges"].map(len)
    if args.target_v85_kmh is None:
        table = table.drop(columns="v85_between_kmh")
    print(table.to_string(index=False, float_format="{:.1f}".format, na_rep="-"))
    placed = [h for h in report.humps if h.reverse_of is None]
    reverse = len(report.humps) - len(placed)
    print(
        f"{len(placed)} humps"
        + (f" (+{reverse} for the opposite direction)" if reverse else "")
        + f" written to {args.output}, on {len(rows)} street direction(s)"
    )
    if args.target_v85_kmh is not None:
        print(
            f"spacing chosen per street for a predicted V85 of {args.target_v85_kmh:g} km/h "
            f"midway between humps (driver model, passenger cars)"
        )


def cmd_check(args: argparse.Namespace) -> None:
    import pandas as pd

    from .traffic import humps
    from .traffic.scenario import utf8_file

    rows = humps.check_command(args.net, [utf8_file(path) for path in args.humps])
    if args.json:
        _print_json(rows)
        return
    _print_table(pd.DataFrame(rows)) if rows else print("no speed_hump POIs in the file")
    print(f"{', '.join(args.humps)}: {len(rows)} humps, valid against {args.net}")


def cmd_run(args: argparse.Namespace) -> None:
    from .traffic.run import run_scenario

    cache = (
        None
        if args.no_baseline_cache
        else (args.baseline_cache or Path(args.out).parent / BASELINE_CACHE)
    )
    scenario = args.scenario
    if args.driver is not None:
        import dataclasses

        from .traffic.scenario import load_scenario

        scenario = dataclasses.replace(load_scenario(scenario), driver=_driver_model(args))
    result = run_scenario(
        scenario,
        args.out,
        progress=not args.quiet,
        use_traci=args.traci,
        overwrite=args.overwrite,
        plots=not args.no_plots,
        vehicle_model=args.model,
        baseline_cache=cache,
    )
    if args.json:
        _print_json(
            {
                "out": str(result.out_dir),
                "crossings": result.metadata["crossings"],
                "humps": result.metadata["humps"],
                "left_out": result.metadata["left_out"],
                "excluded": result.metadata["excluded"],
                "by_design": result.by_design.to_dict("records"),
                "network": result.metadata["network"],
            }
        )
        return
    from .traffic.run import describe_hump_counts

    print(f"{result.metadata['crossings']} crossings evaluated; results in {result.out_dir}")
    print(describe_hump_counts(result.metadata["humps"]))
    excluded = result.metadata["excluded"]["humps"]
    print("left out (vehicle-hump pairs): " + ", ".join(f"{k} {v}" for k, v in excluded.items()))
    if result.metadata["routing"] is not None:
        from .traffic.routing import describe

        print(describe(result.metadata["routing"]))
    columns = [
        "crossings",
        "mean_crossing_speed_kmh",
        "v85_crossing_speed_kmh",
        "mean_speed_reduction_kmh",
        "mean_rated_peak_accel_g",
    ] + [c for c in result.by_class.columns if c.startswith("exceedance_rate_")]
    print("\nper ride class:")
    _print_table(result.by_class[["ride_class", *columns]])
    from .comfort import Threshold
    from .traffic.run import threshold_notes

    thresholds = result.metadata["resolved"]["thresholds"].values()
    notes = threshold_notes(map(Threshold.from_record, thresholds), result.by_class.ride_class)
    if notes:
        print("exceedance_rate_<threshold>: the share of crossings above it")
    for note in notes:
        print(f"  {note}")
    print("\nper design:")
    by_design = result.by_design.set_index("design").T
    by_design.columns.name = None
    print(by_design.to_string(float_format="{:.4g}".format))
    _print_network(result.metadata["network"])
    for note in result.metadata["left_out"]:
        print(f"note: {note}")


def _print_network(network: dict) -> None:
    """A few lines on the whole network: totals of both runs and what left the humped edges."""
    import pandas as pd

    totals, moved = network["totals"], network["diversion"]
    rows = {
        "vehicle-km": "vehicle_km",
        "vehicle-h": "vehicle_h",
        "mean speed [km/h]": "speed_kmh",
        "CO2 [kg]": "co2_kg",
        "fuel [kg]": "fuel_kg",
        "NOx [kg]": "nox_kg",
        "PMx [kg]": "pmx_kg",
        "CO2 per vehicle-km [g]": "co2_g_per_vkm",
    }
    table = pd.DataFrame(
        {
            run: [totals[run][key] for key in rows.values()]
            for run in ("baseline", "humps", "change")
        },
        index=list(rows),
    )
    print("\nnetwork (sumo edge data; network_*.csv):")
    print(table.to_string(float_format="{:.4g}".format, na_rep="-"))
    share = moved["share_left_humped_streets"]
    # Edge counts, not routes: a vehicle still on its way at the end counts on the edges it
    # reached only, so a change here is not by itself traffic that took another route
    # (that is the route choice line's, from the routes driven).
    print(
        f"humped edges: {moved['humped_baseline_vehicles']} -> {moved['humped_vehicles']} "
        "vehicles counted"
        + ("" if share is None else f" ({-100 * share:+.1f} %)")
        + f"; {moved['edges_gaining_vehicles']} other edges gained "
        f"{moved['vehicles_gained_elsewhere']} vehicles"
    )


def cmd_calibrate(args: argparse.Namespace) -> None:
    from .calibrate import calibrate
    from .calibrate.outputs import parameter_rows, survey_rows, to_json, write_outputs
    from .result_dirs import check_result_dir

    out_dir = Path(args.out)
    check_result_dir(out_dir, args.overwrite)  # before the fit, not after its minutes
    bars = []  # made at the first resample: input errors come before it, on a line of their own

    def progress(done, total):
        if not bars:
            from tqdm import tqdm

            bars.append(tqdm(total=total, desc="bootstrap", unit="fit", leave=False))
        bars[0].update(done - bars[0].n)

    try:
        result = calibrate(args.site, progress=None if args.quiet or args.json else progress)
    finally:
        for bar in bars:
            bar.close()
    written = write_outputs(result, out_dir, overwrite=args.overwrite)
    if args.json:
        _print_json(to_json(result) | {"out": str(written)})
        return
    import pandas as pd

    print(f"{result.name}: driver model {result.base_model_name!r} calibrated")
    _print_table(
        pd.DataFrame(parameter_rows(result), columns=["parameter", "value", "interval", "status"])
    )
    print()
    _print_table(
        pd.DataFrame(
            survey_rows(result),
            columns=["survey", "where", "n", "observed V50/V85", "predicted V50/V85", "role"],
        )
    )
    for warning in result.warnings:
        print(f"warning: {warning}")
    print(
        f"wrote {written / 'driver.toml'} (use: --driver {written / 'driver.toml'}), "
        f"{written / 'report.md'}"
    )


def cmd_study(args: argparse.Namespace) -> int:
    from .study.study import run_study

    outcome = run_study(
        args.study,
        args.out,
        workers=args.workers,
        dask_address=args.dask,
        progress=not args.quiet,
        retry_failed=not args.keep_failed,
        driver_file=args.driver,
    )
    report = outcome.out_dir / "report" / "report.html"
    kept = len(outcome.kept_failed)
    print(
        f"{len(outcome.done)} runs done, {len(outcome.skipped) - kept} already complete, "
        f"{len(outcome.failed)} failed"
        + (f", {kept} failed before and kept (--keep-failed)" if kept else "")
        + (f", {len(outcome.interrupted)} interrupted" if outcome.interrupted else "")
        + f"; report: {report}"
    )
    rows = outcome.replications
    if rows and rows[0]["measure"] is not None:
        taken = [row["runs"] for row in rows]
        open_ = [row for row in rows if row["status"] != "converged"]
        print(
            f"replications: {len(rows) - len(open_)} of {len(rows)} configurations within "
            f"the precision asked for, {min(taken)} to {max(taken)} runs each"
        )
        for row in open_:
            label = ", ".join(str(row[name]) for name in ("design", "placement", "demand"))
            print(f"  {label}: {row['status']} after {row['runs']} runs")
    for failure in outcome.failed + outcome.kept_failed:
        print(f"failed run {failure['key']}: {failure['error']}", file=sys.stderr)
    for stopped in outcome.interrupted:
        print(f"interrupted run {stopped['key']} (rerun to resume)", file=sys.stderr)
    return 1 if outcome.failed or outcome.kept_failed or outcome.interrupted else 0


def cmd_report(args: argparse.Namespace) -> None:
    from .study.report import write_report

    if not (Path(args.dir) / "study.json").is_file():
        raise ValueError(f"{args.dir}: not a study directory (no study.json)")
    print(f"report: {write_report(args.dir)}")


def cmd_design(args: argparse.Namespace) -> None:
    from . import design

    families = design.design_families(plateau_m=args.plateau_m, shape=args.shape)
    if args.family:
        known = {f.label: f for f in families}
        unknown = [name for name in args.family if name not in known]
        if unknown:
            raise ValueError(f"unknown family {unknown[0]!r}; known: {', '.join(known)}")
        families = tuple(known[name] for name in args.family)
    designs = design.inverse_design(
        args.target_speed_kmh,
        args.limit_g,
        height_m=args.height_m,
        length_m=args.length_m,
        vehicles=_vehicle_models(args),
        families=families,
        driver_model=_driver_model(args),
    )
    steps = design.DISCRIMINATION_STEPS_KMH
    search = design.LENGTH_SEARCH_M if args.height_m is not None else design.HEIGHT_SEARCH_M
    if args.json:
        _print_json(
            {
                "target_speed_kmh": args.target_speed_kmh,
                "limit_g": args.limit_g,
                "height_m": args.height_m,
                "length_m": args.length_m,
                "solved_for": "length_m" if args.height_m is not None else "height_m",
                "search_range_m": list(search),
                "discrimination_steps_kmh": list(steps),
                "designs": [d.record() for d in designs],
            }
        )
        return
    frame = design.designs_to_pandas(designs)
    solved = "length_m" if args.height_m is not None else "height_m"
    given = (
        f"height {args.height_m} m" if args.height_m is not None else f"length {args.length_m} m"
    )
    print(
        f"{'Minimum length' if solved == 'length_m' else 'Maximum height'} for peak "
        f"acceleration at the rated occupants <= {args.limit_g} g at "
        f"{args.target_speed_kmh:g} km/h, {given} "
        f"(searched {search[0]}-{search[1]} m); discomfort at +{steps[0]:g} and "
        f"+{steps[1]:g} km/h; V85 of cars and buses (driver model, 50 km/h street)"
    )
    columns = {
        "family": "family",
        "ride_class": "class",
        solved: solved,
        "status": "status",
        "peak_accel_g": "a_g",
        f"peak_accel_g_plus{steps[0]:g}": f"a+{steps[0]:g}",
        f"peak_accel_g_plus{steps[1]:g}": f"a+{steps[1]:g}",
        "vdv_ms175": "vdv",
        f"vdv_ms175_plus{steps[0]:g}": f"vdv+{steps[0]:g}",
        f"vdv_ms175_plus{steps[1]:g}": f"vdv+{steps[1]:g}",
        "peak_jerk_ms3": "jerk",
        "v85_cars_kmh": "v85_cars",
        "v85_buses_kmh": "v85_buses",
    }
    table = frame.reindex(columns=list(columns)).rename(columns=columns)
    _print_table(table, float_format="{:.3f}".format)
    print(
        "a: peak |vertical acceleration| at the rated occupants (a car's driver's seat, a "
        "bus's passengers; the quarter car's body) [g], as the brrc_0.5g threshold; vdv "
        "[m/s^1.75]; jerk: peak at the target speed [m/s^3]; V85 [km/h]"
    )
    for note in frame.loc[frame.note.astype(bool), ["family", "ride_class", "note"]].itertuples():
        print(f"note: {note.family}, {note.ride_class}: {note.note}")


def cmd_optimise(args: argparse.Namespace) -> None:
    from . import design

    objective = design.Objective(
        accel_weight=args.accel_weight,
        jerk_weight=args.jerk_weight,
        reference=args.reference,
        deterrence_classes=(tuple(args.deterrence_class) if args.deterrence_class else None),
    )
    result = design.optimise_shape(
        args.height_m,
        args.length_m,
        args.target_speed_kmh,
        vehicles=_vehicle_models(args),
        objective=objective,
        n_offsets=args.offsets,
        seed=args.seed,
        popsize=args.popsize,
        maxiter=args.maxiter,
    )
    written = design.write_optimisation_outputs(result, args.out, args.interval_m)
    if args.json:
        _print_json(result.to_dict() | {"written": [str(p) for p in written]})
        return
    print(f"{result.profile.describe()}  (C2, z/h at equally spaced points of the rising half)")
    print(
        f"objective J = {result.objective:.4f}; parabola 1, sinusoidal "
        f"{result.objectives['sinusoidal']:.4f} (largest weighted fraction of the parabola's "
        f"peak acceleration or jerk at {args.target_speed_kmh:g} km/h, any class)"
    )
    print(
        "deterrence margins vs the "
        + args.reference
        + " hump: "
        + ", ".join(f"{k} +{s:g} km/h {m:+.1%}" for (k, s), m in result.margins.items())
    )
    view = result.metrics.pivot_table(
        index=["ride_class", "design"],
        columns="speed_kmh",
        values=["peak_accel_g", "peak_jerk_ms3", "vdv_ms175"],
        sort=False,
    )
    view.columns = [f"{name}@{speed:g}" for name, speed in view.columns]
    print(view.reset_index().to_string(index=False, float_format="{:.3f}".format))
    print(
        "V85 under the driver model [km/h]: "
        + "; ".join(
            f"{name} cars {v['cars']:.1f}, buses {v['buses']:.1f}"
            for name, v in result.v85_kmh.items()
        )
    )
    print("written: " + ", ".join(str(p) for p in written))


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = _Parser(prog="humpsim", description=DESCRIPTION)
    parser.add_argument("--version", action="version", version=f"humpsim {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    p = sub.add_parser(
        "ride", help="a vehicle's and its occupants' response to one hump at constant speeds"
    )
    add_profile_arguments(p)
    p.add_argument(
        "--speed-kmh", type=_positive, nargs="+", required=True, help="crossing speed(s) [km/h]"
    )
    add_vehicle_arguments(p)
    p.add_argument(
        "--dt-s",
        type=_positive,
        default=DEFAULT_DT_S,
        help=f"solver sample interval [s] (default {DEFAULT_DT_S})",
    )
    p.add_argument("--json", action="store_true", help="JSON for machines")
    p.set_defaults(func=cmd_ride)

    p = sub.add_parser("comfort", help="ISO 2631 quantities of a measured acceleration record")
    p.add_argument("record", help="CSV with a column of vertical acceleration [m/s^2]")
    p.add_argument("--fs", type=_positive, required=True, help="sampling rate [Hz]")
    p.add_argument("--column", help="column name (default: the only column)")
    p.add_argument(
        "--keep-offset",
        action="store_true",
        help="do not subtract the record's mean (e.g. gravity) before weighting",
    )
    p.add_argument("--json", action="store_true", help="JSON for machines")
    p.set_defaults(func=cmd_comfort)

    p = sub.add_parser("paper", help="the seed paper's tables recomputed, CSV and plot")
    p.add_argument("--out", default="out/paper", help="output directory (default out/paper)")
    p.set_defaults(func=cmd_paper)

    p = sub.add_parser(
        "place", help="write a hump file along a chain of edges or the streets of an area"
    )
    p.add_argument("--net", required=True, help="SUMO network (.net.xml)")
    which = p.add_argument_group(
        "which streets",
        "either --edges (one chain, in driving order) or a selection (every "
        "criterion given must hold); edge ids starting with '-' are fine after --edges",
    )
    which.add_argument(
        "--edges",
        nargs="+",
        action="extend",
        metavar="ID",
        help="edge ids in driving order, separated by spaces; ids starting "
        "with '-' are fine (--edges -E3 -E2)",
    )
    which.add_argument(
        "--edges-file",
        metavar="FILE",
        help="only these edges: one id per line, or a netedit selection file "
        "(edge:ID lines; other objects are ignored)",
    )
    which.add_argument(
        "--street",
        action="append",
        metavar="NAME",
        help="street name (the edges' name attribute); repeat for several",
    )
    which.add_argument(
        "--road-type",
        action="append",
        metavar="TYPE",
        help="edge type, e.g. highway.residential; repeat for several",
    )
    which.add_argument("--max-speed-kmh", type=_positive, help="speed limit at most [km/h]")
    which.add_argument(
        "--max-lanes",
        type=_positive_int,
        help="at most this many carriageway lanes (sidewalks not counted)",
    )
    which.add_argument(
        "--zone-poly",
        metavar="FILE[:ID]",
        help="only edges wholly inside this polygon of a SUMO additional file",
    )
    which.add_argument(
        "--bbox",
        metavar="XMIN,YMIN,XMAX,YMAX",
        help="only edges wholly inside this box [m, network coordinates]",
    )
    spacing = p.add_mutually_exclusive_group(required=True)
    spacing.add_argument(
        "--spacing-m", type=_positive, help="distance between humps along each chain [m]"
    )
    spacing.add_argument(
        "--target-v85-kmh",
        type=_positive,
        help="choose the spacing whose predicted V85 midway between humps is "
        "this [km/h] (driver model, each street's speed limit)",
    )
    p.add_argument(
        "--offset-m",
        type=_non_negative,
        default=None,
        help="distance of the first hump from the chain start [m] (default half a spacing)",
    )
    p.add_argument(
        "--clearance-m",
        type=_non_negative,
        default=DEFAULT_CLEARANCE_M,
        help=f"keep humps this far from junctions, pedestrian crossings and bus "
        f"stops [m] (default {DEFAULT_CLEARANCE_M:g}, see docs/placement.md)",
    )
    p.add_argument(
        "--both-directions",
        action="store_true",
        help="with --edges: each hump also serves the opposite-direction edge; "
        "with a selection: add the opposite edges of the selected ones",
    )
    p.add_argument(
        "--bus-stops",
        action="append",
        metavar="FILE",
        help="additional file with busStop elements to keep clear of",
    )
    p.add_argument(
        "--bus-routes",
        action="append",
        metavar="FILE",
        help="route file whose routes are bus routes (for --avoid-bus-routes)",
    )
    p.add_argument(
        "--avoid-bus-routes",
        action="store_true",
        help="leave out edges with a bus lane, a bus stop or on a bus route, both directions",
    )
    p.add_argument(
        "--id-prefix",
        default="h",
        help="hump ids are PREFIX1, PREFIX2, ... (default h); must not end in a "
        "digit, so files with different prefixes load together",
    )
    add_profile_arguments(p)
    p.add_argument("-o", "--output", required=True, help="hump file to write (.add.xml)")
    p.add_argument("--json", action="store_true", help="JSON for machines")
    add_driver_argument(p)
    p.set_defaults(func=cmd_place)

    p = sub.add_parser("check", help="validate hump files against a network")
    p.add_argument("--net", required=True, help="SUMO network (.net.xml)")
    p.add_argument(
        "humps", nargs="+", help="hump file(s) (.add.xml); several are checked as loaded together"
    )
    p.add_argument("--json", action="store_true", help="JSON for machines")
    p.set_defaults(func=cmd_check)

    p = sub.add_parser("run", help="run a scenario: baseline, hump run, ride evaluation")
    p.add_argument("scenario", help="scenario file (.toml)")
    p.add_argument("--out", required=True, help="result directory")
    p.add_argument(
        "--overwrite",
        action="store_true",
        help="replace an existing result directory (only once the run completes)",
    )
    p.add_argument(
        "--traci",
        action="store_true",
        help="drive SUMO over TraCI instead of libsumo (slower fallback)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--no-plots",
        action="store_true",
        help="skip the plots (a few seconds per run); the tables are written",
    )
    cache = p.add_mutually_exclusive_group()
    cache.add_argument(
        "--baseline-cache",
        metavar="DIR",
        type=Path,
        help="where no-hump baselines are kept and reused by content (default: "
        f"{BASELINE_CACHE} beside the --out directory)",
    )
    cache.add_argument(
        "--no-baseline-cache",
        action="store_true",
        help="simulate the baseline afresh and keep no copy",
    )
    add_model_argument(p)
    add_driver_argument(p)
    p.add_argument("--json", action="store_true", help="JSON summary for machines")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("study", help="run a batch study (designs x placements x demand x seeds)")
    p.add_argument("study", help="study file (.toml)")
    p.add_argument("--out", required=True, help="study directory (rerun to resume)")
    p.add_argument(
        "--workers", type=int, default=None, help="local worker processes (default: all cores)"
    )
    p.add_argument(
        "--dask",
        metavar="ADDRESS",
        help="run on a Dask cluster at ADDRESS ('local' starts a LocalCluster); "
        "needs pip install 'humpsim[cluster]'",
    )
    p.add_argument(
        "--keep-failed", action="store_true", help="do not retry runs that failed before"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    add_driver_argument(p)
    p.set_defaults(func=cmd_study)

    p = sub.add_parser(
        "calibrate",
        help="fit the driver model to your own spot-speed surveys (docs/calibration.md)",
    )
    p.add_argument("site", help="site file (.toml): streets, humps, surveys")
    p.add_argument("--out", required=True, help="result directory (driver.toml, report.md)")
    p.add_argument(
        "--overwrite", action="store_true", help="replace an existing calibration directory"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="JSON summary for machines")
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("report", help="(re)write the comparison report of a study directory")
    p.add_argument("dir", help="study directory")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser(
        "design",
        help="minimum length (or maximum height) per profile family "
        "for a target speed and comfort limit",
    )
    p.add_argument(
        "--target-speed-kmh",
        type=_positive,
        required=True,
        help="design (target) crossing speed [km/h]",
    )
    p.add_argument(
        "--limit-g",
        type=_positive,
        required=True,
        help="limit on the peak acceleration at the rated occupants [g]: 0.5 is the BRRC's "
        "printed value (the brrc_0.5g threshold); this model gives 0.44 g at a car's "
        "driver's seat on the BRRC reference hump at 30 km/h (a study ranking's default "
        "limit)",
    )
    size = p.add_mutually_exclusive_group(required=True)
    size.add_argument("--height-m", type=_positive, help="hump height [m]: find the minimum length")
    size.add_argument("--length-m", type=_positive, help="hump length [m]: find the maximum height")
    add_model_argument(p)
    p.add_argument(
        "--vehicle",
        nargs="+",
        default=["passenger", "bus"],
        help="ride classes to size for (see `humpsim vehicles`); default passenger bus",
    )
    p.add_argument(
        "--family",
        nargs="+",
        help="only these families (default: all; e.g. parabolic 'flat-top straight')",
    )
    p.add_argument(
        "--plateau-m",
        type=_positive,
        default=2.0,
        help="plateau of the flat-top families [m] (default 2.0)",
    )
    p.add_argument("--shape", help="offsets of the c2-spline family (default: its default shape)")
    add_driver_argument(p)
    p.add_argument("--json", action="store_true", help="JSON for machines")
    p.set_defaults(func=cmd_design)

    p = sub.add_parser("optimise", help="optimise a curvature-continuous (c2-spline) hump shape")
    p.add_argument("--height-m", type=_positive, required=True, help="hump height [m]")
    p.add_argument("--length-m", type=_positive, required=True, help="hump length [m]")
    p.add_argument(
        "--target-speed-kmh", type=_positive, required=True, help="design crossing speed [km/h]"
    )
    add_model_argument(p)
    p.add_argument(
        "--vehicle",
        nargs="+",
        default=["passenger", "bus"],
        help="ride classes optimised at once (default passenger bus)",
    )
    p.add_argument(
        "--reference",
        choices=("sinusoidal", "parabolic"),
        default="sinusoidal",
        help="design whose discomfort at +10 and +20 km/h must be kept (default sinusoidal)",
    )
    p.add_argument(
        "--deterrence-class",
        nargs="+",
        help="classes the deterrence constraint applies to (default: all optimised)",
    )
    p.add_argument(
        "--accel-weight",
        type=_positive,
        default=1.0,
        help="weight of peak acceleration in the objective (default 1)",
    )
    p.add_argument(
        "--jerk-weight",
        type=_positive,
        default=1.0,
        help="weight of peak jerk in the objective (default 1)",
    )
    p.add_argument(
        "--offsets", type=int, default=4, help="number of shape offsets optimised (default 4)"
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the global search (default 0)")
    p.add_argument(
        "--popsize",
        type=int,
        default=10,
        help="population per offset of the global search (default 10)",
    )
    p.add_argument(
        "--maxiter", type=int, default=40, help="generations of the global search (default 40)"
    )
    p.add_argument(
        "--interval-m",
        type=_positive,
        default=0.25,
        help="spacing of the construction offsets [m] (default 0.25)",
    )
    p.add_argument("--out", default="out/optimise", help="output directory (default out/optimise)")
    p.add_argument("--json", action="store_true", help="JSON for machines")
    p.set_defaults(func=cmd_optimise)

    p = sub.add_parser(
        "vehicles", help="the vehicle model presets per ride class, their parameters and sources"
    )
    p.add_argument("--json", action="store_true", help="JSON for machines")
    p.set_defaults(func=cmd_vehicles)
    return parser


_AFTER_INTERRUPT = {
    "run": "nothing was written to --out (a result already there is kept as it was)",
    "study": "finished runs are kept: the same command resumes the study",
}
"""What an interrupted command left, by command (the others: nothing to say)."""


def main(argv: list[str] | None = None) -> int:
    """Run the command of ``argv`` (default the process's own arguments) and return its exit
    code; bad input is one line on stderr and :data:`EXIT_BAD_INPUT`."""
    ends_process = argv is None  # the console script, `python -m humpsim.cli`
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(_edge_ids_as_values(argv))
    if ends_process:
        _freeze_garbage_collection()
    try:
        return args.func(args) or 0
    except BrokenPipeError:
        # The reader went away (`humpsim ... | head`): not an input error. Point stdout at
        # devnull so that the interpreter's final flush does not fail again (Python docs,
        # "Note on SIGPIPE").
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141  # 128 + SIGPIPE, as a shell reports a command killed by a broken pipe
    except (ValueError, OSError) as error:
        print(f"humpsim {args.command}: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        left = _AFTER_INTERRUPT.get(args.command)
        print(
            f"humpsim {args.command}: interrupted" + (f"; {left}" if left else ""), file=sys.stderr
        )
        return 130
    finally:
        if ends_process:
            _freeze_garbage_collection()


def _freeze_garbage_collection():
    """Keep what the process holds now (the modules imported, at the end everything) out of
    Python's cyclic garbage collector's full passes (``gc.freeze``): those objects live until
    the process ends, and scanning them, during a command and in the passes of the
    interpreter's exit, costs a ``humpsim run`` 0.15-0.3 CPU-s. Objects are still freed when
    their last reference goes, and ``atexit`` handlers still run; garbage cycles among them
    are left to the system at the process's end, unfinalized (humpsim closes its files and
    SUMO itself). For the process's own command only, not for a caller of :func:`main` that
    goes on."""
    import gc

    gc.freeze()


if __name__ == "__main__":
    sys.exit(main())
