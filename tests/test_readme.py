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
    """Mark the paper model's reference reruns feasible and the block says so; mark every start converged
    with none feasible and it says infeasible on converged evidence; otherwise undecided."""
    import shutil

    import pandas as pd

    tool = _tool()
    data = REPO / "experiments" / "data"
    names = ("swim_identified_samples.csv", "swim_identified.csv", "swim_identified.json", "swim_identified_starts.csv",
             "swim_identified_front.csv", "swim_identified_pilot.csv")
    for f in names:
        shutil.copy(data / f, tmp_path / f)
    s = pd.read_csv(tmp_path / "swim_identified_samples.csv")
    paper_ref = (s["model"] == "paper") & (s["stage"] == "reference")
    s.loc[paper_ref, "feasible"] = True
    s.to_csv(tmp_path / "swim_identified_samples.csv", index=False)
    text = tool.render(tmp_path)
    assert f"**paper's model (no wing added mass)**: feasible. {int(paper_ref.sum())} of the {int(paper_ref.sum())}" in text
    s.loc[s["model"] == "paper", "feasible"] = False
    s.loc[s["model"] == "paper", "objective"] = 1.5
    s.to_csv(tmp_path / "swim_identified_samples.csv", index=False)
    st = pd.read_csv(tmp_path / "swim_identified_starts.csv")
    st.loc[st["model"] == "paper", "stop"] = "tolfun"
    st.to_csv(tmp_path / "swim_identified_starts.csv", index=False)
    assert "**paper's model (no wing added mass)**: no feasible set, on converged evidence" in tool.render(tmp_path)
    st.loc[st["model"] == "paper", "stop"] = "budget"
    st.to_csv(tmp_path / "swim_identified_starts.csv", index=False)
    assert "**paper's model (no wing added mass)**: undecided." in tool.render(tmp_path)
