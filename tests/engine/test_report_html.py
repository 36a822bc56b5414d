"""results/report.html: self-contained, every computed claim present, every image decodes."""
import base64
import io
from html.parser import HTMLParser

import pandas as pd
import pytest

import beerepro
from beerepro.engine.claims.baseline import BASELINE_NAME
from beerepro.engine.report import markdown as report_mod
from beerepro.engine.store.layout import experiments_dir


class _Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.cells, self.imgs, self.links = [], [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.imgs.append(a["src"])
        if "href" in a or tag in ("script", "link"):
            self.links.append((tag, a))

    def handle_data(self, data):
        self.cells.append(data)


@pytest.mark.slow
@pytest.mark.figures
def test_html_report_is_self_contained_and_complete(results, tmp_path, monkeypatch):
    sup = tmp_path / "supplement.txt"
    sup.write_text("Fig. S4. Surface tension influence on height of the gas collection chamber. (B) Height.\n")
    monkeypatch.setenv("BEEREPRO_SUPPLEMENT", str(sup))
    for e in ("fig-s4", "table-s1"):
        beerepro.run(e, results=results)
    rep = beerepro.report(results)
    page = _Page()
    page.feed((results / "report.html").read_text(encoding="utf-8"))
    text = "\n".join(page.cells)
    base = pd.read_csv(experiments_dir() / BASELINE_NAME, keep_default_na=False, dtype=str)
    for r in base[base["experiment"].isin(["fig-s4", "table-s1"])].itertuples():
        assert r.claim_id in page.cells, r.claim_id
    assert "Surface tension influence on height" in text  # the paper's caption beside the figure
    assert "contact_angle" in text and "—" in text  # ledger, and the robustness slot before a fragility run
    # no script, stylesheet or link to fetch: the only links are the contents' anchors within the page
    assert all(tag == "a" and a.get("href", "").startswith("#") for tag, a in page.links)
    anchors = {a["href"][1:] for _, a in page.links}
    assert {"counts", "fig-s4", "table-s1"} <= anchors
    html_text = (results / "report.html").read_text(encoding="utf-8")
    for a in anchors:
        assert f'id="{a}"' in html_text, a  # every link has its target
    assert 'name="viewport"' in html_text
    assert page.imgs
    from matplotlib.image import imread

    for src in page.imgs:
        assert src.startswith("data:image/png;base64,")
        img = imread(io.BytesIO(base64.b64decode(src.split(",", 1)[1])), format="png")
        assert img.shape[0] > 100 and img.shape[1] > 100
    md = rep.path.read_text()
    assert "computed ± resolution" in md and "robustness" in md and "depends_on" in md


def test_robustness_is_shown_when_claims_have_it():
    from beerepro.engine.report.html import claims_rows

    df = pd.DataFrame([{"claim_id": "c", "where": "w", "paper_value": "3", "computed_value": "2.5", "unit": "1",
                        "verdict": "discrepancy", "basis": "assumed", "depends_on": "a;b", "resolution": "0.01",
                        "robustness": "0.75", "note": ""}])
    row = claims_rows(df)[0]
    assert row["robustness"] == "0.75" and row["computed ± resolution"] == "2.5 ± 0.01"
    assert row["depends_on"] == "a, b"


def test_claims_rows_take_missing_robustness_and_fragility_as_empty():
    """Frames with and without fragility columns concatenate to NaN cells; the rows must still render."""
    import pandas as pd

    from beerepro.engine.report.html import claims_rows

    df = pd.concat([pd.DataFrame([{"claim_id": "a", "paper_value": "1", "computed_value": "1", "unit": "1",
                                   "verdict": "reproduced", "basis": "paper"}]),
                    pd.DataFrame([{"claim_id": "b", "paper_value": "1", "computed_value": "2", "unit": "1",
                                   "verdict": "discrepancy", "basis": "assumed", "robustness": "0.25",
                                   "fragility": "fragile: flips"}])], ignore_index=True)
    rows = {r["claim"]: r for r in claims_rows(df)}
    assert rows["a"]["robustness"] == "—"
    assert rows["b"]["robustness"] == "0.25 FRAGILE"


def test_sections_follow_the_paper_and_merge_one_part():
    from types import SimpleNamespace as NS

    from beerepro.engine.report.html import section_of

    def spec(section):
        return NS(source=NS(section=section, text=lambda: section))

    keys = [section_of(spec(x)) for x in ("Text S7.2", "Text S5; Text S7.2", "Text S5, Text S7.2", "Table S1",
                                          "Text S1", "Text S4")]
    assert keys[1] == keys[2] and keys[1][1] == "Text S5"
    assert [h for _, h in sorted(keys)] == ["Text S1", "Table S1", "Text S4", "Text S5", "Text S5", "Text S7"]
