"""The README's Text S5 findings are rendered from the committed identified set, not typed in."""
import importlib.util
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location("readme_text_s5", REPO / "tools" / "readme_text_s5.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_readme_text_s5_block_is_the_rendering_of_the_committed_identification():
    tool = _tool()
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert tool.splice(readme, tool.render()) == readme, "run: python tools/readme_text_s5.py"


@pytest.mark.slow
def test_the_rendering_follows_the_data(tmp_path):
    """The block states the check run's conclusion (its feasible_<model> value, the bound's included) with the
    numbers of the committed search: mark the paper model feasible and its reruns feasible and it says so; mark
    it infeasible with every start converged, and it says infeasible on converged evidence; infeasible with
    starts on their budget, and it names the bound; undecided otherwise."""
    import shutil

    import pandas as pd

    tool = _tool()
    data = REPO / "experiments" / "data"
    for f in data.glob("swim_identified*"):
        shutil.copy(f, tmp_path / f.name)
    for f in ("values-baseline.csv", "claims-baseline.csv"):
        shutil.copy(REPO / "experiments" / f, tmp_path / f)
    values = tmp_path / "values-baseline.csv"
    v = pd.read_csv(values)
    at = (v["experiment"] == "swim-identify") & (v["name"] == "feasible_paper")

    def decided(x):
        v.loc[at, "value"] = x
        v.to_csv(values, index=False)
        return tool.render(tmp_path, values)

    s = pd.read_csv(tmp_path / "swim_identified_samples.csv")
    paper_ref = (s["model"] == "paper") & (s["stage"] == "reference")
    s.loc[paper_ref, "feasible"] = True
    s.to_csv(tmp_path / "swim_identified_samples.csv", index=False)
    n = int(paper_ref.sum())
    assert f"**paper's model (no wing added mass)**: feasible. {n} of the {n}" in decided(1.0)
    s.loc[s["model"] == "paper", "feasible"] = False
    s.to_csv(tmp_path / "swim_identified_samples.csv", index=False)
    st = pd.read_csv(tmp_path / "swim_identified_starts.csv")
    st.loc[st["model"] == "paper", "stop"] = "tolfun"
    st.to_csv(tmp_path / "swim_identified_starts.csv", index=False)
    assert "**paper's model (no wing added mass)**: no feasible set, on converged evidence" in decided(0.0)
    st.loc[st["model"] == "paper", "stop"] = "budget"
    st.to_csv(tmp_path / "swim_identified_starts.csv", index=False)
    assert "on the converged evidence of the bound below" in decided(0.0)
    assert "**paper's model (no wing added mass)**: undecided." in decided(float("nan"))
