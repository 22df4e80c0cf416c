"""``armposture swivel``: swivel and joint angles of a wrist trajectory by a criterion.

The help text (:data:`DESCRIPTION`) gives the input and output columns; rows are
named in errors by their 1-based data row.
"""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING, Any

from ._common import (
    add_arm_options,
    add_subcommand,
    at_data_row,
    errors_at_data_row,
    finite_number,
    positive_number,
    read_failure,
)

if TYPE_CHECKING:
    from ..criteria import StreamSample, SwivelStream
    from ..kinematics import Arm


DESCRIPTION = """\
The swivel angle and the seven joint angles of the EXO-UL7 arm along a wrist
trajectory, by Criterion I (manipulability toward the mouth, eq 99), Criterion
II (minimum joint work per step, eqs 100-103) or their weighted combination.

Input (INPUT.csv, or - for standard input): a CSV file with a header and the
columns time,wrist_x,wrist_y,wrist_z [s, m], in the arm's base frame (origin at
the shoulder centre, x right, y forward, z up, in metres), time strictly
increasing (uniform for Criterion II). Optional
shoulder_x,shoulder_y,shoulder_z: the wrist is then taken relative to that
shoulder (laboratory coordinates with the base frame's orientation). Optional
elbow_x,elbow_y,elbow_z (with the shoulder columns): the measured swivel angle
of the first row starts Criterion II, and --fit-weight fits the combined weight
to the measured swivel angles. Rows are numbered in messages as a spreadsheet
shows them: data row 1 is the first row below the header.

Output (OUTPUT.csv, or - for standard output): one row per input row, the
columns
  time          [s], as read
  swivel_rad    the swivel angle [rad]
  q1 ... q7     the joint angles [rad], every posture inside the joint limits
  moved         1 where the swivel angle was moved to the exact nearest feasible
                one (--on-infeasible nearest, the default), else 0
  wrist_moved   1 where the wrist was out of reach and moved onto the reachable
                shell (--on-unreachable nearest), else 0
  singular      1 where Criterion I or the swivel angle is undefined (the angle
                is held from the previous row), else 0
written atomically; the counts and a one-line summary go to standard error.
Parameters (mouth target, elbow choice, filter, search grid, weight) are those
of the package's criteria/*.toml files."""

EXAMPLES = """\
armposture swivel reach.csv -o reach_swivel.csv                  # Criterion I
armposture swivel reach.csv --criterion two --side left --mass 60 --height 1.62 -o out.csv
armposture swivel reach.csv --criterion combined --fit-weight -o out.csv
cat reach.csv | armposture swivel - -o - > reach_swivel.csv"""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register the ``swivel`` subcommand."""
    p = add_subcommand(
        subparsers, "swivel",
        help="swivel and joint angles of a wrist trajectory (Criterion I, II or combined)",
        description=DESCRIPTION, examples=EXAMPLES)
    p.add_argument("input", metavar="INPUT.csv",
                   help="time,wrist_x,wrist_y,wrist_z [s, m] ('-': standard input)")
    p.add_argument("--criterion", choices=("one", "two", "combined"), default="one",
                   help="one: manipulability toward the mouth (eq 99); two: minimum joint "
                        "work per step (eqs 100-103); combined: weighted (default one)")
    p.add_argument("-o", "--output", required=True, metavar="OUTPUT.csv",
                   help="output CSV ('-': standard output)")
    add_arm_options(p, height_help="body height [m]: segment lengths and the mouth target "
                                   "(1.75)")
    p.add_argument("--initial-swivel-deg", type=finite_number, default=None, metavar="DEG",
                   help="Criterion II swivel angle at the first row [deg] (default: the "
                        "measured one with elbow columns, else Criterion I's)")
    p.add_argument("--weight", type=float, default=None, metavar="W",
                   help="combined: weight of Criterion I, in [0, 1] (default: "
                        "criteria/combined.toml)")
    p.add_argument("--fit-weight", action="store_true",
                   help="combined: fit the weight to the measured swivel (needs elbow and "
                        "shoulder columns) and print it on standard error")
    window = p.add_argument(
        "--window-s", type=positive_number, default=None, metavar="SECONDS",
        help="Criterion II: the Savitzky-Golay smoothing window of the wrist [s] "
             "(default: criteria/criterion_two.toml, 0.11 s)")
    window.config_key = "filter.window_s"  # type: ignore[attr-defined]
    infeasible = p.add_argument(
        "--on-infeasible", choices=("nearest", "raise"), default="nearest",
        help="a swivel angle with no posture inside the joint limits: nearest, the exact "
             "nearest feasible angle (column 'moved', counted on stderr), or raise, an "
             "error (default: nearest)")
    # the library's remedy for a posture outside the limits, on the command line
    infeasible.remedy_for = {  # type: ignore[attr-defined]
        "pass limits='ignore'": "give --on-infeasible nearest (the nearest feasible angle)"}
    unreachable = p.add_argument("--on-unreachable", choices=("raise", "nearest"), default="raise",
                   help="a wrist out of reach: raise, an error, or nearest, the nearest "
                        "reachable wrist (column 'wrist_moved', counted on stderr) "
                        "(default: raise)")
    from ..exceptions import UnreachableError

    unreachable.remedy_for_error = {  # type: ignore[attr-defined]
        UnreachableError: "Give --on-unreachable nearest to move such wrists onto the "
                          "reachable shell (flagged in the column wrist_moved)."}
    p.set_defaults(func=run)


def _header_hint(header: list[str], needed: list[str]) -> str:
    """A hint for the usual header mistakes: another separator, capital letters, spaces."""
    if len(header) == 1:
        for sep, name in ((";", "semicolons"), ("\t", "tabs"), ("|", "bars")):
            if sep in header[0]:
                return (f" The values seem separated by {name}: save the file with commas "
                        "(CSV, comma-separated).")
    lowered = {h.lower().replace(" ", "_"): h for h in header}
    near = [f"{lowered[c]} -> {c}" for c in needed if c not in header and c in lowered]
    if near:
        return " Column names are exact (lower case, no spaces): rename " + ", ".join(near) + "."
    return ""


def _read(path: str):
    """The columns of the input CSV (pandas' C parser), checked.

    Returns:
        ``{"time": (n,), "wrist": (n, 3)[, "shoulder": (n, 3)][, "elbow": (n, 3)]}``
        float64 [s, m].

    Raises:
        DataFileError: unreadable, not text, no data row, a missing column, a
            non-numeric value (named with its 1-based data row and column), a row of
            the wrong length.
        NonFiniteError: empty or NaN cells (the first data row named).
    """
    import numpy as np
    import pandas as pd

    from ..exceptions import DataFileError, NonFiniteError

    shown = "standard input" if path == "-" else path

    def not_text() -> DataFileError:
        return DataFileError(
            f"{shown} is not a text CSV file (a binary file such as a .c3d?); give a CSV with "
            "the columns time,wrist_x,wrist_y,wrist_z."
        )

    try:
        if path == "-":
            import io

            handle = io.TextIOWrapper(sys.stdin.buffer, encoding="utf-8-sig", newline="")
        else:
            handle = open(path, newline="", encoding="utf-8-sig")
        with handle:
            # every cell as text first is slower; the C parser gives float64 columns
            # directly and only a column with text in it comes back as objects
            # blank lines are kept (as empty rows), so that row i of the frame is data
            # row i + 1 of the file, as a spreadsheet shows it
            frame = pd.read_csv(handle, engine="c", keep_default_na=False, na_values=[""],
                                skipinitialspace=False, skip_blank_lines=False)
    except OSError as exc:
        raise DataFileError(read_failure(shown, exc)) from None
    except UnicodeDecodeError:
        raise not_text() from None
    except pd.errors.EmptyDataError:
        raise DataFileError(f"{shown}: needs a header and at least one data row.") from None
    except pd.errors.ParserError as exc:
        if "\x00" in str(exc) or "NULL byte" in str(exc):
            raise not_text() from None
        import re

        found = re.search(r"Expected (\d+) fields in line (\d+), saw (\d+)", str(exc))
        where = (f": data row {int(found[2]) - 1} has {found[3]}, the header {found[1]}"
                 if found else f" ({str(exc).strip()})")
        raise DataFileError(f"{shown}: every row must have the header's number of "
                            f"values{where}.") from None
    header = [str(h).strip() for h in frame.columns]
    if len(frame) < 1:
        raise DataFileError(f"{shown}: needs a header and at least one data row.")
    needed = ["time", "wrist_x", "wrist_y", "wrist_z"]
    missing = [c for c in needed if c not in header]
    if missing:
        raise DataFileError(f"{shown}: missing column(s) {', '.join(missing)}; the header is "
                            f"{','.join(header)}." + _header_hint(header, needed))
    cols = {}
    for j, name in enumerate(header):
        col = frame.iloc[:, j]
        if col.dtype == np.float64:
            cols[name] = col.to_numpy()
            continue
        if col.dtype.kind in "iub":
            cols[name] = col.to_numpy(dtype=np.float64)
            continue
        # text in the column: each cell as float() reads it (blank: empty)
        values = col.to_numpy(dtype=object)
        out = np.empty(len(values))
        for k, v in enumerate(values):
            if isinstance(v, str):
                try:
                    out[k] = float(v) if v.strip() else np.nan
                except ValueError:
                    raise DataFileError(
                        f"{shown}: non-numeric value {v!r} at data row {k + 1}, column {j + 1} "
                        f"({name}); every value must be a number.") from None
            else:
                out[k] = float(v)
        cols[name] = out
    empty = np.logical_and.reduce([np.isnan(c) for c in cols.values()])
    if empty.any():  # blank lines: harmless at the end of the file, an error inside it
        last = len(empty) - int(np.argmin(empty[::-1])) if not empty.all() else 0
        if empty[:last].any():
            raise DataFileError(
                f"{shown}: data row {int(np.flatnonzero(empty[:last])[0]) + 1} is empty (a "
                "blank line); remove the blank lines between the rows.")
        if last == 0:
            raise DataFileError(f"{shown}: needs a header and at least one data row.")
        cols = {name: c[:last] for name, c in cols.items()}
    out_cols = {"time": cols["time"],
                "wrist": np.stack([cols[f"wrist_{a}"] for a in "xyz"], axis=1)}
    for part in ("shoulder", "elbow"):
        names = [f"{part}_{a}" for a in "xyz"]
        if all(n in cols for n in names):
            out_cols[part] = np.stack([cols[n] for n in names], axis=1)
    for key, arr in out_cols.items():
        bad = ~np.isfinite(arr) if arr.ndim == 1 else ~np.isfinite(arr).all(axis=1)
        if bad.any():
            raise NonFiniteError(
                f"{shown}: {key} has empty or NaN values in {int(bad.sum())} row(s), the first at "
                f"data row {int(np.flatnonzero(bad)[0]) + 1}; fill or cut the gaps first."
            )
    return out_cols


def _postures(arm: Arm, wrist, swivel, on_infeasible: str):
    """Postures at the exact nearest feasible angles, continuous row to row.

    Returns:
        ``(q (n, nq), swivel (n,), moved (n,))``.
    """
    import numpy as np

    from ..exceptions import JointLimitError

    q = np.zeros((len(wrist), arm.nq))
    used = np.array(swivel, dtype=float)
    moved = np.zeros(len(wrist), dtype=bool)
    previous = None
    for i, (w, phi) in enumerate(zip(wrist, swivel, strict=True)):
        try:
            got = arm.nearest_feasible(w, float(phi), previous)
        except JointLimitError as exc:
            raise at_data_row(exc, i + 1) from None
        if got.moved and on_infeasible == "raise":
            raise JointLimitError(
                f"data row {i + 1}: swivel angle {float(phi):.6g} rad has no posture inside "
                "the joint limits (--on-infeasible nearest moves it to the nearest feasible "
                "angle).", index=i, argument="wrist")
        q[i], used[i], moved[i] = got.q, got.swivel, got.moved
        previous = q[i]
    return q, used, moved


def _stream_one(arm: Arm, t, wrist, height: float, on_infeasible: str, on_unreachable: str):
    """Criterion I row by row with the streaming estimator (singular rows answered)."""
    import numpy as np

    from ..criteria import SwivelStream

    stream = SwivelStream(arm, "one", height=height, on_infeasible=on_infeasible,
                          on_unreachable=on_unreachable)
    q = np.zeros((len(t), arm.nq))
    used = np.zeros(len(t))
    moved = np.zeros(len(t), dtype=bool)
    wrist_moved = np.zeros(len(t), dtype=bool)
    singular = np.zeros(len(t), dtype=bool)
    for i in range(len(t)):
        out = _update_row(stream, t, wrist, i)
        q[i], used[i], moved[i] = out.q, out.swivel, out.moved
        wrist_moved[i], singular[i] = out.wrist_moved, out.singular
    return q, used, moved, wrist_moved, singular


def _update_row(stream: SwivelStream, t, wrist, i: int) -> StreamSample:
    """``stream.update`` on row ``i``; an error names data row ``i + 1`` and carries index i."""
    from ..exceptions import ArmPostureError

    try:
        return stream.update(t[i], wrist[i])
    except ArmPostureError as exc:
        raise at_data_row(exc, i + 1) from None


def _native_one(arm: Arm, height: float):
    """The compiled Criterion I of :class:`SwivelStream` for this arm, batched, or None.

    Returns:
        A function ``wrist (n, 3) -> (code (n,), swivel (n,), q4 (n, 4))`` calling the
        same compiled ``armposture_swivel_one`` the stream calls (same cache key: the
        mouth and the elbow choice computed as the stream computes them), or None
        without a compiler (``ARMPOSTURE_NATIVE=0``).
    """
    import ctypes

    import numpy as np

    from ..criteria import load_criterion_one, mouth_target
    from ..criteria.native import swivel_one

    s = tuple(float(v) for v in arm.geometry.chain.shoulder)
    tgt = mouth_target(height, arm.side)
    mouth = tuple(s[i] + float(tgt[i]) for i in range(3))
    one = swivel_one(arm, mouth, load_criterion_one().elbow_choice)
    if one is None:
        return None
    fn = ctypes.CDLL(str(one.library)).armposture_swivel_one
    fn.restype = ctypes.c_int
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]

    def batch(wrist):
        w = np.ascontiguousarray(wrist, dtype=np.float64)
        n = len(w)
        phi = np.empty(n)
        q4 = np.empty((n, 4))
        a, b, c = w.ctypes.data, phi.ctypes.data, q4.ctypes.data
        # one C call per row (about 1 us); the addresses advance by the row strides
        code = np.fromiter(map(fn, range(a, a + 24 * n, 24), range(b, b + 8 * n, 8),
                               range(c, c + 32 * n, 32)), dtype=np.int32, count=n)
        return code, phi, q4

    return batch


def _fast_one(arm: Arm, t, wrist, height: float, on_infeasible: str, on_unreachable: str):
    """Criterion I of every row: the same answers as :func:`_stream_one`, mostly batched.

    :class:`SwivelStream` answers a row from its compiled Criterion I when the wrist
    is inside the solvable shell, the code is 0 (or 1, moved, with
    ``on_infeasible="nearest"``) and the posture is continuous with the last one
    (joint steps summing below ``streaming.CONTINUITY``); that answer depends only
    on the wrist. Here the compiled function runs on all rows at once and those
    conditions are checked with arrays (with a 1e-9 margin: a row near a threshold
    goes to the stream); every other row (out of reach, stretched, no posture,
    singular, a branch change) and the row after it are answered by the stream,
    entered with the state it would have had (it is fed the previous row, which the
    compiled path answered, from a reset), until its answer is again the compiled one.

    Returns:
        ``(q (n, nq), swivel (n,), moved, wrist_moved, singular (n,) bool)``.
    """
    import numpy as np

    from ..criteria import SwivelStream
    from ..criteria.streaming import CONTINUITY, STRETCH_MARGIN

    batch = _native_one(arm, height)
    if batch is None:
        return _stream_one(arm, t, wrist, height, on_infeasible, on_unreachable)
    n = len(t)
    code, phi, q4 = batch(wrist)
    g = arm.geometry
    s = np.asarray(g.chain.shoulder, dtype=float)
    l1, l2 = g.chain.upper_arm_length, g.chain.forearm_length
    d = np.sqrt(((wrist - s) ** 2).sum(axis=1))
    margin = 1e-9
    inside = ((d >= abs(l1 - l2) * (1.0 + STRETCH_MARGIN) * (1.0 + margin))
              & (d <= (l1 + l2) * (1.0 - STRETCH_MARGIN) * (1.0 - margin)))
    ok = inside & ((code == 0) | ((code == 1) & (on_infeasible == "nearest")))
    step = np.diff(q4, axis=0)
    step = np.abs(step - 2.0 * np.pi * np.round(step / (2.0 * np.pi))).sum(axis=1)
    # chain[i]: row i is answered by the compiled path if row i - 1 was
    chain = ok.copy()
    chain[1:] &= step < CONTINUITY - margin
    breaks = np.flatnonzero(~chain)

    q = np.zeros((n, arm.nq))
    used = np.zeros(n)
    moved = np.zeros(n, dtype=bool)
    wrist_moved = np.zeros(n, dtype=bool)
    singular = np.zeros(n, dtype=bool)
    stream = SwivelStream(arm, "one", height=height, on_infeasible=on_infeasible,
                          on_unreachable=on_unreachable)

    def fast(i: int, j: int) -> None:
        q[i:j, :4] = q4[i:j]
        used[i:j] = phi[i:j]
        moved[i:j] = code[i:j] == 1

    i = 0
    compiled_before = False  # row i - 1 answered by the compiled path (no row: True)
    while i < n:
        if ok[i] and (i == 0 or (compiled_before and chain[i])):
            k = int(np.searchsorted(breaks, i, side="right"))
            j = int(breaks[k]) if k < len(breaks) else n
            fast(i, j)
            i, compiled_before = j, True
            continue
        if compiled_before:
            stream.reset()
            if i > 0:  # the stream's state after row i - 1, as it would have it
                stream.update(t[i - 1], wrist[i - 1])
        out = _update_row(stream, t, wrist, i)
        q[i], used[i], moved[i] = out.q, out.swivel, out.moved
        wrist_moved[i], singular[i] = out.wrist_moved, out.singular
        # the stream's state is the compiled answer of this row: the next rows can be too
        compiled_before = bool(ok[i] and not out.wrist_moved and not out.singular
                               and out.swivel == phi[i] and out.moved == (code[i] == 1)
                               and np.array_equal(out.q[:4], q4[i])
                               and not out.q[4:].any())
        i += 1
    return q, used, moved, wrist_moved, singular


def _write(path: str, t, used, q, moved, wrist_moved, singular) -> None:
    """The output CSV, atomically, by pyarrow's CSV writer (shortest round-trip floats).

    Every float is written with the fewest digits that read back as the same
    float64 (as ``repr``; ``0.0`` appears as ``0``, ``1e-05`` as ``0.00001``).
    """
    import numpy as np
    import pyarrow as pa
    import pyarrow.csv as pacsv

    from ..io_utils import atomic_write

    names = ["time", "swivel_rad", *(f"q{j + 1}" for j in range(q.shape[1])),
             "moved", "wrist_moved", "singular"]
    columns = [np.asarray(t, float), np.asarray(used, float),
               *(np.ascontiguousarray(q[:, j]) for j in range(q.shape[1])),
               *(np.asarray(f, dtype=np.int8) for f in (moved, wrist_moved, singular))]
    table = pa.table(columns, names=names)
    options = pacsv.WriteOptions(include_header=False, quoting_style="none")
    if path == "-":
        sys.stdout.flush()
        sys.stdout.buffer.write((",".join(names) + "\n").encode())
        pacsv.write_csv(table, sys.stdout.buffer, options)
        sys.stdout.buffer.flush()
        return
    with atomic_write(path, "wb") as handle:
        handle.write((",".join(names) + "\n").encode())
        pacsv.write_csv(table, handle, options)


#: Flags that apply to some criteria only: (attribute, flag, the criteria using it).
_CRITERION_FLAGS = (("weight", "--weight", ("combined",)),
                    ("fit_weight", "--fit-weight", ("combined",)),
                    ("initial_swivel_deg", "--initial-swivel-deg", ("two", "combined")),
                    ("window_s", "--window-s", ("two", "combined")))


def _check_criterion_flags(args: argparse.Namespace) -> None:
    """Refuse a flag the chosen criterion does not use (it would be ignored silently).

    Raises:
        InputError: naming the flag and the criteria it applies to.
    """
    from ..exceptions import InputError

    for attribute, flag, criteria in _CRITERION_FLAGS:
        value = getattr(args, attribute, None)
        if value not in (None, False) and args.criterion not in criteria:
            raise InputError(
                f"{flag} applies to --criterion {' or '.join(criteria)}, not to "
                f"--criterion {args.criterion}: add --criterion {criteria[-1]} or drop {flag}.",
                argument=attribute)


def run(args: argparse.Namespace) -> int:
    """Compute the swivel and joint angles and write ``args.output``."""
    import math

    import numpy as np

    from .. import load_exo_ul7, swivel_angle
    from ..criteria import (
        combine,
        criterion_one,
        criterion_two,
        fit_weight,
        load_combined,
        load_criterion_one,
        load_criterion_two,
    )
    from ..criteria.filtering import check_time
    from ..exceptions import ConfigError, InputError
    from ._common import summary
    _check_criterion_flags(args)
    data = _read(args.input)
    t = _check_rows_time(data["time"])
    t = check_time(t)
    arm = load_exo_ul7(args.side, body_mass=args.mass, height=args.height)
    cfg = load_criterion_one()
    if not np.allclose(cfg.reference, arm.reference):
        raise ConfigError(
            f"{cfg.source}: key 'swivel.reference' = {list(cfg.reference)} differs from the arm "
            f"model's swivel reference {arm.reference.tolist()}; the swivel angle must have one "
            "definition."
        )
    lengths: dict[str, Any] = dict(elbow=cfg.elbow_choice,
                                   upper_arm_length=arm.upper_arm_length,
                                   forearm_length=arm.forearm_length)
    wrist = data["wrist"]
    if "shoulder" in data:
        wrist = wrist - data["shoulder"] + arm.shoulder
    from ..criteria import mouth_target

    target = arm.shoulder + mouth_target(args.height, args.side)
    measured = None
    if "elbow" in data:
        if "shoulder" not in data:
            raise InputError("elbow columns need the shoulder columns too.")
        measured = np.asarray(swivel_angle(data["shoulder"], data["elbow"], data["wrist"],
                                           arm.reference))
    n = len(t)
    wrist_moved = np.zeros(n, dtype=bool)
    singular = np.zeros(n, dtype=bool)
    if args.criterion == "one":
        q, used, moved, wrist_moved, singular = _fast_one(
            arm, t, wrist, args.height, args.on_infeasible, args.on_unreachable)
    else:
        if args.on_unreachable == "nearest":
            wrist, wrist_moved = _onto_shell(arm, wrist)
        if args.initial_swivel_deg is not None:
            phi0 = math.radians(args.initial_swivel_deg)
        elif measured is not None:
            phi0 = float(measured[0])
        else:
            with errors_at_data_row(1):
                phi0 = float(criterion_one(arm.shoulder, wrist[0], target, arm.reference,
                                           **lengths))
        config = load_criterion_two()
        if args.window_s is not None:
            import dataclasses

            config = dataclasses.replace(config, window_s=args.window_s, window_length=None)
        with errors_at_data_row():
            res = criterion_two(arm, t, wrist, phi0, config=config,
                                on_infeasible=args.on_infeasible)
        moved = np.asarray(res.moved, dtype=bool)
        q, used = res.q, res.swivel
        if args.criterion == "combined":
            # Criterion I on the same (smoothed) wrist positions as Criterion II
            with errors_at_data_row():
                one = criterion_one(arm.shoulder, res.wrist, target, arm.reference, **lengths)
            weight = args.weight if args.weight is not None else load_combined().weight
            if args.fit_weight:
                if measured is None:
                    raise InputError("--fit-weight needs shoulder and elbow columns.")
                fit = fit_weight(measured, one, res.swivel)
                weight = fit.weight
                print(f"fitted weight {fit.weight:.4f} (unconstrained {fit.unconstrained:.4f}); "
                      f"rms {math.degrees(fit.rms):.2f} deg (Criterion I alone "
                      f"{math.degrees(fit.rms_one):.2f}, II alone {math.degrees(fit.rms_two):.2f})",
                      file=sys.stderr)
            swivel = combine(one, res.swivel, weight)
            q, used, moved_c = _postures(arm, res.wrist, swivel, args.on_infeasible)
            moved = moved | moved_c
    if moved.any():
        print(f"armposture swivel: {int(moved.sum())} of {n} row(s) moved to the nearest "
              "feasible swivel angle (column 'moved')", file=sys.stderr)
    if wrist_moved.any():
        print(f"armposture swivel: {int(wrist_moved.sum())} row(s) with the wrist moved onto "
              "the reachable shell (column 'wrist_moved')", file=sys.stderr)
    if singular.any():
        print(f"armposture swivel: {int(singular.sum())} singular row(s): the swivel angle "
              "held from the previous row (column 'singular')", file=sys.stderr)
    _write(args.output, t, used, q, moved, wrist_moved, singular)
    # One line on success (to stderr, so that '-o -' keeps standard output for the CSV).
    where = "standard output" if args.output == "-" else args.output
    summary("swivel", f"{n} row(s), criterion {args.criterion}, {args.side} arm, written to "
                      f"{where} ({int(moved.sum())} moved, {int(wrist_moved.sum())} wrist "
                      f"moved, {int(singular.sum())} singular)")
    return 0


def _check_rows_time(time):
    """The time column, strictly increasing; an error names the 1-based data rows.

    Raises:
        TrajectoryError: a time stamp not after the one of the previous row.
    """
    import numpy as np

    from ..exceptions import TrajectoryError

    t = np.asarray(time, dtype=float)
    if len(t) >= 2:
        step = np.diff(t)
        if np.any(step <= 0):
            k = int(np.flatnonzero(step <= 0)[0]) + 1  # 0-based sample of the later row
            raise TrajectoryError(
                f"data row {k + 1}: time {float(t[k]):g} s does not follow data row {k}'s "
                f"{float(t[k - 1]):g} s; the time column must increase strictly (sort the "
                "rows by time, or drop the repeated ones).", index=k, argument="time")
    return t


def _onto_shell(arm: Arm, wrist):
    """Wrists out of reach moved radially just inside the reachable shell, and the flags."""
    import numpy as np

    g = arm.geometry
    s = np.asarray(arm.shoulder, float)
    d = np.linalg.norm(wrist - s, axis=1)
    l1, l2 = arm.upper_arm_length, arm.forearm_length
    hi, lo = (l1 + l2) * (1.0 - 1e-9), abs(l1 - l2) * (1.0 + 1e-9)
    bad = ~((d >= g.reach_lower) & (d <= g.reach_upper)) | (d > hi) | (d < lo)
    out = wrist.copy()
    r = np.where(d > hi, hi, lo) / np.where(d > 0, d, 1.0)
    out[bad] = s + (wrist[bad] - s) * r[bad, None]
    return out, bad
