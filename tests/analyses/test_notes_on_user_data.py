"""Notes that are true on the user's data: a fit of every fit experiment on a file of one's own names no
synthetic, calibrated or shipped data in its claims' notes, and every number a note prints is the spec's own
text or a value or parameter of that run (in some unit a note uses)."""
from __future__ import annotations

import math
import re

import pandas as pd
import pytest
import yaml

import beerepro
from beerepro.engine.spec.data import header_lines

from ..conftest import EXPERIMENTS

FITS = sorted(p.stem for p in EXPERIMENTS.glob("*.yaml") if yaml.safe_load(p.read_text()).get("fit"))
#: columns a user's file keeps as they are: labels, counts, and the geometry's points
KEEP = {"frame", "quantity", "plate", "trial", "group", "point", "component"}
#: the units a note writes numbers in, as factors from SI
SCALES = (1.0, 1e3, 1e6, 1e9, 1e-3, 100.0, 180 / math.pi, 1e2)
#: what a note may not say of a user's run ("not the shipped spec's own run" is the engine saying whose run it is)
WORDS = re.compile(r"synthetic|calibrated|shipped (?:data|traces?|files?|labels|trials|sweeps)|generator", re.IGNORECASE)
NUMBER = re.compile(r"(?<![\w.])[-+−]?\d+(?:\.\d+)?(?:e[-+]?\d+)?")


def _user_file(src, dst, factor: float):
    """A copy of ``src`` without its comment lines, every measured column scaled by ``factor``."""
    df = pd.read_csv(src, skiprows=len(header_lines(src)))
    for col in df.columns:
        if col not in KEEP and pd.api.types.is_float_dtype(df[col]):
            df[col] = df[col] * factor
    df.to_csv(dst, index=False)
    return dst


def _fit(exp: str, tmp_path, factor: float = 1.07):
    spec = yaml.safe_load((EXPERIMENTS / f"{exp}.yaml").read_text())
    data = {}
    for name, entry in spec["inputs"].items():
        if name == "geometry":  # the robot's shape: a user gives their own, and its scale is not the labels'
            continue
        data[name] = _user_file(EXPERIMENTS / entry["path"], tmp_path / f"{name}.csv", factor)
    return spec, beerepro.fit(exp, data, write=False)


def _texts(spec) -> str:
    """Everything the spec itself says (templates, claims, tolerances): numbers quoted from it are its own."""
    return yaml.safe_dump(spec, allow_unicode=True)


def _numbers_of(out) -> list[float]:
    nums = [float(v) for v in out.values.values() if isinstance(v, (int, float)) and math.isfinite(v)]
    for v in out.resolved.params.values():
        if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v):
            nums.append(float(v))
    return nums


def _explained(token: str, known: list[float], own_text: str) -> bool:
    if re.search(rf"(?<![\d.]){re.escape(token.lstrip('+−-'))}(?![\d])", own_text):
        return True
    x = float(token.replace("−", "-"))
    digits = token.lstrip("+−-").split("e")[0]
    places = len(digits.split(".")[1]) if "." in digits else 0
    half = 0.5 * 10 ** -places * (10 ** int(token.split("e")[1]) if "e" in token else 1)
    for v in known:
        for s in SCALES:
            for y in (v * s, abs(v) * s, v * s / (1 - v * s) if v * s != 1 else math.nan):
                if abs(abs(y) - abs(x)) <= half * 1.0001 + 1e-12 * abs(x):
                    return True
    return False


@pytest.mark.slow
@pytest.mark.parametrize("exp", FITS)
def test_a_fit_on_ones_own_file_says_nothing_of_shipped_data(tmp_path, exp):
    spec, out = _fit(exp, tmp_path)
    notes = out.claims[["claim_id", "note"]].fillna("")
    said = {r.claim_id: WORDS.findall(r.note) for r in notes.itertuples() if WORDS.search(r.note)}
    assert not said, f"{exp} on a user's file: {said}"


@pytest.mark.slow
@pytest.mark.parametrize("exp", FITS)
def test_every_number_of_a_note_is_the_runs_or_the_specs(tmp_path, exp):
    spec, out = _fit(exp, tmp_path)
    known, own = _numbers_of(out), _texts(spec)
    stray = {}
    for r in out.claims.fillna("").itertuples():
        bad = [t for t in NUMBER.findall(r.note) if not _explained(t, known, own)]
        if bad:
            stray[r.claim_id] = bad
    assert not stray, f"{exp}: numbers in notes that are neither the run's nor the spec's: {stray}"


def test_the_number_check_catches_a_number_from_nowhere():
    assert _explained("163.5", [0.0001635], "")      # 163.5 mg from 1.635e-4 kg
    assert _explained("3.5", [], "tolerance abs: 3.5")
    assert not _explained("15.9", [0.0001635], "8–15 mg")


@pytest.mark.slow
def test_components_heavier_than_the_robot_are_said_so_not_as_a_negative_shortfall(tmp_path):
    spec, out = _fit("table-s1", tmp_path, factor=1.25)
    text = " ".join(out.result.notes) + " ".join(out.claims["note"].fillna(""))
    assert "less than the smallest sum: the table holds more than the robot" in text
    assert not re.search(r"-\d+(\.\d+)? mg", text), text
    # the robot masses are the paper's numbers: a user's own changes notes.md, never a claim's note
    mine = beerepro.fit("table-s1", {"data": EXPERIMENTS / "data" / "table_s1_components.csv"},
                        {"model_robot_mass": "190 mg"}, write=False)
    assert "Table S2's model is 190 mg" in " ".join(mine.result.notes)
    assert "190" not in " ".join(mine.claims["note"].fillna(""))
    assert list(mine.claims["paper_value"]) == ["175", "170"]
