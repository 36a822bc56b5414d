"""Paths the operating system cannot take, and an empty one, are one located line with exit status 2 and
nothing written, for every command that takes them."""
import os

import pytest

from ..engine.refusal import refused


def test_an_empty_results_path_is_refused_not_read_as_the_current_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    line = refused(["run", "fig-s4", "--results", ""], tmp_path)
    assert line.startswith("error: --results:") and "empty" in line
    assert not (tmp_path / "fig-s4").exists()


@pytest.mark.parametrize("args", [
    lambda long: ["run", "fig-s4", "--results", long],
    lambda long: ["fit", "plate-resistance", "--data", long + ".csv"],
    lambda long: ["report", "--results", long],
])
def test_a_name_longer_than_the_system_allows_is_one_line(tmp_path, args):
    long = str(tmp_path / ("x" * (os.pathconf(str(tmp_path), "PC_NAME_MAX") + 10)))
    line = refused(args(long), tmp_path)
    assert "too long" in line and "characters" in line
