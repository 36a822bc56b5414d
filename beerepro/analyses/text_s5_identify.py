"""Text S5: identify the model's unstated constants against every observation (experiment ``swim-identify``).

With ``search: false`` (the shipped spec, so ``run --all`` stays quick) the committed identified set
(experiments/data/swim_identified*.csv, written by ``beerepro identify swim``) is run again at every
observation and its samples give the sensitivity indices.  With ``search: true`` (what ``identify``
sets) the search runs: a Latin hypercube over every assumption with a range, local least-squares
refinement from the best samples, and RBD-FAST first-order indices of each observation.
Both models are identified: the paper's as printed (no wing added mass) and the shipped one.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pandas as pd

from beerepro.engine.fragility import sampling as smp
from beerepro.errors import SpecError
from beerepro.engine.spec.registry import Input, analysis
from beerepro.engine.store.result import Result
from beerepro.engine.spec.units import from_si, to_si
from ..params import choice, flag, integer, quantity
from ..physics.dynamics import runs
from ..physics.dynamics.kinematics import ITHETA
from ..physics.identify import observations as obs_mod, search
from ..physics.identify.observations import ObservationSettings
from ..plots import text_s5_identify as _figures  # noqa: F401  (registers the figures)
from .text_s5_sweep import SweepParams, swim_sweep
from .text_s5_swim import PLANFORM_INPUT, SwimParams

MODELS = (("paper", 0.0), ("added-mass", 1.0))  # wing_added_mass of each model
SET_COLUMNS = ("model", "parameter", "value", "unit", "range_low", "range_high")
INPUTS = {
    "identified": Input(SET_COLUMNS, doc="the identified set of each model (beerepro identify swim)",
                        text=("model", "parameter", "unit"), optional=True),
    "samples": Input(("model", "stage", "feasible"), doc="every sample of that search", numeric=(), optional=True),
}


@dataclass(frozen=True, kw_only=True)
class IdentifyParams(SwimParams, ObservationSettings):
    search: bool = flag("run the search (beerepro identify swim); false: check the committed identified set")
    samples: int = integer("Latin-hypercube samples per model", min=2, max=1_000_000)
    refine_starts: int = integer("best samples refined locally (least_squares)", min=0, max=1000)
    refine_evaluations: int = integer("model evaluations allowed per refinement", min=0, max=1_000_000)
    refine_dimensions: int = integer("most sensitive unknowns a refinement moves (0: all)", min=0, max=1000)
    paper_solver: str = choice(*runs.METHODS, doc="solver of the paper's model (no wing added mass); the shipped "
                               "model uses `solver`", default="RK45")
    paper_rtol: float = quantity("1", "relative tolerance of paper_solver", positive=True, max=1e-2, default=1e-4)
    screen_rtol: float = quantity("1", "relative tolerance of the screening and refinement runs (both models); "
                                  "the reference reruns use rtol / paper_rtol", positive=True, max=1e-2, default=1e-2)
    screen_paper_solver: str = choice(*runs.METHODS, doc="solver of the paper's model in the screening and "
                                      "refinement runs (the shipped model keeps `solver`)", default="ROS34PW2")
    confirm_samples: int = integer("best screened sets per model rerun at the reference settings; the identified "
                                   "set is the best of those", min=1, max=10_000, default=10)
    accuracy_samples: int = integer("further Latin-hypercube samples per model, drawn at random, rerun at the "
                                    "reference settings to measure the screening error", min=0, max=10_000, default=8)


def slug(unit: str) -> str:
    s = unit.replace("µ", "u").replace("*", "").replace("^", "").replace("/", "_per_").lower()
    return "" if unit == "1" else "_" + s


def unknowns(ctx) -> dict[str, tuple[float, float, str]]:
    """Every assumption of the spec with a range: name -> (low, high) in SI and its declared unit."""
    out = {}
    for name, a in ctx.resolved.spec.assumptions.items():
        if a.range is not None:
            unit = ctx.resolved.analysis.params[name].unit
            out[name] = (to_si(a.range[0], unit), to_si(a.range[1], unit), unit)
    return out


def _ranges(names, unk) -> list[smp.Range]:
    """The search box as the sampling module's ranges (SI; the default shown is the low end, unused)."""
    return [smp.Range(n, unk[n][0], unk[n][1], unk[n][0], unk[n][2]) for n in names]


def model_settings(p, w: float, screen: bool = False):
    """The spec of one model: wing_added_mass = w, and for the paper's model (w = 0) its own solver and rtol.

    ``screen``: the settings of the screening and refinement runs (``screen_rtol``, and
    ``screen_paper_solver`` for the paper's model), whose error the reference reruns measure.
    """
    if screen:
        return replace(p, wing_added_mass=w, rtol=p.screen_rtol,
                       solver=p.screen_paper_solver if w == 0 else p.solver)
    if w == 0:
        return replace(p, wing_added_mass=w, solver=p.paper_solver, rtol=p.paper_rtol)
    return replace(p, wing_added_mass=w)


def _run(ctx, p, models_values, keep=False, screen=False):
    """measure() of each (model factor, {name: SI}) through the sweep executor."""
    jobs = [(model_settings(p, w, screen), v, p, keep) for w, v in models_values]
    runs.warm_kernels()  # compile once here, not once per worker process
    return ctx.map(obs_mod.measure, jobs, stage="identify runs")


def _frame(model, stage, names, unk, X, measured, obs):
    d = {"model": model, "stage": stage}
    for j, n in enumerate(names):
        d[n + slug(unk[n][2])] = X[:, j] * from_si(1.0, unk[n][2])
    R = np.array([obs_mod.residuals(obs, m) for m in measured]).reshape(len(measured), len(obs))
    for o in obs:
        d[o.quantity + slug(o.unit)] = [m.get(o.quantity, np.nan) * from_si(1.0, o.unit) for m in measured]
    for k, o in enumerate(obs):
        d["residual_" + o.id] = R[:, k]
    d["feasible"] = np.all(R == 0, axis=1)
    d["status"] = [m["status"].split(":")[0] for m in measured]
    return pd.DataFrame(d)


def _sensitivity(model, df, names, unk, obs, seed):
    ranges = _ranges(names, unk)
    X = _si(df, names, unk)
    rows = []
    for o in obs:
        s = smp.rbd_fast_indices(ranges, X, df[o.quantity + slug(o.unit)].to_numpy(float), seed)
        rows += [{"model": model, "observation": o.id, "parameter": n, "S1": s["S1"][j], "S1_conf": s["S1_conf"][j]}
                 for j, n in enumerate(names)]
    return pd.DataFrame(rows)


def _search(ctx, p, names, unk, obs):
    """Screening (Latin hypercube), refinement, then reference reruns of the best and of a random subset.

    The screening and refinement run at ``screen_rtol``; rows of stage ``reference`` rerun a screened
    row (``of_sample``) at the reference settings (``rtol``, ``paper_solver``/``paper_rtol``): the best
    ``confirm_samples`` screened sets and ``accuracy_samples`` random ones.  Only reference rows are
    eligible as the identified set; the pairs give the screening error (:func:`accuracy`).
    """
    ranges = _ranges(names, unk)
    X = smp.latin_hypercube(ranges, p.samples, ctx.seed)
    meas = _run(ctx, p, [(w, dict(zip(names, x))) for _, w in MODELS for x in X], screen=True)
    frames, sens = [], []
    for i, (model, w) in enumerate(MODELS):
        df = _frame(model, "lhs", names, unk, X, meas[i * len(X):(i + 1) * len(X)], obs)
        s = _sensitivity(model, df, names, unk, obs, ctx.seed)
        sens.append(s)
        score = s.groupby("parameter")["S1"].max().reindex(names).fillna(0).to_numpy()
        dims = list(np.argsort(-score, kind="stable")[:p.refine_dimensions or len(names)])
        R = df[[c for c in df if c.startswith("residual_")]].to_numpy()
        order = np.argsort(search.total(R), kind="stable")
        for k in [k for k in order[:p.refine_starts] if search.total(R[k:k + 1])[0] > 0]:
            seen: list[tuple[np.ndarray, dict]] = []

            def evaluate(us, w=w, seen=seen):
                xs = [smp.from_unit(u, ranges) for u in us]
                m = _run(ctx, p, [(w, dict(zip(names, x))) for x in xs], screen=True)
                seen.extend(zip(xs, m))
                return [obs_mod.residuals(obs, mm) for mm in m]
            search.refine(evaluate, smp.to_unit(X[k], ranges), dims=dims, max_evaluations=p.refine_evaluations)
            if seen:
                df = pd.concat([df, _frame(model, f"refine-{k}", names, unk, np.array([x for x, _ in seen]),
                                           [m for _, m in seen], obs)], ignore_index=True)
        df = df.assign(sample=np.arange(len(df)), of_sample=-1)
        frames.append(pd.concat([df, _reference(ctx, p, model, w, df, names, unk, obs)], ignore_index=True))
    return pd.concat(frames, ignore_index=True), pd.concat(sens, ignore_index=True)


def _reference(ctx, p, model, w, df, names, unk, obs):
    """The ``reference`` rows of one model: its best screened rows and a seeded random subset of its
    Latin-hypercube rows, rerun at the reference settings."""
    ok = df[df["status"] == "ok"]
    R = ok[["residual_" + o.id for o in obs]].to_numpy(float)
    near = obs[0]
    dev = np.abs(ok[near.quantity + slug(near.unit)].to_numpy(float) - near.target * from_si(1.0, near.unit))
    best = list(ok["sample"].to_numpy()[np.lexsort((np.nan_to_num(dev, nan=np.inf), search.total(R)))]
                [:p.confirm_samples])
    rest = [k for k in ok.loc[ok["stage"] == "lhs", "sample"] if k not in best]
    rng = np.random.default_rng([ctx.seed, int(w * 1000), 7])
    picks = best + sorted(rng.choice(rest, size=min(p.accuracy_samples, len(rest)), replace=False).tolist())
    if not picks:
        return df.iloc[:0]
    X = _si(df.set_index("sample").loc[picks], names, unk)
    m = _run(ctx, p, [(w, dict(zip(names, x))) for x in X])
    ref = _frame(model, "reference", names, unk, X, m, obs)
    return ref.assign(sample=len(df) + np.arange(len(ref)), of_sample=picks)


def accuracy(samples: pd.DataFrame, obs) -> pd.DataFrame:
    """The screening error of each observation, from the ``reference`` rows and the screened rows they rerun.

    Columns: model, observation, pairs, max_abs_error, median_abs_error, unit, scale (the residual's unit:
    the tolerance of the observation), max_error_over_scale, verdict_flips (pairs whose met/unmet differs).
    """
    rows = []
    for model, _ in MODELS:
        d = samples[samples["model"] == model]
        ref = d[d["stage"] == "reference"]
        scr = d.set_index("sample").loc[ref["of_sample"]] if len(ref) else d.iloc[:0]
        for o in obs:
            col, f = o.quantity + slug(o.unit), from_si(1.0, o.unit)
            a, b = ref[col].to_numpy(float), scr[col].to_numpy(float)
            e = np.abs(a - b)
            e = e[np.isfinite(e)]
            flips = int(np.sum((ref["residual_" + o.id].to_numpy() == 0) != (scr["residual_" + o.id].to_numpy() == 0)))
            mx = float(e.max()) if e.size else float("nan")
            rows.append({"model": model, "observation": o.id, "pairs": int(len(ref)), "max_abs_error": mx,
                         "median_abs_error": float(np.median(e)) if e.size else float("nan"), "unit": o.unit,
                         "scale": o.scale * f, "max_error_over_scale": mx / (o.scale * f), "verdict_flips": flips})
    return pd.DataFrame(rows)


def _best_rows(df, names, unk, obs):
    """The identified set of each model: fewest residual, ties to the ascent speed nearest its target."""
    rows = []
    near = obs[0]
    for model, w in MODELS:
        d = df[df["model"] == model]
        R = d[["residual_" + o.id for o in obs]].to_numpy(float)
        k = search.best_index(R, d[near.quantity + slug(near.unit)].to_numpy(float), near.target * from_si(1.0, near.unit))
        for n in names:
            f = from_si(1.0, unk[n][2])
            rows.append((model, n, float(f"{d.iloc[k][n + slug(unk[n][2])]:.10g}"), unk[n][2], unk[n][0] * f,
                         unk[n][1] * f))
        rows.append((model, "wing_added_mass", w, "1", w, w))
    return pd.DataFrame(rows, columns=list(SET_COLUMNS))


def _committed(ctx):
    if "identified" not in ctx.data or "samples" not in ctx.data:
        raise SpecError("no identified set to check: run `beerepro identify swim` first (it writes "
                        "experiments/data/swim_identified.csv and swim_identified_samples.csv)", key="inputs")
    return ctx.data["identified"], ctx.data["samples"]


@analysis("swim-identify", params=IdentifyParams, inputs=INPUTS)
def swim_identify(ctx) -> Result:
    """Search (or check) the box of unstated constants for sets meeting every swimming and flying observation."""
    p: IdentifyParams = ctx.params
    unk = unknowns(ctx)
    names = list(unk)
    obs = obs_mod.observations(p)
    if p.search:
        samples, sens = _search(ctx, p, names, unk, obs)
        best = _best_rows(samples[samples["stage"] == "reference"], names, unk, obs)
    else:
        best, samples = _committed(ctx)
        missing = [n for n in names if n + slug(unk[n][2]) not in samples.columns]
        if missing:
            raise ctx.data_error("samples", f"the committed identification has no column for {', '.join(missing)}, "
                                 "an unknown of this spec: rerun `beerepro identify swim`", key=missing[0])
        sens = pd.concat([_sensitivity(m, samples[(samples["model"] == m) & (samples["stage"] == "lhs")], names, unk,
                                       obs, ctx.seed) for m, _ in MODELS], ignore_index=True)
    sets = [(w, identified_values(best, model)) for model, w in MODELS]
    again = _run(ctx, p, sets, keep=True)  # the identified sets run again at every observation
    res = Result()
    res.add_table("samples", samples)
    res.add_table("best", best)
    cover = {m: smp.largest_gap(smp.to_unit(_si(samples[(samples["model"] == m) & (samples["stage"] == "lhs")],
                                                  names, unk), _ranges(names, unk))) for m, _ in MODELS}
    _report(res, p, samples, again, obs, cover)
    res.add_table("sensitivity", sens)
    if "of_sample" in samples.columns:
        acc = accuracy(samples, obs)
        res.add_table("accuracy", acc)
        for r in acc.itertuples():
            res.add_value(f"screen_error_{r.observation.replace('-', '_')}_{r.model.replace('-', '_')}",
                          r.max_error_over_scale, description="largest screening error of this observation over "
                          "the reference reruns, in units of its tolerance")
    return _calibrated(res)


def _si(df, names, unk) -> np.ndarray:
    """The unknowns of sample rows ``df`` in SI, columns in ``names`` order."""
    return np.column_stack([df[n + slug(unk[n][2])].to_numpy(float) / from_si(1.0, unk[n][2]) for n in names])


def _report(res: Result, p, samples, again, obs, cover) -> None:
    rows, traj = [], []
    for (model, _), m in zip(MODELS, again):
        r = obs_mod.residuals(obs, m)
        for o, ri in zip(obs, r):
            f = from_si(1.0, o.unit)
            rows.append({"model": model, "observation": o.id, "target": o.target * f, "tolerance": o.tolerance * f,
                         "best_value": m.get(o.quantity, np.nan) * f, "unit": o.unit, "satisfied": bool(ri == 0)})
        for tag, f in (("swim", p.swim_frequency), ("high", p.high_frequency)):
            sim = m.get("sims", {}).get(tag)
            if sim is not None:
                traj.append(pd.DataFrame({"model": model, "frequency_hz": f, "t_s": sim.t, "z_mm": sim.q[:, 2] * 1e3,
                                          "pitch_deg": np.degrees(sim.q[:, ITHETA])}))
        key = model.replace("-", "_")
        d = samples[samples["model"] == model]
        R = d[["residual_" + o.id for o in obs]].to_numpy(float)
        sat = R == 0
        lhs = d[d["stage"] == "lhs"]
        ref = d[d["stage"] == "reference"]
        checked = ref if len(ref) else d  # sets run at the reference settings (all rows in older searches)
        res.add_value(f"feasible_{key}", float(checked["feasible"].astype(bool).any()), basis="calibrated",
                      description="1 if some sample of the box meets every observation at the reference settings")
        res.add_value(f"best_feasible_{key}", float(np.all(r == 0)), basis="calibrated")
        res.add_value(f"best_total_residual_{key}", float(np.sum(r ** 2)), basis="calibrated")
        res.add_value(f"samples_{key}", float(len(lhs)))
        res.add_value(f"box_largest_gap_{key}", cover[model], description="widest stretch of any unknown's range "
                      "(fraction of it) holding no Latin-hypercube sample")
        res.add_value(f"feasible_fraction_{key}", float(lhs["feasible"].astype(bool).mean()), basis="calibrated")
        for o, ri in zip(obs, r):
            res.add_value(f"best_meets_{o.id.replace('-', '_')}_{key}", float(ri == 0), basis="calibrated")
        pairs = search.conflicts(sat)
        never = [o.id for k, o in enumerate(obs) if not sat[:, k].any()]
        best_r = ", ".join(f"{o.id} {ri:.3g}" for o, ri in zip(obs, r))
        screened = d[d["stage"] != "reference"]
        evidence = (f"{len(lhs)} Latin-hypercube samples ({int((lhs['status'] == 'ok').sum())} ran) and "
                    f"{len(screened) - len(lhs)} refinement points (no range has an empty stretch wider than "
                    f"{100 * cover[model]:.2g} % of it); {int(screened['feasible'].astype(bool).sum())} meet every "
                    f"observation as screened")
        if len(ref):
            evidence += (f", and {int(ref['feasible'].astype(bool).sum())} of the {len(ref)} sets rerun at the "
                         f"reference settings")
        evidence += f". Residuals of the identified set (0 = met): {best_r}."
        if pairs:
            evidence += " No sample meets both of: " + "; ".join(f"{obs[i].id} and {obs[j].id}" for i, j in pairs) + "."
        if never:
            evidence += " No sample meets: " + ", ".join(never) + "."
        res.note_claim(f"identify-feasible-{model}", evidence)
        res.notes.append(f"Model {model}: {evidence}")
    res.add_table("observations", pd.DataFrame(rows))
    res.add_table("trajectories", pd.concat(traj, ignore_index=True) if traj else pd.DataFrame(
        columns=["model", "frequency_hz", "t_s", "z_mm", "pitch_deg"]))


# ----------------------------------------------------------------------------- the sweep under the identified set


@dataclass(frozen=True, kw_only=True)
class SweepIdentifiedParams(SweepParams):
    model: str = choice(*(m for m, _ in MODELS), doc="which model's identified set the sweep runs")


class _Under:
    """The sweep's context with every point (and the base parameters) under the identified ``values``."""

    def __init__(self, ctx, values: dict):
        self._ctx, self._values = ctx, values
        self.params = replace(ctx.params, **values)

    def points(self):
        return [replace(q, **self._values) for q in self._ctx.points()]

    def __getattr__(self, name):
        return getattr(self._ctx, name)


def _calibrated(res: Result) -> Result:
    """Every value here rests on a parameter set fitted to the paper's observations: basis ``calibrated``
    (the engine adds what it records on top: a user's data would still win), fitted to every observation
    the identification fits, so a claim of one of them is a round trip."""
    for v in res.values.values():
        if v.basis in ("paper", "assumed"):
            v.basis = "calibrated"
    res.fitted(obs_mod.observation_ids())
    return res


def identified_values(table: pd.DataFrame, model: str) -> dict[str, float]:
    """The identified set of ``model`` (rows of swim_identified.csv) in SI, by parameter name."""
    b = table[table["model"] == model]
    if b.empty:
        raise SpecError(f"the identified set has no rows for model {model!r}", key="model", param="model")
    return {r.parameter: to_si(f"{float(r.value)!r} {r.unit}" if r.unit != "1" else float(r.value), r.unit)
            for r in b.itertuples()}


@analysis("swim-sweep-identified", params=SweepIdentifiedParams, inputs={"identified": INPUTS["identified"],
                                                                         **PLANFORM_INPUT}, sweeps=True)
def swim_sweep_identified(ctx) -> Result:
    """The swim-sweep experiment (Text S5, S7.2) run under an identified set of experiments/data/swim_identified.csv."""
    if "identified" not in ctx.data:
        raise SpecError("no identified set: run `beerepro identify swim` first", key="inputs")
    values = identified_values(ctx.data["identified"], ctx.params.model)
    res = swim_sweep(_Under(ctx, values))
    t = res.tables["sweep"]
    band = t.loc[t["stable"].astype(bool), "frequency_hz"]
    res.add_value("stable_band_low", float(band.min()) if len(band) else float("nan"), "Hz", basis="calibrated")
    res.add_value("stable_band_high", float(band.max()) if len(band) else float("nan"), "Hz", basis="calibrated")
    res.notes.insert(0, f"Every point runs under the identified set of the {ctx.params.model} model "
                        f"({len(values)} constants from experiments/data/swim_identified.csv).")
    return _calibrated(res)
