"""Text S1: the energy chain from chamber volume to flight time."""
from __future__ import annotations

import pandas as pd

from ..engine import figures as figs
from ..engine.registry import Choice, Q, analysis
from ..engine.result import Result
from ..physics import electrolysis as el

CURRENT_MODELS = ("faraday", "ohmic", "ohmic-onset")


@analysis("text-s1", params={
    "chamber_volume": Q("mm^3", "gas chamber volume (Text S1)", positive=True),
    "gas_temperature": Q("K", "temperature of the collected gas ('standard')", positive=True),
    "gas_pressure": Q("Pa", "pressure of the collected gas ('standard')", positive=True),
    "enthalpy": Q("kJ/mol", "enthalpy of water electrolysis ΔH", positive=True),
    "voltage": Q("V", "electrolysis voltage V", positive=True),
    "fill_time": Q("s", "time to fill the chamber T", positive=True),
    "plate_resistance": Q("ohm", "water resistance of the 0.2 mm plates", positive=True),
    "onset_voltage": Q("V", "voltage below which no current flows (for ohmic-onset)", min=0),
    "current_model": Choice(*CURRENT_MODELS, doc="which current enters E = V·I·T"),
    "battery_energy_density": Q("J/mg", "lithium battery energy density", positive=True),
    "hover_power": Q("mW", "power to hover", positive=True),
    "paper_measured_energy": Q("J", "the paper's stated E_meas (used only to show what it implies)", positive=True),
})
def energy_budget(ctx) -> Result:
    """Moles -> ideal energy -> charge -> measured energy -> efficiency -> battery mass -> flight time,
    for each reading of which current enters V·I·T."""
    p = ctx.p
    res = Result()
    n = el.water_moles_for_chamber(p["chamber_volume"], p["gas_pressure"], p["gas_temperature"])
    v_h2, v_o2 = el.split_stoichiometric(p["chamber_volume"])
    e_ideal = el.ideal_energy(n, p["enthalpy"])
    q = el.faraday_charge(n)
    currents = {
        "faraday": q / p["fill_time"],
        "ohmic": el.ohmic_current(p["voltage"], p["plate_resistance"]),
        "ohmic-onset": el.ohmic_current(p["voltage"], p["plate_resistance"], p["onset_voltage"]),
    }
    rows = []
    for model, i in currents.items():
        e = el.measured_energy(p["voltage"], i, p["fill_time"])
        rows.append({
            "current_model": model,
            "current_ma": i * 1e3,
            "charge_c": i * p["fill_time"],
            "faradaic_efficiency_pct": 100 * q / (i * p["fill_time"]) if i > 0 else float("nan"),
            "time_to_fill_s": q / i if i > 0 else float("inf"),
            "energy_j": e,
            "efficiency_pct": 100 * e_ideal / e,
            "battery_mass_mg": el.battery_mass(e, p["battery_energy_density"]) * 1e6,
            "flight_time_s": el.flight_time(e, p["hover_power"]),
        })
    alt = pd.DataFrame(rows)
    # what the paper's own 16 J implies
    i_paper = p["paper_measured_energy"] / (p["voltage"] * p["fill_time"])
    alt.loc[len(alt)] = {
        "current_model": "implied-by-paper-energy",
        "current_ma": i_paper * 1e3,
        "charge_c": i_paper * p["fill_time"],
        "faradaic_efficiency_pct": 100 * q / (i_paper * p["fill_time"]),
        "time_to_fill_s": q / i_paper,
        "energy_j": p["paper_measured_energy"],
        "efficiency_pct": 100 * e_ideal / p["paper_measured_energy"],
        "battery_mass_mg": el.battery_mass(p["paper_measured_energy"], p["battery_energy_density"]) * 1e6,
        "flight_time_s": el.flight_time(p["paper_measured_energy"], p["hover_power"]),
    }
    res.add_table("current_models", alt)

    chosen = alt.set_index("current_model").loc[p["current_model"]]
    e_meas = float(chosen["energy_j"])
    chain = pd.DataFrame([
        ("chamber volume", p["chamber_volume"] * 1e9, "mm^3", "Text S1"),
        ("hydrogen volume", v_h2 * 1e9, "mm^3", "2/3 of the chamber"),
        ("oxygen volume", v_o2 * 1e9, "mm^3", "1/3 of the chamber"),
        ("water split", n, "mol", "ideal gas at the assumed T, P"),
        ("ideal energy n*dH", e_ideal, "J", "perfect efficiency"),
        ("Faraday charge 2Fn", q, "C", "minimum charge"),
        (f"current ({p['current_model']})", float(chosen["current_ma"]), "mA", "assumption current_model"),
        ("energy V*I*T", e_meas, "J", f"V = {p['voltage']:g} V, T = {p['fill_time']:g} s"),
        ("efficiency", 100 * e_ideal / e_meas, "%", "ideal / V*I*T"),
        ("battery mass", float(chosen["battery_mass_mg"]), "mg", "at the stated energy density"),
        ("flight time", float(chosen["flight_time_s"]), "s", "at the stated hover power"),
    ], columns=["step", "value", "unit", "how"])
    res.add_table("energy_chain", chain)

    res.add_value("water_moles", n, "mol", description="water split to fill the chamber")
    res.add_value("ideal_energy", e_ideal, "J")
    res.add_value("faraday_charge", q, "C")
    res.add_value("faraday_current", currents["faraday"], "A")
    res.add_value("ohmic_current", currents["ohmic"], "A")
    res.add_value("measured_energy", e_meas, "J", description=f"V·I·T with current_model={p['current_model']}")
    res.add_value("efficiency", e_ideal / e_meas, "1")
    res.add_value("battery_mass", el.battery_mass(e_meas, p["battery_energy_density"]), "kg")
    res.add_value("flight_time", el.flight_time(e_meas, p["hover_power"]), "s")
    res.add_value("efficiency_from_paper_energy", e_ideal / p["paper_measured_energy"], "1")
    res.add_value("battery_mass_from_paper_energy",
                  el.battery_mass(p["paper_measured_energy"], p["battery_energy_density"]), "kg")
    res.add_value("flight_time_from_paper_energy", el.flight_time(p["paper_measured_energy"], p["hover_power"]), "s")
    res.add_value("paper_energy_implied_current", i_paper, "A")
    res.add_value("paper_energy_faradaic_efficiency", q / (i_paper * p["fill_time"]), "1")
    res.add_value("thermoneutral_voltage", el.thermoneutral_voltage(p["enthalpy"]), "V")
    res.add_value("voltage_efficiency_thermoneutral", el.thermoneutral_voltage(p["enthalpy"]) / p["voltage"], "1")

    fe = 100 * q / (i_paper * p["fill_time"])
    res.notes.append(
        f"Faraday's law needs {q:.3f} C to split {n:.3e} mol of water; at {p['voltage']:g} V that is "
        f"{p['voltage'] * q:.1f} J, the least V·I·T can be at that voltage. The paper's {p['paper_measured_energy']:g} J "
        f"implies {i_paper * 1e3:.1f} mA over {p['fill_time']:g} s = {i_paper * p['fill_time']:.2f} C, a Faradaic "
        f"efficiency of {fe:.0f} %, which is impossible (> 100 %): the stated numbers do not follow from each other.")
    res.notes.append(
        f"Ohm's law at {p['plate_resistance']:g} ohm gives {currents['ohmic'] * 1e3:.1f} mA "
        f"({currents['ohmic-onset'] * 1e3:.1f} mA above a {p['onset_voltage']:g} V onset), which would fill the "
        f"chamber in {q / currents['ohmic']:.0f} s ({q / currents['ohmic-onset']:.0f} s), not {p['fill_time']:g} s, "
        f"for {alt.loc[1, 'energy_j']:.0f} J ({alt.loc[2, 'energy_j']:.0f} J).")
    res.note_claim("s1-energy-16j", f"V·I·T with the Faraday current gives {alt.loc[0, 'energy_j']:.1f} J; with "
                   f"Ohm's law {alt.loc[1, 'energy_j']:.1f} J; 16 J needs {i_paper * 1e3:.1f} mA, "
                   f"i.e. {fe:.0f} % Faradaic efficiency.")

    def fig(result: Result):
        t = result.tables["current_models"]
        fig, axes = figs.new(1, 2, width=figs.DOUBLE * 0.75, height=2.4)
        labels = [m.replace("implied-by-paper-energy", "paper's\n16 J").replace("ohmic-onset", "ohmic\n-onset")
                  for m in t["current_model"]]
        x = list(range(len(t)))
        panels = [("energy_j", e_ideal, "C2", f"ideal nΔH = {e_ideal:.2f} J", "energy per take-off V·I·T (J)"),
                  ("time_to_fill_s", p["fill_time"], "k", f"stated fill time {p['fill_time']:g} s",
                   "time to fill the chamber (s)")]
        for ax, letter, (col, ref, color, ref_label, ylabel) in zip(axes, "AB", panels):
            ax.bar(x, t[col], color=["C0", "C1", "C1", "0.6"])
            ax.axhline(ref, color=color, ls="--", lw=0.9, label=ref_label)
            ax.set_ylim(0, 1.35 * t[col].max())
            ax.legend(loc="upper right")
            ax.set_xticks(x, labels, fontsize=6)
            ax.set_ylabel(ylabel)
            ax.set_xlabel("which current enters V·I·T")
            figs.panel_label(ax, letter)
        return fig

    res.add_figure("text_s1_energy_readings", fig)
    return res
