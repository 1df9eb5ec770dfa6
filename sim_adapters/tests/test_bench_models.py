"""agent/tools/bench_models.py's rounds: the sides take turns and the ratio
is the median of each round's (nothing is timed: the sides' outputs are
made up here)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from conftest import load_script

bench_models = load_script("agent/tools/bench_models.py")


def _side(median_ms: float, rss: float = 100.0) -> dict[str, Any]:
    row = {"batch": 8, "median_ms": median_ms, "min_ms": median_ms - 1, "max_ms": median_ms + 1}
    return {"rows": [row], "parameters": 10, "gflops_per_frame": 0.5, "peak_rss_mib": rss}


def test_the_sides_take_turns_and_the_first_alternates(monkeypatch: pytest.MonkeyPatch) -> None:
    calls: list[str] = []
    monkeypatch.setattr(bench_models, "bench", lambda command: calls.append(command[0]) or _side(1.0))
    runs = bench_models.take_turns({"a": ["a"], "b": ["b"], "c": ["c"]}, 3)
    assert calls == ["a", "b", "c", "b", "c", "a", "c", "a", "b"]
    assert {name: len(r) for name, r in runs.items()} == {"a": 3, "b": 3, "c": 3}


def test_the_ratio_is_the_median_of_the_rounds(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    # tch's rounds: 10, 30, 12 ms; PyTorch's: 20, 20, 15 ms. Each round's
    # ratio: 0.5, 1.5, 0.8 -> 0.8; the ratio of the medians would be 12 / 20.
    times = {"model": iter([10.0, 30.0, 12.0]), "twin.py": iter([20.0, 20.0, 15.0])}
    rss = iter(range(100, 200))

    def fake(command: list[str]) -> dict[str, Any]:
        side = "twin.py" if command[1].endswith("twin.py") else "model"
        return _side(next(times[side]), next(rss))

    monkeypatch.setattr(bench_models, "bench", fake)
    out = tmp_path / "train.json"
    bench_models.main(
        ["--train", "--configs", "compact", "--batch", "8", "--rounds", "3", "--json", str(out)]
    )
    figures = json.loads(out.read_text())
    assert figures["rounds"] == 3
    (row,) = figures["results"]
    assert row["ratio_each"] == pytest.approx([0.5, 1.5, 0.8])
    assert row["ratio"] == pytest.approx(0.8)
    # Each side's time: the median of its rounds' medians.
    assert row["tch_ms"] == 12.0
    assert row["pytorch_ms"] == 20.0
    assert row["tch_range_ms"] == [9.0, 31.0]
    assert row["unfolded_ratio"] is None  # training times no unfolded side
    with pytest.raises(SystemExit):
        bench_models.main(["--rounds", "0"])
