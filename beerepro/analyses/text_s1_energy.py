"""Text S1: the energy chain from chamber volume to flight time (experiment ``text-s1``)."""
from __future__ import annotations

import pandas as pd

from beerepro.engine.spec.registry import analysis
from beerepro.engine.store.quantities import fmt_q
from beerepro.engine.store.result import Result
from ..physics import electrolysis as el
from ..plots import text_s1_energy as _figures  # noqa: F401  (registers the figure)


def _row(r: el.CurrentReading) -> dict:
    return {"current_model": r.model, "current_ma": r.current, "charge_c": r.charge,
            "faradaic_efficiency_pct": r.faradaic_efficiency, "time_to_fill_s": r.time_to_fill,
            "energy_j": r.energy, "efficiency_pct": r.efficiency,
            "battery_mass_mg": r.battery_mass, "flight_time_s": r.flight_time}


ROW_UNITS = {"current_ma": "mA", "faradaic_efficiency_pct": "%", "efficiency_pct": "%", "battery_mass_mg": "mg"}


@analysis("text-s1", params=el.EnergyParams)
def energy_budget(ctx) -> Result:
    """Moles -> ideal energy -> charge -> measured energy -> efficiency -> battery mass -> flight time,
    for each reading of which current enters V·I·T."""
    p: el.EnergyParams = ctx.params
    sol = el.solve(p)
    n, e_ideal, q, ch, paper = sol.water_moles, sol.ideal_energy, sol.faraday_charge, sol.chosen, sol.paper
    ohm, onset = sol.reading("ohmic"), sol.reading("ohmic-onset")
    res = Result()
    res.add_table("current_models", pd.DataFrame([_row(r) for r in sol.readings]), units=ROW_UNITS)
    res.add_table("energy_chain", pd.DataFrame([
        ("chamber volume", p.chamber_volume, "mm^3", "Text S1"),
        ("hydrogen volume", sol.hydrogen_volume, "mm^3", "2/3 of the chamber"),
        ("oxygen volume", sol.oxygen_volume, "mm^3", "1/3 of the chamber"),
        ("water split", n, "mol", "ideal gas at the assumed T, P"),
        ("ideal energy n*dH", e_ideal, "J", "perfect efficiency"),
        ("Faraday charge 2Fn", q, "C", "minimum charge"),
        (f"current ({p.current_model})", ch.current, "mA", "assumption current_model"),
        ("energy V*I*T", ch.energy, "J", f"V = {p.voltage:g} V, T = {p.fill_time:g} s"),
        ("efficiency", ch.efficiency, "%", "ideal / V*I*T"),
        ("battery mass", ch.battery_mass, "mg", "at the stated energy density"),
        ("flight time", ch.flight_time, "s", "at the stated hover power"),
    ], columns=["step", "value", "unit", "how"]), row_units={"value": "unit"})

    res.add_value("water_moles", n, "mol", description="water split to fill the chamber")
    res.add_value("ideal_energy", e_ideal, "J")
    res.add_value("faraday_charge", q, "C")
    res.add_value("faraday_current", sol.reading("faraday").current, "A")
    res.add_value("ohmic_current", ohm.current, "A")
    res.add_value("measured_energy", ch.energy, "J", description=f"V·I·T with current_model={p.current_model}")
    res.add_value("efficiency", ch.efficiency, "1")
    res.add_value("battery_mass", ch.battery_mass, "kg")
    res.add_value("flight_time", ch.flight_time, "s")
    res.add_value("efficiency_from_paper_energy", paper.efficiency, "1")
    res.add_value("battery_mass_from_paper_energy", paper.battery_mass, "kg")
    res.add_value("flight_time_from_paper_energy", paper.flight_time, "s")
    res.add_value("paper_energy_implied_current", paper.current, "A")
    res.add_value("paper_energy_faradaic_efficiency", paper.faradaic_efficiency, "1")
    res.add_value("thermoneutral_voltage", sol.thermoneutral_voltage, "V")
    res.add_value("voltage_efficiency_thermoneutral", sol.voltage_efficiency, "1")

    fe = fmt_q(paper.faradaic_efficiency, "%", ".0f")
    res.notes.append(
        f"Faraday's law needs {q:.3f} C to split {n:.3e} mol of water; at {p.voltage:g} V that is "
        f"{p.voltage * q:.1f} J, the least V·I·T can be at that voltage. The paper's {p.paper_measured_energy:g} J "
        f"implies {fmt_q(paper.current, 'mA', '.1f')} over {p.fill_time:g} s = {paper.charge:.2f} C, a Faradaic "
        f"efficiency of {fe}, which is impossible (> 100 %): the stated numbers do not follow from each other.")
    res.notes.append(
        f"Ohm's law at {p.plate_resistance:g} ohm gives {fmt_q(ohm.current, 'mA', '.1f')} "
        f"({fmt_q(onset.current, 'mA', '.1f')} above a {p.onset_voltage:g} V onset), which would fill the "
        f"chamber in {ohm.time_to_fill:.0f} s ({onset.time_to_fill:.0f} s), not {p.fill_time:g} s, "
        f"for {ohm.energy:.0f} J ({onset.energy:.0f} J).")
    res.explain("measured_energy", f"V·I·T with the Faraday current gives {sol.reading('faraday').energy:.1f} J; "
                   f"with Ohm's law {ohm.energy:.1f} J; 16 J needs {fmt_q(paper.current, 'mA', '.1f')}, "
                   f"i.e. {fe} Faradaic efficiency.")
    return res
