"""results/report.html: the claims report as one self-contained page (figures as data URIs, no network).

Per supplementary text: the claims table (where, paper value, computed ± resolution, verdict,
robustness, basis, depends_on), the assumptions ledger (value, range, source, the claims that rest on
each), the findings, and the figures beside the paper's captions.
"""
from __future__ import annotations

import base64
import html
import os
import re
from pathlib import Path

import pandas as pd

from beerepro.engine.claims.claims import BASIS_ORDER, VERDICTS
from beerepro.engine.claims.conclusions import feeds
from beerepro.engine.report.collect import accepted_run
from beerepro.engine.store.layout import experiments_dir

STYLE = """body{font-family:system-ui,sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}
.wide{overflow-x:auto;max-width:100%}nav ul{columns:2 16em;margin:.3em 0 1em}
table{border-collapse:collapse;width:100%;margin:.5em 0 1.5em;font-size:.86em}td{overflow-wrap:break-word;min-width:3.5em}
th,td{border:1px solid #ccc;padding:3px 6px;vertical-align:top;text-align:left}th{background:#f0f0f0}
.reproduced{background:#e3f4e3}.discrepancy{background:#fde9d9}.erratum{background:#fbd3d3}
.not-checkable{background:#eee}.holds{background:#e3f4e3}.changes{background:#fbd3d3}.undecided{background:#eee}figure{display:flex;gap:1em;align-items:flex-start;margin:1em 0}
figure img{max-width:55%;border:1px solid #ddd}figcaption{font-size:.85em}h2{border-bottom:2px solid #444}
@media (max-width:700px){body{margin:1em auto}figure{flex-direction:column}figure img{max-width:100%}
table{font-size:.78em}}"""


#: the environment variable naming the supplement's text, whose figure captions report.html shows
SUPPLEMENT_ENV = "BEEREPRO_SUPPLEMENT"


def _e(x) -> str:
    return html.escape(str(x))


def paper_captions() -> dict[str, str]:
    """``{"S4": caption}`` from the supplement's text, which beerepro does not ship (it is the paper's):
    read from the file that ``$BEEREPRO_SUPPLEMENT`` names, and only from there (no captions without it)."""
    env = os.environ.get(SUPPLEMENT_ENV)
    path = Path(env) if env else None
    if path is None or not path.is_file():
        return {}
    out = {}
    for line in path.read_text(encoding="utf-8", errors="replace").splitlines():
        m = re.match(r"^Fig\. S(\d+)\. (.+)$", line.strip())
        if m and len(m.group(2)) > len(out.get(m.group(1), "")):
            out[m.group(1)] = m.group(2).replace("**", "")
    return out


def computed_cell(r: dict) -> str:
    v, res = str(r.get("computed_value", "")), str(r.get("resolution", "") or "")
    try:
        v = f"{float(v):.6g}"
    except ValueError:
        pass
    return f"{v} ± {res}" if res else v


def _text(x) -> str:
    """A cell as text: missing (None, NaN after a concat of frames with and without the column) is ''."""
    return "" if x is None or (isinstance(x, float) and x != x) else str(x)


def claims_rows(df: pd.DataFrame) -> list[dict]:
    rows = []
    for r in df.to_dict("records"):
        u = "" if r.get("unit") in ("1", "", None) else f" {r['unit']}"
        rows.append({"claim": r["claim_id"], "where": r.get("where", ""), "paper value": f"{r['paper_value']}{u}",
                     "computed ± resolution": computed_cell(r) + u, "verdict": r["verdict"],
                     "robustness": (_text(r.get("robustness")) or "—") + (" FRAGILE" if _text(r.get("fragility")) else ""),
                     "basis": r["basis"],
                     "depends_on": (r.get("depends_on") or "—").replace(";", ", "), "note": r.get("note", "")})
    return rows


def ledger_rows(spec, df: pd.DataFrame) -> list[dict]:
    rows = []
    for name, a in spec.assumptions.items():
        deps = [r["claim_id"] for r in df.to_dict("records") if name in str(r.get("depends_on", "")).split(";")]
        rows.append({"assumption": name, "value": a.value, "range": f"{a.range[0]} – {a.range[1]}" if a.range else "",
                     "source": a.source, "claims that depend on it": ", ".join(deps) or "—"})
    return rows


def _table(rows: list[dict], verdict_col: str | None = None) -> str:
    if not rows:
        return "<p>None.</p>"
    cols = list(rows[0])
    out = ['<div class="wide"><table><tr>' + "".join(f"<th>{_e(c)}</th>" for c in cols) + "</tr>"]
    for r in rows:
        cls = f' class="{_e(r[verdict_col])}"' if verdict_col else ""
        out.append(f"<tr{cls}>" + "".join(f"<td>{_e(r[c])}</td>" for c in cols) + "</tr>")
    return "\n".join(out) + "</table></div>"


_PART = re.compile(r"\b(Text|Table|Fig\.|Movie)\s*S(\d+)")
_KIND_ORDER = {"Text": 0, "Table": 1, "Fig.": 2, "Movie": 3}


def section_of(spec) -> tuple[tuple[int, int], str]:
    """(sort key, heading) of the supplement part an experiment belongs to: the first Text/Table/Fig./Movie
    S-number its source names, so that "Text S5; Text S7.2" and "Text S5, Text S7.2" are one section
    (Text S5) and the sections run in the paper's order."""
    m = _PART.search(spec.source.section or "") or _PART.search(spec.source.text())
    if m is None:
        return (10 ** 6, 0), spec.source.section or "Other"
    return (int(m.group(2)), _KIND_ORDER[m.group(1)]), f"{m.group(1)} S{m.group(2)}"


def _anchor(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def _figures(root: Path, spec, captions: dict[str, str]) -> str:
    out = []
    m = re.search(r"S(\d+)", spec.source.figure or "")
    cap = captions.get(m.group(1), "") if m else ""
    for png in sorted((root / spec.id / "figures").glob("*.png")):
        data = base64.b64encode(png.read_bytes()).decode("ascii")
        text = f"<b>{_e(png.stem)}</b> (recomputed). " + (f"Paper, Fig. S{m.group(1)}: {_e(cap)}" if cap else "")
        out.append(f'<figure><img alt="{_e(png.stem)}" src="data:image/png;base64,{data}">'
                   f"<figcaption>{text}</figcaption></figure>")
    return "\n".join(out)


def counts_table(claims: pd.DataFrame) -> pd.DataFrame:
    t = pd.crosstab(claims["verdict"], claims["basis"]) if len(claims) else pd.DataFrame()
    t = t.reindex(index=list(VERDICTS), columns=list(BASIS_ORDER), fill_value=0)
    t["total"] = t.sum(axis=1)
    return t


CONCLUSIONS_INTRO = (
    "Each conclusion of the supplement that the checked claims bear on, decided on the paper's own numbers, on "
    "the recomputed values and, where the recomputation corrects a number, on the corrected reading "
    "(experiments/ledger/conclusions.yaml says which claims and which rule). **holds**: the recomputation "
    "supports it; **changes**: the paper's reading supports it and the recomputed one does not; **undecided**: "
    "a value it needs is missing or NaN. *fragile* names the claims it rests on whose verdicts flip inside the "
    "assumptions' ranges.")


def conclusions_rows(decided: pd.DataFrame) -> list[dict]:
    return [{"conclusion": r["conclusion"], "where": r["where"], "rests on": r["rests_on"], "paper": r["paper"],
             "recomputed": r["recomputed"], "corrected": r["corrected"] or "—", "status": r["status"],
             "fragile": r["fragile"] or "—"} for r in decided.to_dict("records")]


def _bears(bears: dict, experiment: str, claim: str) -> str:
    """`` Bears on: <a>conclusion</a> (status), …`` for a finding, or nothing."""
    on = bears.get(f"{experiment}/{claim}")
    if not on:
        return ""
    return " Bears on: " + ", ".join(f'<a href="#conclusions">{_e(x)}</a>' for x in on) + "."


def _conclusions(decided) -> str:
    if decided is None or not len(decided):
        return ""
    rows = conclusions_rows(decided)
    return ("<h2 id=\"conclusions\">Conclusions: does a mismatch change what the paper concludes?</h2>"
            f"<p>{_e(CONCLUSIONS_INTRO.replace('**', '').replace('*', ''))}</p>" + _table(rows, "status"))


def render(root: Path, claims: pd.DataFrame, specs, intro: str, decided=None) -> str:

    captions = paper_captions()
    # figures only of the runs the claims come from (shipped default runs, up to date)
    shown = {s.id for s in specs if accepted_run(root, s.id, experiments_dir() / f"{s.id}.yaml") == "ok"}
    by_id = {s.id: s for s in specs}
    bears = feeds(decided) if decided is not None and len(decided) else {}
    groups: dict[tuple, list] = {}
    for s in specs:
        key, heading = section_of(s)
        groups.setdefault((key, heading), []).append(s)
    order = sorted(groups)
    toc = ['<nav><h2>Contents</h2><ul>', '<li><a href="#conclusions">Conclusions</a></li>' if decided is not None
           and len(decided) else "", '<li><a href="#counts">Counts</a></li>']
    for key, heading in order:
        toc.append(f'<li><a href="#{_anchor(heading)}">{_e(heading)}</a>: ' + ", ".join(
            f'<a href="#{_e(s.id)}">{_e(s.id)}</a>' for s in groups[(key, heading)]) + "</li>")
    toc.append("</ul></nav>")
    counts = counts_table(claims).reset_index().rename(columns={"index": "verdict"})
    body = [f"<h1>beerepro claims report</h1><p>{_e(intro)}</p>", "".join(toc), _conclusions(decided),
            '<h2 id="counts">Counts</h2>' + _table(counts.to_dict("records"), "verdict")]
    for key, heading in order:
        members = groups[(key, heading)]
        body.append(f'<h2 id="{_anchor(heading)}">{_e(heading)}</h2>')
        for s in members:
            df = claims[claims["experiment"] == s.id] if len(claims) else claims
            body.append(f"<h3 id=\"{_e(s.id)}\">{_e(s.id)} — {_e(s.title)}</h3><p>Source: {_e(s.source.text())}.</p>")
            if not s.claims:
                body.append("<p>This experiment states no claims of its own: it draws "
                            + ("its figures (below)." if s.id in shown else "figures, once it has run.") + "</p>")
            elif not len(df):
                body.append("<p>No claims computed: not run yet, or its results are stale (run it again).</p>")
            else:
                body.append("<h4>Claims</h4>" + _table(claims_rows(df), "verdict"))
                if "sampled" in df.columns and _text(df["sampled"].iloc[0]):
                    frag = [f"<li><b>{_e(r['claim_id'])}</b>: {_e(r['fragility'])}</li>"
                            for r in df.to_dict("records") if _text(r.get("fragility"))]
                    body.append(f"<p>Fragility over the assumptions' ranges: {_e(df['sampled'].iloc[0])}.</p>"
                                + (f"<ul>{''.join(frag)}</ul>" if frag else ""))
                bad = [r for r in claims_rows(df) if r["verdict"] in ("discrepancy", "erratum")]
                body.append("<h4>Findings</h4>" + ("<ul>" + "".join(
                    f"<li><b>{_e(r['claim'])}</b> ({_e(r['verdict'])}, basis {_e(r['basis'])}): paper "
                    f"{_e(r['paper value'])}, computed {_e(r['computed ± resolution'])}. {_e(r['note'])}"
                    + _bears(bears, s.id, r["claim"]) + "</li>"
                    for r in bad) + "</ul>" if bad else "<p>None.</p>"))
            if s.assumptions:
                body.append("<h4>Assumptions (not stated in the paper)</h4>" + _table(ledger_rows(by_id[s.id], df)))
            figs = _figures(root, s, captions) if s.id in shown else ""
            if figs:
                body.append("<h4>Figures</h4>" + figs)
    return ("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"><title>beerepro claims report</title>"
            f"<style>{STYLE}</style></head><body>" + "\n".join(body) + "</body></html>\n")


def write(root: Path, claims: pd.DataFrame, specs, decided, intro: str) -> Path:
    out = root / "report.html"
    tmp = out.with_suffix(".html.tmp")
    tmp.write_text(render(root, claims, specs, intro, decided), encoding="utf-8")
    tmp.replace(out)
    return out
