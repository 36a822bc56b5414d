"""Text the command line prints: pure formatting of plain data (no beerepro imports, no I/O)."""
from __future__ import annotations



def _allowed(p: dict) -> str:
    a = p["allowed"]
    if a["choices"]:
        return "one of " + ", ".join(a["choices"])
    unit = f" {p['unit']}" if p["unit"] and p["unit"] != "1" else ""
    parts = []
    if a["min"] is not None:
        parts.append(("> " if a["exclusive_min"] else "≥ ") + f"{a['min']:g}{unit}")
    if a["max"] is not None:
        parts.append(f"≤ {a['max']:g}{unit}")
    return ", ".join(parts)


def _param_line(p: dict, tag: str = "") -> str:
    """Meaning, allowed values and source of one parameter, in one line."""
    bits = []
    if p["assumption"]:
        rng = f" range {p['range'][0]} – {p['range'][1]};" if p.get("range") else ""
        bits.append(f"ASSUMPTION{tag}:{rng} source: {p['source']}")
    else:
        bits.append((p["doc"] or p.get("description") or "") + tag)
        if p.get("source"):
            bits.append(f"[source: {p['source']}]")
    allowed = _allowed(p)
    if allowed:
        bits.append(f"({allowed})")
    return " ".join(b for b in bits if b)


def _input_line(i: dict) -> str:
    opt = " (optional)" if i["optional"] else ""
    doc = f"; {i['doc']}" if i["doc"] else ""
    return f"columns {', '.join(_column_text(i, c) for c in i['columns'])}{opt}{doc}"


def _column_text(i: dict, col: str) -> str:
    """A column as ``fit --help`` lists it: its name, and the plausible range the reader holds it to."""
    if col not in i.get("ranges", {}):
        return col
    lo, hi, unit = i["ranges"][col]
    whole = ", whole" if col in i.get("whole", ()) else ""
    return f"{col} [{lo:g} to {hi:g} {unit}{whole}]"


def _claims_records(claims) -> list[dict]:
    """Claims as JSON-safe records (NaN -> null)."""
    if claims is None or not len(claims):
        return []
    import json  # start-up time: only the JSON output needs it

    return json.loads(claims.to_json(orient="records"))


def columns(head: tuple[str, ...], rows: list[tuple], width: int = 40) -> str:
    """A plain aligned table; cells longer than ``width`` are cut."""
    table = [head] + [tuple(str(x) for x in r) for r in rows]
    widths = [min(max(len(t[i]) for t in table), width) for i in range(len(head))]
    return "\n".join("  ".join(x[:width].ljust(w) for x, w in zip(t, widths)).rstrip() for t in table)


def show_text(d: dict) -> str:
    """``beerepro show``: an experiment described by :func:`beerepro.api.describe`."""
    out = [f"{d['id']}: {d['title']}", f"source: {d['source']}", f"analysis: {d['analysis']}", f"spec: {d['spec']}",
           "", "parameters:"]
    for p in d["parameters"]:
        tag = " [--set]" if p["overridden"] else ""
        out.append(f"  {p['name']:<26} {p['text']:<20} {_param_line(p, tag)}")
    if d["sweep"]:
        out.append("sweep:")
        out += [f"  {k}: {text}" for k, text in d["sweep"].items()]
    if d["inputs"]:
        out.append("inputs:")
        for i in d["inputs"]:
            where = f"{i['path']} ({i['basis']})" if i["path"] else "none shipped"
            out += [f"  {i['name']}: {where}", f"    {_input_line(i)}"]
    out += [f"seed: {d['seed']}", f"claims: {len(d['claims'])}"]
    return "\n".join(out)


def fit_help(formatter, name: str, d: dict) -> None:
    """The sections ``beerepro fit NAME --help`` adds: NAME's data inputs and parameters as options."""
    rows = [(f"--{i['name'].replace('_', '-')} FILE", f"{_input_line(i)} (shipped: {i['path'] or 'none'})")
            for i in d["inputs"]]
    with formatter.section(f"Data inputs of {name} (each its own option)"):
        formatter.write_dl(rows)
    rows = [(f"--{p['name'].replace('_', '-')} VALUE", f"{p['text']}: {_param_line(p)}") for p in d["parameters"]]
    with formatter.section(f"Parameters of {name} (--NAME VALUE or --set NAME=VALUE; value as shipped)"):
        formatter.write_dl(rows)
