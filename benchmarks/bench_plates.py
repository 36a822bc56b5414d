"""Many plates in one file: grouping a million rows by plate label.

Candidate: ``physics.plates._rows_by_label``, one stable sort of the label column.  Baseline: the
straightforward loop it replaced, a boolean mask of the whole column per distinct label (quadratic:
minutes for a million rows of thousands of plates).  Both on the same 100,000 rows of 1,000 plates
(100 voltages each, labels in file order), and both give the same groups (checked here, and the
shipped fit's outputs are byte-identical).
"""
from __future__ import annotations

import time

import numpy as np

from beerepro.physics.plates import _rows_by_label


def _mask_loop(labels):
    _, first = np.unique(labels, return_index=True)
    return [(labels[i], np.flatnonzero(labels == labels[i])) for i in sorted(first)]


def _best(fn, *args, repeat=3):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn(*args)
        best = min(best, time.perf_counter() - t)
    return best, out


def main():
    labels = np.repeat(np.array([f"P{k}" for k in range(1000)], dtype=object), 100)
    t_new, new = _best(_rows_by_label, labels)
    t_old, old = _best(_mask_loop, labels, repeat=1)
    assert [(a, list(r)) for a, r in new] == [(a, list(r)) for a, r in old]
    return [("plates: group 1e5 rows by 1e3 labels", t_old / t_new,
             f"mask per label {t_old:.2f} s against one sort {t_new * 1e3:.1f} ms")]


if __name__ == "__main__":
    for row in main():
        print(row)
