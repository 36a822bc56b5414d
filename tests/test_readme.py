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
    import shutil

    import pandas as pd

    tool = _tool()
    data = REPO / "experiments" / "data"
    for f in ("swim_identified_samples.csv", "swim_identified.csv", "swim_identified.json"):
        shutil.copy(data / f, tmp_path / f)
    s = pd.read_csv(tmp_path / "swim_identified_samples.csv")
    s.loc[s["model"] == "paper", [c for c in s.columns if c.startswith("residual_")]] = 0.0
    s.to_csv(tmp_path / "swim_identified_samples.csv", index=False)
    text = tool.render(tmp_path)
    screened = s["stage"] != "reference"
    ok = int(((s["model"] == "paper") & (s["status"] == "ok") & screened).sum())
    runs = "screened runs" if (~screened).any() else "runs"
    assert f"**paper's model (no wing added mass)**: {ok} of {ok} {runs} meet every observation" in text
    assert "The best set meets all of them." in text
    if (~screened).any():  # the reference reruns are counted apart, and their error is tabulated
        ref = int(((s["model"] == "paper") & (s["status"] == "ok") & ~screened).sum())
        assert f"Of the {ref} sets rerun at the reference settings, {ref} meet every observation." in text
        assert "Screening error" in text
