"""Figures, one module per supplementary text, each figure drawn only from stored results.

A figure is a function ``fig(stored) -> matplotlib Figure`` registered with
``@figure("EXPERIMENT-ID")``; ``stored`` is a :class:`beerepro.engine.store.reader.Stored`
(tables, values, typed params, manifest).  ``beerepro figures ID`` redraws them
from ``results/ID/`` without recomputing.
"""
