"""aeroflutter: aeroelasticity of rigid pitch-plunge airfoils in a 2D
free-wake unsteady vortex-lattice flow, marched by Hamming's fourth-order
predictor-corrector.

The same cases, runs and analyses as the ``aeroflutter`` command line, over
the same Rust library::

    import aeroflutter as af
    case = af.Case.table1().replace({"flow.reduced_velocity": 2.1})
    run = af.simulate(case)
    run.history["alpha"]                     # numpy float64 array
    res = af.flutter(case, preset_angles=[0, 4])
    res[0].flutter_speed, res[0].estimated_error

Units are nondimensional as in the command line: lengths in bound elements
(``l = chord / elements``), time in ``l / U``, the reduced velocity
``V = U / (b w_alpha)``, frequencies in ``w_alpha``; angles in radians in
every result unless a name ends in ``_deg``.
"""

from __future__ import annotations

import os
import sys
import warnings
from collections.abc import Iterator, Mapping, Sequence
from typing import Any, Callable, Optional, Union

import numpy as np

from . import _native
from ._native import Case, InputError, Simulation, SimulationError, __version__

__all__ = [
    "AccuracyWarning",
    "BifurcationResult",
    "Case",
    "DampingResult",
    "FlutterResult",
    "ContinuationResult",
    "HarvestResult",
    "History",
    "InputError",
    "UnknownKeyError",
    "LcoResult",
    "ResponseResult",
    "Run",
    "Simulation",
    "SimulationError",
    "StabilityResult",
    "bifurcation",
    "damping",
    "flutter",
    "continuation",
    "harvest",
    "lco",
    "response",
    "simulate",
    "stability",
    "study_gather",
    "study_plan",
    "theodorsen",
    "__version__",
]

CaseLike = Union[Case, Mapping[str, Any], str, "os.PathLike[str]", None]
"""A case: a ``Case``; a dict of dotted-key overrides of the Table 1 case;
the path of a case file; or ``None`` for the Table 1 case."""


class UnknownKeyError(InputError, KeyError):
    """``Case[key]`` for a key that is not a case key: an ``InputError``
    (and a ``KeyError``) whose message names the nearest valid key."""

    def __str__(self) -> str:
        # KeyError would quote the message; show it as written.
        return str(self.args[0]) if self.args else ""


class AccuracyWarning(UserWarning):
    """A flutter speed whose estimated discretisation error exceeds
    ``flutter.error_tolerance`` (the message names the element count that
    would bring it within)."""


def _case(case: CaseLike) -> Case:
    if case is None:
        return Case.table1()
    if isinstance(case, Case):
        return case
    if isinstance(case, Mapping):
        return Case(dict(case))
    if isinstance(case, (str, os.PathLike)):
        return Case.load(os.fspath(case))
    raise TypeError(
        f"case: expected an aeroflutter.Case, a dict of dotted keys, a path or None, got {type(case).__name__}"
    )


class _Bar:
    """Progress as ``tqdm`` when it is installed, else a line on stderr."""

    def __init__(self, description: str, unit: str) -> None:
        self._tqdm: Any = None
        self._description = description
        self._unit = unit
        self._last = -1
        try:
            from tqdm.auto import tqdm  # type: ignore[import-untyped,unused-ignore]

            self._tqdm = tqdm(desc=description, unit=unit, total=None)
        except ImportError:
            pass

    def __call__(self, done: int, total: int, message: str) -> None:
        if self._tqdm is not None:
            if total and self._tqdm.total != total:
                self._tqdm.total = total
            self._tqdm.update(done - self._tqdm.n)
            if message:
                self._tqdm.set_postfix_str(message, refresh=False)
            return
        if done != self._last:
            self._last = done
            of = f"/{total}" if total else ""
            sys.stderr.write(f"\r{self._description}: {done}{of} {self._unit} {message[:60]:<60}")
            sys.stderr.flush()

    def close(self) -> None:
        if self._tqdm is not None:
            self._tqdm.close()
        elif self._last >= 0:
            sys.stderr.write("\n")


def _call(description: str, unit: str, progress: bool, f: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    bar = _Bar(description, unit) if progress else None
    try:
        return f(*args, progress=bar, **kwargs)
    finally:
        if bar is not None:
            bar.close()


def _warn(result: Mapping[str, Any]) -> None:
    for w in result.get("warnings", []):
        warnings.warn(w.removeprefix("warning: "), AccuracyWarning, stacklevel=3)


class History(Mapping[str, np.ndarray]):
    """The history of a run: the columns of ``history.csv`` (``step, time, h,
    alpha, h_dot, alpha_dot, cn, cm, cl, iterations, converged,
    total_circulation, s, h_over_b, lesp, cd, voltage, power, gust_w``) as numpy arrays, one row per step (row
    0 the initial state). float64, and int64 for ``step``, ``iterations`` and
    ``converged``."""

    def __init__(self, columns: Mapping[str, np.ndarray]) -> None:
        self._columns = dict(columns)

    def __getitem__(self, key: str) -> np.ndarray:
        return self._columns[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    @property
    def rows(self) -> int:
        """The number of rows (steps + 1)."""
        return len(self._columns["step"])

    def to_pandas(self) -> Any:
        """The history as a ``pandas.DataFrame`` (needs pandas)."""
        import pandas as pd  # type: ignore[import-untyped,unused-ignore]

        return pd.DataFrame(self._columns)

    def __repr__(self) -> str:
        return f"History({self.rows} rows: {', '.join(self._columns)})"


class Run:
    """A finished time-domain run: ``history`` (a ``History``), ``wake`` (dict
    of arrays ``x``, ``y`` in element lengths, ``gamma``, ``x_over_c``,
    ``y_over_c``, ``leading_edge``: 1.0 for a vortex shed at the leading edge
    with ``aero.leading_edge = "lesp"``, else 0.0), ``summary`` (the keys of ``summary.json``), ``snapshots``
    (wake snapshots every ``output.wake_every`` steps), ``case``."""

    def __init__(self, case: Case, raw: Mapping[str, Any]) -> None:
        self.case: Case = case
        self.history: History = History(raw["history"])
        self.wake: dict[str, np.ndarray] = dict(raw["wake"])
        self.summary: dict[str, Any] = dict(raw["summary"])
        self.snapshots: list[dict[str, Any]] = list(raw["snapshots"])
        self.warnings: list[str] = list(raw["warnings"])

    def __repr__(self) -> str:
        return f"Run({self.history.rows - 1} steps, {self.summary.get('status')}, {self.case!r})"


def simulate(case: CaseLike = None, progress: bool = False) -> Run:
    """One time-domain run of ``case`` (``run.steps`` steps), as
    ``aeroflutter simulate`` without the files. Releases the GIL; Ctrl-C
    raises ``KeyboardInterrupt``; a diverging run raises ``SimulationError``
    with ``step``, ``quantity``, ``value`` and the partial ``history``."""
    c = _case(case)
    try:
        raw = _call("simulate", "steps", progress, _native.simulate, c)
    except SimulationError as e:
        h = getattr(e, "history", None)
        if isinstance(h, Mapping):
            e.history = History(h)  # type: ignore[attr-defined]
        raise
    return Run(c, raw)


def theodorsen(case: CaseLike = None) -> dict[str, Any]:
    """The classical flutter point of the section (V-g with Theodorsen's
    ``C(k)``): ``flutter_speed`` (``U / (b w_alpha)``), ``reduced_frequency``
    (``w b / U``), ``flutter_frequency`` (``w / w_alpha``), all None when the
    section does not flutter; also ``pk`` (the p-k point) and ``pk_curves``."""
    doc = _native.theodorsen(_case(case))["doc"]
    vg = doc["vg"] or {"flutter_speed": None, "reduced_frequency": None, "flutter_frequency": None}
    return {**vg, "pk": doc["pk"], "pk_curves": doc["pk_curves"]}


class FlutterResult:
    """One flutter speed: a preset angle and a method (``time`` or
    ``eigen``). Attributes: ``preset_angle_deg``, ``method``,
    ``flutter_speed``, ``flutter_frequency`` (``w / w_alpha``), ``bracket``
    (a tuple), ``points`` (the damping evaluations, dicts), and the error bar:
    ``extrapolated_flutter_speed``, ``estimated_error`` (relative),
    ``observed_order``, ``converged``, ``elements_needed``. Every key of the
    result in ``flutter.json`` is an attribute; ``to_dict()`` gives them."""

    # The attributes, for type checkers and editors (read from the fields).
    preset_angle_deg: float
    method: str
    flutter_speed: float
    flutter_frequency: float
    bracket: tuple[float, float]
    points: list[dict[str, Any]]
    extrapolated_flutter_speed: Optional[float]
    estimated_error: Optional[float]
    observed_order: Optional[float]
    converged: Optional[bool]
    elements_needed: Optional[int]
    attached_flow_valid: bool
    # A rig's (``[rig]``): None without one.
    flutter_speed_m_s: Optional[float]
    flutter_frequency_hz: Optional[float]
    extrapolated_flutter_speed_m_s: Optional[float]

    _RIG_FIELDS = ("flutter_speed_m_s", "flutter_frequency_hz", "extrapolated_flutter_speed_m_s")

    def __init__(self, fields: Mapping[str, Any]) -> None:
        self._fields = dict(fields)

    def __getattr__(self, name: str) -> Any:
        try:
            value = self.__dict__["_fields"][name]
        except KeyError:
            if name in FlutterResult._RIG_FIELDS:
                return None
            raise AttributeError(name) from None
        return tuple(value) if name == "bracket" else value

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(self._fields))

    def to_dict(self) -> dict[str, Any]:
        """The result as in ``flutter.json``'s ``results``."""
        return dict(self._fields)

    def __repr__(self) -> str:
        f = self._fields
        err = f.get("estimated_error")
        bar = f", estimated error {100 * err:.2f} %" if isinstance(err, float) else ""
        return (
            f"FlutterResult(preset_angle_deg={f['preset_angle_deg']}, method={f['method']!r}, "
            f"flutter_speed={f['flutter_speed']:.6g}, flutter_frequency={f['flutter_frequency']:.4g}{bar})"
        )


class _Document(Mapping[str, Any]):
    """An analysis's result: the command line's JSON document, whose keys
    are both items (``r["results"]``) and attributes (``r.results``);
    ``to_dict()`` gives the document as a plain dict."""

    def __init__(self, fields: Mapping[str, Any]) -> None:
        self._fields = dict(fields)

    def __getitem__(self, key: str) -> Any:
        return self._fields[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._fields)

    def __len__(self) -> int:
        return len(self._fields)

    def __getattr__(self, name: str) -> Any:
        try:
            return self.__dict__["_fields"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __dir__(self) -> list[str]:
        return sorted(set(super().__dir__()) | set(self._fields))

    def to_dict(self) -> dict[str, Any]:
        """The document as a plain dict (as in the command line's JSON file)."""
        return dict(self._fields)

    def _failures(self) -> str:
        failed = self._fields.get("failures") or []
        return f", {len(failed)} failed" if failed else ""


class DampingResult(_Document):
    """``damping.json``: ``results`` (one dict per run: ``preset_angle_deg``,
    ``reduced_velocity``, ``damping``, ``frequency``,
    ``log_decrement_damping``, ``residual``, ``cycles``, ``steps``), and
    ``failures``, ``elements``, ``units``, ``inputs``."""

    def __repr__(self) -> str:
        return f"DampingResult({len(self._fields['results'])} runs{self._failures()})"


class StabilityResult(_Document):
    """``stability.json``: ``results`` (per preset angle: ``flutter_speed``,
    ``flutter_frequency``, ``mode``, ``branches``, ``notes`` and the error
    bar ``extrapolated_flutter_speed``, ``estimated_error``, ``converged``...),
    ``theodorsen``, ``linear``, ``failures``; with ``terms=True`` also
    ``terms`` (``preset_angle_terms.json``)."""

    def __repr__(self) -> str:
        speeds = ", ".join(
            f"{r['preset_angle_deg']} deg: V_F = {r['flutter_speed']:.6g}" if r["flutter_speed"] is not None
            else f"{r['preset_angle_deg']} deg: no crossing"
            for r in self._fields["results"]
        )
        return f"StabilityResult({speeds}{self._failures()})"


class LcoResult(_Document):
    """``lco.json``: ``settled``, ``character`` and ``character_evidence``,
    ``frequency`` (``w / w_alpha``), ``amplitude``, ``mean``, ``rms``,
    ``peaks_per_period`` (each a dict of ``h``, ``alpha``, ``cl``, ``cm``),
    ``spectral_peaks``, ``steps``, ``cycles``, ``last_change``, ``harvester``
    (with one: ``mean_power``, ``voltage_amplitude``...); plus ``window``
    (the measured cycles: ``time, h, alpha, h_dot, alpha_dot, cl, cm,
    voltage, power`` arrays) and ``poincare`` (``alpha``, ``alpha_dot``
    arrays). The error bar (``lco.error_bar``): ``amplitude_error`` (the
    settling error, relative), ``amplitude_error_discretisation`` (radians)
    and ``frequency_error_discretisation`` (``w / w_alpha``), absolute,
    ``None`` without an estimate; ``amplitude_error_reliable``,
    ``frequency_error_reliable``, ``error_estimate_reliable``;
    ``amplitude_uncertainty`` and ``frequency_uncertainty`` (the errors
    added, with the far wake's effect); ``error_bar`` (the levels, orders
    and reasons, ``far_wake``)."""

    def __repr__(self) -> str:
        f = self._fields
        state = "settled" if f["settled"] else "not settled"
        u = f.get("amplitude_uncertainty")
        bar = "" if u is None else f" +- {u:.2g}"
        if u is not None and not f.get("amplitude_error_reliable", True):
            bar += " (not reliable)"
        return (
            f"LcoResult({f['character']}, {state}, frequency {f['frequency']:.4g} w_alpha, "
            f"pitch amplitude {f['amplitude']['alpha']:.4g}{bar} rad)"
        )


class BifurcationResult(_Document):
    """``bifurcation.json``: ``results`` (one dict per point of each branch:
    ``preset_angle_deg``, ``direction``, ``reduced_velocity``, ``settled``,
    ``at_rest``, ``frequency``, ``measures`` and each point's error bar as
    ``lco``'s: ``amplitude_error_discretisation``,
    ``frequency_error_discretisation``, ``amplitude_uncertainty``,
    ``error_estimate_reliable``, ``error_bar``), ``hopf`` (per angle: the
    character, the onset of equation (20), the flutter search's speed) and
    ``failures``."""

    def __repr__(self) -> str:
        f = self._fields
        hopf = ", ".join(f"{h['preset_angle_deg']} deg {h['character']}" for h in f["hopf"])
        return f"BifurcationResult({len(f['results'])} points; {hopf}{self._failures()})"


class HarvestResult(_Document):
    """``harvest.json``: ``cut_in`` (per load ``beta``: ``cut_in_speed``,
    ``flutter_frequency``), ``power`` (per speed and load: ``mean_power``,
    ``voltage_amplitude``, ``pitch_amplitude``, ``settled``, ``at_rest``,
    the pitch amplitude's error bar ``amplitude_error_discretisation``,
    ``frequency_error_discretisation``, ``amplitude_uncertainty``,
    ``error_estimate_reliable``...),
    ``optimum`` (the best load at each speed), ``uncoupled_flutter_speed``,
    ``units``, ``warnings``; ``power_map()`` gives the mean power as a 2-D
    array (speeds by loads)."""

    def power_map(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(speeds, loads, power)``: the sorted speeds and loads of the
        power map and its mean power, ``power[i, j]`` at ``speeds[i]`` and
        ``loads[j]`` (NaN where a point failed)."""
        points = self._fields["power"]
        speeds = np.array(sorted({p["reduced_velocity"] for p in points}))
        loads = np.array(sorted({p["load"] for p in points}))
        power = np.full((len(speeds), len(loads)), np.nan)
        for p in points:
            i = int(np.searchsorted(speeds, p["reduced_velocity"]))
            j = int(np.searchsorted(loads, p["load"]))
            value = p["mean_power"]
            power[i, j] = np.nan if value is None else value
        return speeds, loads, power

    def __repr__(self) -> str:
        f = self._fields
        cut = ", ".join(
            f"beta {c['load']:g}: {c['cut_in_speed']:.6g}" if c["cut_in_speed"] is not None
            else f"beta {c['load']:g}: none"
            for c in f["cut_in"]
        )
        return f"HarvestResult({f['dof']} coupling {f['coupling']:g}; cut-in {cut}; {len(f['power'])} cycles)"


class ContinuationResult(_Document):
    """``continuation.json``: ``character`` (of the first preset angle's Hopf
    point), ``runs`` (per preset angle: ``hopf`` with its
    ``lyapunov_coefficient`` and ``character``, ``branches``, ``orbits`` (per
    orbit: ``branch``, ``reduced_velocity``, ``period``, ``frequency``,
    ``pitch_amplitude``, ``plunge_amplitude_over_b``, ``stable``,
    ``multipliers``...), ``events`` (``fold``, ``period_doubling``,
    ``neimark_sacker`` with ``reduced_velocity`` and ``speed_uncertainty``)),
    ``warnings``; ``branch(k)`` gives one branch's columns as numpy arrays
    and ``multipliers(k)`` its Floquet multipliers as a complex array."""

    def _orbits(self, branch: int, run: int) -> list[dict[str, Any]]:
        return [o for o in self._fields["runs"][run]["orbits"] if o["branch"] == branch]

    def branch(self, branch: int = 0, run: int = 0) -> dict[str, np.ndarray]:
        """The orbits of branch ``branch`` of run ``run`` (preset angle) as
        arrays: ``reduced_velocity``, ``period``, ``frequency``,
        ``pitch_amplitude``, ``pitch_mean``, ``plunge_amplitude_over_b``,
        ``plunge_mean_over_b``, ``cl_amplitude``, ``cm_amplitude``,
        ``max_multiplier_modulus``, ``stable`` (bool)."""
        orbits = self._orbits(branch, run)
        names = [
            "reduced_velocity", "period", "frequency", "pitch_amplitude", "pitch_mean",
            "plunge_amplitude_over_b", "plunge_mean_over_b", "cl_amplitude", "cm_amplitude",
            "max_multiplier_modulus",
        ]
        out = {n: np.array([o[n] for o in orbits], dtype=float) for n in names}
        out["stable"] = np.array([o["stable"] for o in orbits], dtype=bool)
        return out

    def multipliers(self, branch: int = 0, run: int = 0) -> np.ndarray:
        """The nontrivial Floquet multipliers of each orbit of the branch, a
        complex array (orbits by multipliers, largest modulus first)."""
        return np.array(
            [[complex(re, im) for re, im in o["multipliers"]] for o in self._orbits(branch, run)]
        )

    def __repr__(self) -> str:
        f = self._fields
        runs = "; ".join(
            f"{r['preset_angle_deg']} deg: {r['character']}, {len(r['orbits'])} orbits, "
            f"{len(r['events'])} events"
            for r in f["runs"]
        )
        return f"ContinuationResult({runs})"


class ResponseResult(_Document):
    """``response.json``: ``points`` (per reduced frequency: ``cl``, ``cm``,
    ``h_over_b``, ``alpha`` as ``magnitude``, ``phase_deg``, ``re``, ``im``,
    and ``cl_exact``), ``held``, ``turbulence_rms``; ``transfer(name)`` gives
    ``(k, H)``: the reduced frequencies and the complex response of one
    output."""

    def transfer(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """``(k, H)`` of output ``name`` (``cl``, ``cm``, ``h_over_b``,
        ``alpha`` or ``cl_exact``), ``H`` complex per unit input."""
        pts = [p for p in self._fields["points"] if p.get(name) is not None]
        k = np.array([p["reduced_frequency"] for p in pts])
        h = np.array([complex(p[name]["re"], p[name]["im"]) for p in pts])
        return k, h

    def __repr__(self) -> str:
        f = self._fields
        held = ", held" if f["held"] else ""
        return f"ResponseResult({f['input']}{held}, {len(f['points'])} frequencies)"


def response(
    case: CaseLike = None,
    input: str = "gust",
    frequencies: Optional[Sequence[float]] = None,
) -> ResponseResult:
    """The linear model's frequency response of lift, moment, plunge and
    pitch to a harmonic ``input`` (``"gust"``: the section free, or held with
    ``motion.kind = "fixed"``; ``"pitch"``, ``"plunge"``: prescribed, held)
    at the reduced ``frequencies`` ``k = w b / U`` (default 0.02 to 2), as
    ``aeroflutter response``: a ``ResponseResult``."""
    raw = _native.response(
        _case(case), input, None if frequencies is None else [float(k) for k in frequencies]
    )
    _warn(raw)
    return ResponseResult(raw["doc"])


def continuation(
    case: CaseLike = None,
    speeds: Optional[tuple[float, float]] = None,
    preset_angles: Optional[Sequence[float]] = None,
    step: float = 0.05,
    max_points: int = 300,
    steps_per_period: int = 256,
    wake_length: float = 30.0,
    free_wake: float = 1.5,
    progress: bool = False,
) -> ContinuationResult:
    """The branch of limit cycles born at the Hopf point of each preset
    angle (default: the case's), followed in the reduced velocity within
    ``speeds`` ``(A, B)`` (default half to twice the Hopf point's) by
    pseudo-arclength continuation with single shooting, as ``aeroflutter
    continuation``: each orbit's Floquet multipliers and stability, the
    located folds, period doublings and Neimark-Sacker points, and the Hopf
    point's character from its first Lyapunov coefficient. With the vortex
    lattice (``aero.model = "uvlm"``) the branch runs through the limit
    cycle at the case's ``flow.reduced_velocity`` (above V_F), by
    Newton-Picard shooting on the lattice's map with the wake kept to
    ``wake_length`` chords, free for its newest ``free_wake`` chords and
    carried by the freestream beyond, ``step`` being the pitch step in radians, and the
    multipliers estimated from the section's return map (with their
    ``multiplier_uncertainty``). A ``ContinuationResult``."""
    raw = _call(
        "continuation", "preset angles", progress, _native.continuation, _case(case),
        None if speeds is None else (float(speeds[0]), float(speeds[1])),
        None if preset_angles is None else [float(a) for a in preset_angles],
        float(step), int(max_points), int(steps_per_period), float(wake_length),
        float(free_wake),
    )
    _warn(raw)
    return ContinuationResult(raw["doc"])


def harvest(
    case: CaseLike = None,
    speeds: Optional[Sequence[float]] = None,
    loads: Optional[Sequence[float]] = None,
    hold_semichords: float = 40.0,
    progress: bool = False,
) -> HarvestResult:
    """A piezoelectric harvester (the case's ``[harvester]``, which must
    have ``dof`` ``"plunge"`` or ``"pitch"``), as ``aeroflutter harvest``: the
    cut-in (flutter) speed at each load ``beta`` (default 0.03 to 30) from the
    linear model, and the mean power of the settled limit cycles at each
    speed (default 1.05 to 1.5 times the cut-in speed at the case's load)
    and load: a ``HarvestResult``, the document of ``harvest.json``."""
    raw = _call(
        "harvest", "cycles", progress, _native.harvest, _case(case),
        None if speeds is None else [float(v) for v in speeds],
        None if loads is None else [float(b) for b in loads],
        hold_semichords,
    )
    _warn(raw)
    return HarvestResult(raw["doc"])


def flutter(
    case: CaseLike = None,
    preset_angles: Optional[Sequence[float]] = None,
    method: str = "time",
    convergence_levels: Optional[int] = None,
    progress: bool = False,
) -> list[FlutterResult]:
    """The flutter speed at each preset angle (degrees; default the case's),
    as ``aeroflutter flutter``: ``method="time"`` (the zero of the
    damping of time-domain runs, by a paired search from the eigen
    prediction: two runs at a time, then either side of the interpolated
    zero), ``"eigen"`` (the
    linearised UVLM, or the Wagner model's eigenvalues) or ``"both"``. Each result carries its error bar; an
    unconverged one issues an ``AccuracyWarning``. ``convergence_levels`` (2
    or 3) repeats each search at 2x (4x) the elements."""
    raw = _call(
        "flutter", "eigen analyses" if method == "eigen" else "damping runs", progress,
        _native.flutter, _case(case),
        None if preset_angles is None else [float(a) for a in preset_angles],
        method, convergence_levels,
    )
    _warn(raw)
    return [FlutterResult(r) for r in raw["doc"]["results"]]


def damping(
    case: CaseLike = None,
    speeds: Sequence[float] = (1.9, 2.0, 2.1, 2.2, 2.3),
    preset_angles: Optional[Sequence[float]] = None,
    progress: bool = False,
) -> DampingResult:
    """Damping ratio ``zeta`` and frequency ``w / w_alpha`` of the dominant
    mode at each speed and preset angle (degrees), as ``aeroflutter damping``:
    a ``DampingResult``, the document of ``damping.json`` (``results``: one
    dict per run)."""
    raw = _call(
        "damping", "runs", progress, _native.damping, _case(case), [float(v) for v in speeds],
        None if preset_angles is None else [float(a) for a in preset_angles],
    )
    _warn(raw)
    return DampingResult(raw["doc"])


def stability(
    case: CaseLike = None,
    speeds: Optional[Sequence[float]] = None,
    preset_angles: Optional[Sequence[float]] = None,
    levels: int = 3,
    terms: bool = False,
    progress: bool = False,
) -> StabilityResult:
    """Eigenvalues of the linearised UVLM along the speed (default 41 speeds
    from 0.5 to 1.5 times the flutter speed) for each preset angle, as
    ``aeroflutter stability``: a ``StabilityResult``, the document of ``stability.json``
    (``results``: per angle the branches, ``flutter_speed``,
    ``flutter_frequency``, ``mode`` and the error-bar fields) and, with
    ``terms=True``, ``terms`` (``preset_angle_terms.json``)."""
    raw = _call(
        "stability", "", progress, _native.stability, _case(case),
        None if speeds is None else [float(v) for v in speeds],
        None if preset_angles is None else [float(a) for a in preset_angles],
        levels, terms,
    )
    _warn(raw)
    doc = dict(raw["doc"])
    if "terms" in raw:
        doc["terms"] = raw["terms"]
    return StabilityResult(doc)


def lco(
    case: CaseLike = None,
    wake_length: Optional[float] = None,
    hold_semichords: float = 40.0,
    progress: bool = False,
) -> LcoResult:
    """One limit cycle in detail, as ``aeroflutter lco``: an ``LcoResult``, the document of
    ``lco.json`` (``settled``, ``frequency``, ``amplitude``, ``mean``,
    ``rms``, ``spectral_peaks``, ``character``...) plus ``window`` (the
    measured cycles: ``time, h, alpha, h_dot, alpha_dot, cl, cm`` arrays) and
    ``poincare`` (``alpha``, ``alpha_dot`` arrays)."""
    raw = _call("lco", "runs", progress, _native.lco, _case(case), wake_length, hold_semichords)
    _warn(raw)
    doc = dict(raw["doc"])
    doc["window"] = raw["window"]
    doc["poincare"] = raw["poincare"]
    return LcoResult(doc)


_BIFURCATION_SPEEDS = tuple(round(2.0 + 0.01 * k, 12) for k in range(26))
"""The command line's default speeds of ``bifurcation``: 2.0 to 2.25 by 0.01."""


def bifurcation(
    case: CaseLike = None,
    speeds: Sequence[float] = _BIFURCATION_SPEEDS,
    preset_angles: Optional[Sequence[float]] = None,
    direction: str = "both",
    wake_length: Optional[float] = None,
    hold_semichords: float = 40.0,
    flutter_search: bool = True,
    progress: bool = False,
) -> BifurcationResult:
    """Limit-cycle measures along the speed by continuation (``direction``
    ``"up"``, ``"down"`` or ``"both"``) for each preset angle (degrees;
    default the case's), as ``aeroflutter bifurcation``: a
    ``BifurcationResult``, the document of ``bifurcation.json`` (``results``,
    ``hopf``)."""
    raw = _call(
        "bifurcation", "points", progress, _native.bifurcation, _case(case),
        [float(v) for v in speeds],
        None if preset_angles is None else [float(a) for a in preset_angles],
        direction, wake_length, hold_semichords, flutter_search,
    )
    _warn(raw)
    return BifurcationResult(raw["doc"])


def study_plan(study: Union[str, "os.PathLike[str]"], out: Union[str, "os.PathLike[str]"]) -> dict[str, Any]:
    """Plans the study file ``study`` (``STUDY.toml``: ``[study]``,
    ``[set]``, ``[grid]``, ``[zip]``) into the directory ``out``, as
    ``aeroflutter study plan``: every point is checked first (an
    ``InputError`` names the point and the key). Returns ``points``,
    ``keys``, ``analysis`` and ``new`` (False when the same study was
    planned there already). Run it with ``aeroflutter study run OUT --all``
    or ``study submit OUT --slurm``."""
    return dict(_native.study_plan(os.fspath(study), os.fspath(out)))


def study_gather(dir: Union[str, "os.PathLike[str]"]) -> dict[str, Any]:
    """Gathers the study in ``dir``, as ``aeroflutter study gather`` without
    the figures: writes ``results.csv`` and ``results.json`` and returns
    ``columns``, ``rows`` (one dict per point: ``index``, the varied keys,
    ``status``, the headline numbers), ``missing`` and ``failed``."""
    return dict(_native.study_gather(os.fspath(dir)))


def __dir__() -> list[str]:
    """The package's public names (``__all__``), without its imports."""
    return sorted(__all__)
