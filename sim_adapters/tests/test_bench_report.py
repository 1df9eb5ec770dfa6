"""bench/report.py's judgement of the bridge and policy goals, on figures
written here (nothing is timed)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import load_script

report = load_script("bench/report.py")


def _bridge(**extra: object) -> dict[str, object]:
    # Medians: raw 0.30 ms, bridge 0.35 ms (1.17x of the medians).
    figures: dict[str, object] = {
        "raw_p50_ms": 0.30,
        "bridge_p50_ms": 0.35,
        "ratio_p50": 0.35 / 0.30,
        "ratio_p99": 1.5,
        "raw_shm_p50_ms": 0.20,
        "bridge_shm_p50_ms": 0.22,
        "ratio_shm_p50": 1.1,
        "ratio_shm_p99": 1.4,
    }
    figures.update(extra)
    return figures


def test_the_bridge_goal_is_judged_on_each_repeats_own_ratio(tmp_path: Path) -> None:
    # The repeats' own ratios say 1.25x where the medians say 1.17x.
    bridge = _bridge(
        paired_ratio_p50=1.25,
        paired_ratio_p50_each=[1.1, 1.25, 1.3],
        paired_ratio_p99=1.6,
        paired_ratio_shm_p50=1.05,
        paired_ratio_shm_p50_each=[1.0, 1.05, 1.1],
        paired_ratio_shm_p99=1.3,
        spin_paired_ratio_p50=0.98,
        thread_paired_ratio_shm_p50=1.15,
    )
    (tmp_path / "bridge.json").write_text(json.dumps(bridge))
    off, on = report.bridge_goals(tmp_path)
    assert off["met"] is False
    assert "1.25x [repeats 1.10, 1.25, 1.30]" in off["figure"]
    assert "--spin-us: 0.98x" in off["figure"]
    assert "(p99 1.60x)" in off["figure"]
    assert on["met"] is True
    assert "1.05x [repeats 1.00, 1.05, 1.10]" in on["figure"]
    assert "spin" not in on["figure"]
    assert "as a network runs: 1.15x" in on["figure"]
    assert "network" not in off["figure"]


def test_the_bridge_goal_is_judged_on_the_native_runtime_where_it_ran(tmp_path: Path) -> None:
    # The adapters' default runtime: native 1.15x, with the Python runtime's 1.40x beside it.
    bridge = _bridge(
        paired_ratio_p50=1.4,
        paired_ratio_p99=1.6,
        paired_ratio_shm_p50=1.35,
        paired_ratio_shm_p99=1.5,
        bridge_native_p50_ms=0.345,
        native_ratio_p50=1.15,
        native_paired_ratio_p50=1.15,
        native_paired_ratio_p50_each=[1.1, 1.15, 1.2],
        native_paired_ratio_p99=1.3,
        bridge_native_shm_p50_ms=0.25,
        native_ratio_shm_p50=1.25,
        native_paired_ratio_shm_p50=1.25,
        native_paired_ratio_shm_p99=1.45,
    )
    (tmp_path / "bridge.json").write_text(json.dumps(bridge))
    off, on = report.bridge_goals(tmp_path)
    assert off["met"] is True
    assert off["figure"].startswith(
        "native runtime: p50 0.345 ms vs raw 0.300 ms: 1.15x [repeats 1.10, 1.15, 1.20]"
    )
    assert "[Python runtime: 1.40x]" in off["figure"]
    assert "(p99 1.30x)" in off["figure"]
    assert on["met"] is False
    assert "1.25x [Python runtime: 1.35x]" in on["figure"]
    assert "on / off shared memory: 0.72x" in on["figure"]  # the native row's 0.25 / 0.345


def test_a_bridge_run_without_pairs_is_judged_on_the_medians(tmp_path: Path) -> None:
    (tmp_path / "bridge.json").write_text(json.dumps(_bridge()))
    off, on = report.bridge_goals(tmp_path)
    assert off["met"] is True
    assert ": 1.17x (p99 1.50x)" in off["figure"]
    assert on["met"] is True


def test_the_per_vehicle_goal_reports_the_share_of_the_matmul(tmp_path: Path) -> None:
    rows = [
        {"batch": b, "ratio": 0.8, "tch_ms_per_frame": ms, "tch_gflops_per_s": rate}
        for b, ms, rate in ((1, 6.0, 60.0), (4, 3.0, 120.0), (16, 3.0, 150.0))
    ]
    (tmp_path / "models-sweep.json").write_text(json.dumps({"results": rows, "matmul_peak_gflops": 150.0}))
    _, falling = report.policy_goals(tmp_path)
    assert falling["met"] is False  # flat from batch 4
    assert falling["figure"].endswith("of a 150 GFLOP/s fp32 matmul: b1 40%, b4 80%, b16 100%")
    del rows[0]["tch_gflops_per_s"]  # a sweep from before the matmul: no share
    (tmp_path / "models-sweep.json").write_text(json.dumps({"results": rows, "matmul_peak_gflops": 150.0}))
    _, falling = report.policy_goals(tmp_path)
    assert falling["figure"] == "6.0 -> 3.0 -> 3.0 ms per vehicle"


def test_the_report_names_the_figures_only_bench_all_makes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "bridge.json").write_text(json.dumps(_bridge()))
    results = tmp_path / "results.json"
    assert report.main(["--out", str(tmp_path), "--json", str(results)]) == 0
    printed = capsys.readouterr().out
    skipped = "deployments, Rust simulator loop, Released-II, MuJoCo, SUMO, collection"
    assert f"not run: {skipped} (`make bench-all` adds them)" in printed
    written = json.loads(results.read_text())
    assert written["topologies"] is None
    (tmp_path / "topologies.json").write_text(json.dumps({"rows": []}))
    (tmp_path / "sumo.json").write_text(json.dumps({}))  # ran, with nothing to show: not "not run"
    rust = {"raw_p50_ms": 0.4, "rust_simulator_p50_ms": 0.46, "paired_ratio_p50": 1.16}
    (tmp_path / "rust-simulator.json").write_text(json.dumps({"shm_on": rust}))  # --shm on alone
    report.main(["--out", str(tmp_path), "--json", str(results)])
    printed = capsys.readouterr().out
    assert "not run: Released-II, MuJoCo, collection (" in printed
    assert (
        "Rust simulator loop (what a native runtime would cost), shared memory on: "
        "0.460 ms against a raw loop from Rust of 0.400 ms, ratio 1.16"
    ) in printed
    assert "shared memory off:" not in printed
    assert json.loads(results.read_text())["rust_simulator"]["shm_on"] == rust


def test_the_plots_are_drawn_from_what_was_measured(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bridge = _bridge()
    assert report.plots(tmp_path) == []  # nothing measured: nothing drawn, no error
    (tmp_path / "bridge.json").write_text(json.dumps(bridge))
    assert report.plots(tmp_path) == []  # a bench_bridge from before the quantiles
    bridge |= {
        "raw_quantiles_ms": [0.2 + q / 500 for q in range(101)],
        "bridge_quantiles_ms": [0.25 + q / 400 for q in range(101)],
        "raw_put_ms": 0.1,
        "bridge_parts_p50_ms": {
            "publish_ms": 0.12,
            "after_last_ms": 0.02,
            "transport_ms": 0.15,
            "delivery_ms": 0.06,
        },
    }
    # With the native runtime's row too (a plot with it drawn is still one file).
    bridge["bridge_native_quantiles_ms"] = [0.22 + q / 450 for q in range(101)]
    bridge["bridge_native_parts_p50_ms"] = dict(bridge["bridge_parts_p50_ms"])  # type: ignore[call-overload]
    (tmp_path / "bridge.json").write_text(json.dumps(bridge))
    (tmp_path / "fleet.json").write_text(
        json.dumps([{"vehicles": v, "steps_per_s": 900 / v} for v in (1, 8)])
    )
    sweep = [
        {"config": "compact", "batch": b, "tch_ms_per_frame": 8 / b, "pytorch_ms": 10.0, "ratio": 0.8}
        for b in (1, 4)
    ]
    (tmp_path / "models-sweep.json").write_text(json.dumps({"results": sweep}))
    drawn = report.plots(tmp_path)
    assert [p.name for p in drawn] == ["bridge.png", "policy.png", "fleet.png"]
    for path in drawn:
        assert path.read_bytes().startswith(b"\x89PNG")
    report.main(["--out", str(tmp_path), "--json", str(tmp_path / "results.json")])
    assert f"plots: {drawn[0]}, {drawn[1]}, {drawn[2]}" in capsys.readouterr().out
