"""The Python codec benchmark: every case measured and written, each median
inside its spread (figures only; nothing here depends on how fast they are)."""

from __future__ import annotations

import json
from pathlib import Path

from detrive_sim import bench_codec


def test_bench_codec_writes_every_case(tmp_path: Path, capsys) -> None:
    out = tmp_path / "codec.json"
    assert (
        bench_codec.main(
            ["--width", "32", "--height", "16", "--number", "3", "--repeats", "3", "--json", str(out)]
        )
        == 0
    )
    written = json.loads(out.read_text())
    assert (written["width"], written["height"]) == (32, 16)
    cases = [row["case"] for row in written["rows"]]
    assert cases == list(bench_codec._cases(32, 16))
    for row in written["rows"]:
        lo, hi = row["spread_us"]
        assert 0 < lo <= row["median_us"] <= hi
    printed = capsys.readouterr().out
    assert all(case in printed for case in cases)
