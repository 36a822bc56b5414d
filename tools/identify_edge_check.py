"""Rerun the bound's sets with the drive solved at the lower edge of Fig. S2 A's band, at the reference settings.

    .venv/bin/python tools/identify_edge_check.py [--model paper] [--above 0.5]

The bound (swim-identify-pitch-bound) minimises the 9 Hz pitch amplitude with the drive solved below the band's
edge, so its sets cannot meet Fig. S2 A as committed.  This script takes each of its reference reruns of
``--model`` that meets the bound's pitch limit, solves the drive for the band's lower edge plus ``--above``
percent (to 1/10 of that margin), and measures every observation at swim-identify's reference settings,
with the lift in air read as the median over tiny drive changes, as swim-identify judges it.  It prints one
line per set and, for each set meeting every observation of the new design, the `beerepro run swim --set ...`
arguments that reproduce it.  Nothing is written: it is the check a search started from the bound's sets
would make, not a committed result (swim-identify's conclusion counts only the sets of its own committed
search).
"""
from __future__ import annotations

import argparse
import sys

import numpy as np
import pandas as pd


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="paper", choices=("paper", "added-mass"))
    ap.add_argument("--above", type=float, default=0.5, help="percent above the band's lower edge to solve for")
    a = ap.parse_args(argv)

    from beerepro.analyses import text_s5_identify as T
    from beerepro.engine.run import runner, sweep
    from beerepro.engine.spec.units import from_si
    from beerepro.physics.identify import observations as ob, workflow as wf

    resolved = runner.prepare("swim-identify", {})

    class _Ctx:
        pass

    ctx = _Ctx()
    ctx.resolved = resolved
    unk = T.unknowns(ctx)
    names = list(unk)
    p = T.IdentifyParams(**{k: v for k, v in resolved.params.items() if k in T.IdentifyParams.__dataclass_fields__})
    w = dict(T.MODELS)[a.model]
    data = resolved.path.parent / "data" / "swim_identified_pitch-bound_samples.csv"
    si = T.in_si(pd.read_csv(data), T.sample_units(names, unk))
    ref = si[(si["model"] == a.model) & (si["stage"] == "reference")
             & (si["pitch_amplitude_9hz_deg"] <= p.pitch_limit)]
    edge = p.target_ascent_speed - p.ascent_tolerance
    target = edge * (1 + a.above / 100)
    spec = wf.model_settings(p, w)
    jobs, picks = [], []
    for _, row in ref.iterrows():
        vals = {n: float(row[n + T.slug(unk[n][2])]) for n in names if n != wf.DRIVE}
        sp = ob.SolvedPoint(target, edge * a.above / 1000, unk[wf.DRIVE][0], unk[wf.DRIVE][1], lazy_bound=np.inf,
                            guess=float(row[wf.DRIVE + T.slug("uN*m")]))
        jobs.append((spec, vals, p, sp))
        picks.append((int(row["sample"]), vals))
    pool = sweep.ProcessExecutor()
    measured = pool.map(ob.measure_solved, jobs)
    changes = tuple(p.lift_perturbation * np.linspace(-1, 1, p.lift_runs))
    spreads = pool.map(ob.lift_spread, [(spec, {**v, wf.DRIVE: m.get("drive", np.nan)}, p, changes)
                                        for (_, v), m in zip(picks, measured)])
    for (k, vals), m, ls in zip(picks, measured, spreads):
        m = dict(m, lift_to_weight_air=ls["median"])
        f, v = ob.search_judgement(p, m, p.duration)
        new = all(v[o] == 0 for o in ob.SEARCH_CONSTRAINTS) and f <= 1.0
        print(f"sample {k}: drive {from_si(m.get('drive', np.nan), 'uN*m'):.4g} uN*m "
              f"({m.get('drive', np.nan) / p.rated_torque:.3g} x rated), 9 Hz ascent "
              f"{from_si(m['ascent_speed_swim'], 'cm/s'):.4g} cm/s, pitch amplitude "
              f"{from_si(m['pitch_amplitude_swim'], 'deg'):.4g} deg (bound {from_si(p.pitch_limit, 'deg'):g}), "
              f"lift/weight median {ls['median']:.3g} ({ls['p05']:.3g}-{ls['p95']:.3g}); "
              f"violations {', '.join(f'{o} {x:.3g}' for o, x in v.items() if x)}; "
              f"meets every observation of the new design: {'yes' if new else 'no'}")
        if new:
            sets = {**vals, wf.DRIVE: m["drive"]}
            args = " ".join(f"--set '{n}={from_si(x, unk[n][2])!r} {unk[n][2]}'" if unk[n][2] != "1"
                            else f"--set '{n}={x!r}'" for n, x in sets.items())
            print(f"  beerepro run swim --set wing_added_mass={w:g} --set frequency=9Hz {args}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
