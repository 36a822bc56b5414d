"""Checks over every shipped experiment and synthetic data set (whoever added them)."""
import shlex

import pytest

from beerepro.engine.run import runner
from beerepro.engine.spec import spec as spec_mod
from beerepro.synthetic import GENERATORS, _load, generate

from .conftest import EXPERIMENTS

SPECS = sorted(EXPERIMENTS.glob("*.yaml"))


@pytest.mark.parametrize("path", SPECS, ids=[p.stem for p in SPECS])
def test_spec_resolves_and_is_documented(path):
    r = runner.prepare(path)
    s = r.spec
    assert s.id == path.stem, "the file name is the experiment id"
    for name, a in s.assumptions.items():
        assert a.source.strip(), name
    for c in s.claims:
        assert c.claim.strip() and c.where.strip()
    for name, entry in s.inputs.items():
        p = r.inputs[name]
        first = p.read_text(encoding="utf-8").splitlines()[0]
        if entry.synthetic:
            assert "SYNTHETIC" in first.upper(), f"{p} must say it is synthetic in its first line"
            assert entry.generator and entry.generator.startswith("beerepro generate "), name


def _synthetic_inputs():
    out = []
    for path in SPECS:
        spec, _, _ = spec_mod.load(path)
        for name, entry in spec.inputs.items():
            if entry.synthetic:
                out.append(pytest.param(path, entry, id=f"{path.stem}:{name}"))
    return out


@pytest.mark.parametrize("path,entry", _synthetic_inputs())
def test_synthetic_file_regenerates_byte_for_byte(tmp_path, path, entry):
    argv = shlex.split(entry.generator)[2:]
    name = argv[0]
    seed = int(argv[argv.index("--seed") + 1]) if "--seed" in argv else None
    out = generate(name, out=tmp_path / "regen.csv", seed=seed)
    shipped = (path.parent / entry.path)
    assert out.read_bytes() == shipped.read_bytes(), f"{shipped} differs from `{entry.generator}`"


def test_every_generator_has_its_shipped_file():
    _load()
    for name, (_, default_path, _) in GENERATORS.items():
        assert (EXPERIMENTS / default_path).is_file(), name


#: the Text S5 experiments that simulate the same robot: their assumptions (value, range, source) and
#: the stated model constants they share must be one and the same, or the identified set, the sweep and
#: the hover check would each describe a different robot
TEXT_S5 = ("swim", "swim-sweep", "hover", "swim-identify", "swim-sweep-identified", "swim-identify-fig-s2",
           "swim-identify-movies", "swim-identify-body-added-mass", "swim-identify-actuator-cap")
#: params that legitimately differ between those experiments (what is run, not what is simulated)
RUN_PARAMS = {"frequency", "duration", "fluid_density", "steady_periods", "samples_per_period", "solver", "rtol",
              "initial_roll", "initial_pitch", "initial_yaw", "backend"}


def _text_s5_entries(kind):
    out = {}
    for sid in TEXT_S5:
        spec, _, _ = spec_mod.load(EXPERIMENTS / f"{sid}.yaml")
        entries = getattr(spec, kind)
        out[sid] = {k: (v.model_dump() if hasattr(v, "model_dump") else v) for k, v in entries.items()}
    return out


def test_text_s5_experiments_share_one_set_of_assumptions():
    by_spec = _text_s5_entries("assumptions")
    ref = by_spec["swim"]
    for sid, entries in by_spec.items():
        assert set(entries) == set(ref), f"{sid}.yaml: assumptions differ from swim.yaml: " \
                                         f"{sorted(set(entries) ^ set(ref))}"
        for name, entry in entries.items():
            assert entry == ref[name], f"{sid}.yaml: assumption {name} differs from swim.yaml"


@pytest.mark.slow
def test_text_s5_experiments_share_the_stated_constants():
    by_spec = _text_s5_entries("params")
    ref = by_spec["swim"]
    for sid, entries in by_spec.items():
        for name in (set(entries) & set(ref)) - RUN_PARAMS:
            assert entries[name]["value"] == ref[name]["value"], f"{sid}.yaml: {name} differs from swim.yaml"
