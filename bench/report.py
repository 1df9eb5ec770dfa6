"""Gathers the figures of ``make bench`` into ``bench/results.json`` and
prints one table with every goal of the performance issue, met or not,
next to its figure.

Inputs (each written by one step of ``make bench``; a missing one is
reported as "not measured", never guessed): criterion's estimates for the
codec (``target/criterion/camera_frame_256x256_rgb8``), and the JSON files
of ``bench/out/``: ``codec-python.json`` (the Python codec per message,
against a copy of the pixels), ``bridge.json`` (bridge step vs raw Zenoh),
``fleet.json`` and ``fleet-model.json`` (vehicles in lockstep),
``models-sweep.json`` (inference per batch size, tch vs PyTorch),
``train*.json`` (training steps, tch vs PyTorch), ``wall.tsv`` (each
step's wall time, written by ``bench/timed``); and from ``make bench-all``
only: ``mujoco.json`` and ``sumo.json`` (simulator steps per second),
``collect/`` (expert data collection steps per second), ``topologies.json``
(step latency per deployment: peer to peer, router, three hosts, TCP and
TLS), ``rust-simulator.json`` (the step's simulator side in Rust against a
raw loop from Rust: what a native simulator runtime would cost).

It also draws what reads better as a picture into ``bench/out/plots/``:
``bridge.png`` (the step's round trip, raw and bridge, shared memory off
and on, as distributions, and where the bridge's step goes),
``policy.png`` (per-vehicle inference time by batch size, tch and the
PyTorch twin) and ``fleet.png`` (lockstep steps/s by fleet size, against
20 Hz); a plot whose figures were not measured is left out.

    python bench/report.py            # after make bench or make bench-all
"""

from __future__ import annotations

import argparse
import itertools
import json
import platform
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def _load(path: Path) -> Any | None:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def _criterion(name: str) -> dict[str, float] | None:
    est = _load(ROOT / "target/criterion/camera_frame_256x256_rgb8" / name / "new/estimates.json")
    if est is None:
        return None
    median = est["median"]
    ci = median["confidence_interval"]
    return {
        "median_us": median["point_estimate"] / 1e3,
        "ci95_us": [ci["lower_bound"] / 1e3, ci["upper_bound"] / 1e3],
    }


def _goal(name: str, figure: str, met: bool | None, detail: dict[str, Any]) -> dict[str, Any]:
    return {"goal": name, "figure": figure, "met": met, **detail}


def codec_goal() -> dict[str, Any]:
    memcpy, decode = _criterion("memcpy"), _criterion("decode_borrowed")
    if memcpy is None or decode is None:
        return _goal(
            "codec: decode a 256x256 RGB frame within 2x of memcpy",
            "not measured",
            None,
            {},
        )
    ratio = decode["median_us"] / memcpy["median_us"]
    return _goal(
        "codec: decode a 256x256 RGB frame within 2x of memcpy",
        f"decode {decode['median_us']:.2f} us, memcpy {memcpy['median_us']:.2f} us: {ratio:.2f}x",
        ratio <= 2.0,
        {
            "decode": decode,
            "memcpy": memcpy,
            "encode": _criterion("encode_into_reused_buffer"),
            "ratio": ratio,
        },
    )


def bridge_goals(out: Path) -> list[dict[str, Any]]:
    name = "bridge step round trip <= 1.2x a raw Zenoh ping-pong of the same bytes"
    b = _load(out / "bridge.json")
    goals = []
    if b is None:
        goals.append(_goal(name, "not measured", None, {}))
    else:
        row, prefix = _judged(b, "")
        ratio = _paired(b, "", prefix=prefix)
        goals.append(
            _goal(
                f"{name} (shared memory off)",
                f"{_runtime(row)}p50 {b[f'{row}_p50_ms']:.3f} ms vs raw {b['raw_p50_ms']:.3f} ms: "
                f"{ratio:.2f}x {_each(b, '', prefix)}(p99 {_paired(b, '', 'p99', prefix):.2f}x)",
                ratio <= 1.2,
                {"bridge": b},
            )
        )
    name = "the same with Zenoh shared memory on (goal <= 1.2x; off is the row above)"
    if b is None or "ratio_shm_p50" not in b:
        goals.append(
            _goal(
                name,
                "not measured (bench_bridge ran with --shm off)",
                None,
                {},
            )
        )
    else:
        row, prefix = _judged(b, "_shm")
        ratio = _paired(b, "_shm", prefix=prefix)
        goals.append(
            _goal(
                name,
                f"{_runtime(row)}p50 {b[f'{row}_shm_p50_ms']:.3f} ms vs raw {b['raw_shm_p50_ms']:.3f} ms: "
                f"{ratio:.2f}x {_each(b, '_shm', prefix)}(p99 {_paired(b, '_shm', 'p99', prefix):.2f}x); "
                "the bridge step on / off shared memory: "
                f"{b[f'{row}_shm_p50_ms'] / b[f'{row}_p50_ms']:.2f}x the time",
                ratio <= 1.2,
                {},
            )
        )
    return goals


def _judged(b: dict[str, Any], suffix: str) -> tuple[str, str]:
    """The row a bridge goal is judged on, and its ratio keys' prefix: the
    native simulator runtime's (the adapters' default) where the run has it,
    else the Python runtime's (a bench_bridge from before the native one)."""
    if f"bridge_native{suffix}_p50_ms" in b:
        return "bridge_native", "native_"
    return "bridge", ""


def _runtime(row: str) -> str:
    return "native runtime: " if row == "bridge_native" else ""


def _paired(b: dict[str, Any], suffix: str, q: str = "p50", prefix: str = "") -> float:
    """The ratio to judge: the median of each repeat's bridge / raw (raw and
    bridge take turns within a repeat, so the machine's drift cancels), or the ratio
    of the medians from a bench_bridge that did not pair them."""
    paired = b.get(f"{prefix}paired_ratio{suffix}_{q}")
    return paired if paired is not None else b[f"{prefix}ratio{suffix}_{q}"]


def _each(b: dict[str, Any], suffix: str, prefix: str = "") -> str:
    each = b.get(f"{prefix}paired_ratio{suffix}_p50_each")
    text = f"[repeats {', '.join(f'{r:.2f}' for r in each)}] " if each else ""
    if prefix:  # judged on the native runtime: the Python runtime beside it
        text += f"[Python runtime: {_paired(b, suffix):.2f}x] "
    thread = b.get(f"thread_paired_ratio{suffix}_p50")
    if thread is not None:
        text += f"[Python runtime, on the policy thread, as a network runs: {thread:.2f}x] "
    spin = b.get(f"spin_paired_ratio{suffix}_p50")
    if spin is not None:
        text += f"[Python runtime, policy thread spinning, --spin-us: {spin:.2f}x] "
    return text


def policy_goals(out: Path) -> list[dict[str, Any]]:
    sweep = _load(out / "models-sweep.json") or {}
    rows = sweep.get("results", [])
    peak = sweep.get("matmul_peak_gflops")
    name_ratio = "policy (compact): tch <= 1.0x the PyTorch twin at batch 1, 4, 16, 32"
    name_fall = "policy (compact): per-vehicle time falls with the batch size"
    if not rows:
        return [
            _goal(name_ratio, "not measured", None, {}),
            _goal(name_fall, "not measured", None, {}),
        ]
    ratios = {r["batch"]: r["ratio"] for r in rows}
    unfolded = {r["batch"]: r.get("unfolded_ratio") for r in rows}
    per = {r["batch"]: r["tch_ms_per_frame"] for r in rows}
    batches = sorted(per)
    falling = all(per[a] > per[b] for a, b in itertools.pairwise(batches))
    rounds = {r["batch"]: _rounds(r) for r in rows}
    figure = (
        ", ".join(f"b{b} {ratios[b]:.2f}x{rounds[b]}" for b in batches) + " (batch norms folded, as served)"
    )
    if all(v is not None for v in unfolded.values()):
        figure += "; unfolded " + ", ".join(f"{unfolded[b]:.2f}x" for b in batches)
    return [
        _goal(
            name_ratio,
            figure,
            all(v <= 1.0 for v in ratios.values()),
            {"rows": rows},
        ),
        _goal(
            name_fall,
            " -> ".join(f"{per[b]:.1f}" for b in batches) + " ms per vehicle" + _roof(rows, peak),
            falling,
            {"matmul_peak_gflops": peak} if peak else {},
        ),
    ]


def _rounds(row: dict[str, Any]) -> str:
    """Each round's ratio, where bench_models ran more than one (``--rounds``)."""
    each = row.get("ratio_each") or []
    return f" [rounds {', '.join(f'{r:.2f}' for r in each)}]" if len(each) > 1 else ""


def _roof(rows: list[dict[str, Any]], peak: float | None) -> str:
    """The arithmetic rate per batch against the fp32 matmul on the same
    threads, when the sweep measured both."""
    if not peak or not all("tch_gflops_per_s" in r for r in rows):
        return ""
    shares = ", ".join(f"b{r['batch']} {r['tch_gflops_per_s'] / peak:.0%}" for r in rows)
    return f"; of a {peak:.0f} GFLOP/s fp32 matmul: {shares}"


def fleet_goal(out: Path) -> list[dict[str, Any]]:
    name = "whole system: 8 or more vehicles at 20 Hz in lockstep with the compact model"
    rows = _load(out / "fleet-model.json")
    goals = []
    if not rows:
        goals.append(_goal(name, "not measured", None, {}))
    else:
        served = [r["vehicles"] for r in rows if r["steps_per_s"] >= 20.0 - 0.25]
        best = max(served, default=0)
        table = ", ".join(f"{r['vehicles']} at {r['steps_per_s']:.0f} steps/s" for r in rows)
        goals.append(_goal(name, f"{best} vehicles at 20 Hz ({table})", best >= 8, {"rows": rows}))
    goals.append(
        _goal(
            "the same on a GPU machine",
            "not measured (no GPU lent to this project's runs)",
            None,
            {},
        )
    )
    return goals


def train_goal(out: Path) -> dict[str, Any]:
    rows = [r for f in sorted(out.glob("train*.json")) for r in (_load(f) or {}).get("results", [])]
    name = "training samples/s, tch vs the PyTorch twin (compact, paper)"
    if not rows:
        return _goal(name, "not measured", None, {})
    figure = "; ".join(
        f"{r['config']} b{r['batch']}: {r['tch_samples_per_s']:.1f} vs {r['pytorch_samples_per_s']:.1f} "
        f"samples/s ({r['ratio']:.2f}x time{_rounds(r)})"
        for r in rows
    )
    return _goal(name, figure, all(r["ratio"] <= 1.0 for r in rows), {"rows": rows})


def simulators(out: Path) -> dict[str, Any]:
    found = {name: _load(out / f"{name}.json") for name in ("mujoco", "sumo", "fleet")}
    found["collection"] = _load(out / "collect/collect_summary_part0of1.json")
    return found


def python_codec(out: Path) -> dict[str, Any] | None:
    """The Python codec's cost per message (``detrive_sim.bench_codec``): figures, no goal."""
    return _load(out / "codec-python.json")


def topologies(out: Path) -> dict[str, Any] | None:
    """Step latency per deployment (``bench-topologies``): figures, no goal."""
    return _load(out / "topologies.json")


def rust_simulator(out: Path) -> dict[str, Any] | None:
    """The step's simulator side in Rust (``rust_simulator_loop``): figures, no goal."""
    return _load(out / "rust-simulator.json")


_OFF_ON = (("", "shared memory off", "-"), ("_shm", "shared memory on", "--"))
# The loops bridge.png draws: row, colour, label.
_LOOPS = (
    ("raw", "tab:blue", "raw"),
    ("bridge_native", "tab:purple", "bridge, native runtime"),
    ("bridge", "tab:orange", "bridge, Python runtime"),
)


def plot_bridge(b: dict[str, Any], path: Path) -> bool:
    """The round trip's distributions and the bridge step's parts; False
    when the run wrote no quantiles (a bench_bridge from before them)."""
    import matplotlib.pyplot as plt

    modes = [m for m in _OFF_ON if f"raw{m[0]}_quantiles_ms" in b and f"bridge{m[0]}_quantiles_ms" in b]
    if not modes:
        return False
    fig, (cdf, bars) = plt.subplots(1, 2, figsize=(12, 5))
    fraction = [q / 100 for q in range(101)]
    loops = [loop for loop in _LOOPS if f"{loop[0]}_quantiles_ms" in b]
    for suffix, label, style in modes:
        for loop, colour, name in loops:
            if f"{loop}{suffix}_quantiles_ms" in b:
                cdf.plot(
                    b[f"{loop}{suffix}_quantiles_ms"], fraction, style, color=colour, label=f"{name}, {label}"
                )
        cdf.axvline(1.2 * b[f"raw{suffix}_p50_ms"], color="grey", linestyle=style, linewidth=0.8)
    top = max(
        b[f"{loop}{m[0]}_quantiles_ms"][99]
        for m in modes
        for loop, _, _ in loops
        if f"{loop}{m[0]}_quantiles_ms" in b
    )
    cdf.set_xlim(0, top * 1.05)
    cdf.set_xlabel("step round trip, ms (grey: the goal, 1.2x the raw median)")
    cdf.set_ylabel("fraction of steps")
    cdf.set_title("round trip, every repeat's steps (p0 to p99)")
    cdf.legend(loc="lower right")
    rows, labels = [], []
    for suffix, label, _ in modes:
        for loop, _, name in loops[1:]:
            parts = b.get(f"{loop}{suffix}_parts_p50_ms") or {}
            if "transport_ms" in parts:  # bench_bridge's breakdown (a run from before it has none)
                rows.append(
                    [parts["publish_ms"], parts["after_last_ms"], parts["transport_ms"], parts["delivery_ms"]]
                )
                labels.append(f"{name}, {label}")
        put = b.get(f"raw{suffix}_put_ms")
        if put is not None:
            rows.append([put, 0.0, b[f"raw{suffix}_p50_ms"] - put, 0.0])
            labels.append(f"raw, {label}")
    names = [
        "simulator: make, encode, put",
        "agent: last part to action",
        "transport",
        "action to collect's return",
    ]
    colours = ["tab:orange", "tab:green", "tab:grey", "tab:red"]
    for i, (name, colour) in enumerate(zip(names, colours, strict=True)):
        left = [sum(r[:i]) for r in rows]
        bars.barh(labels, [r[i] for r in rows], left=left, color=colour, label=name)
    bars.set_xlabel("ms, medians (raw: its put, then the rest)")
    bars.set_title("where the step goes")
    bars.invert_yaxis()
    bars.legend(loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def plot_policy(rows: list[dict[str, Any]], path: Path) -> None:
    import matplotlib.pyplot as plt

    rows = sorted(rows, key=lambda r: r["batch"])
    batches = [r["batch"] for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(batches, [r["tch_ms_per_frame"] for r in rows], "o-", label="tch (Rust), as served")
    ax.plot(batches, [r["pytorch_ms"] / r["batch"] for r in rows], "s--", label="PyTorch twin")
    ax.set_xscale("log", base=2)
    ax.set_xticks(batches, [str(b) for b in batches])
    ax.set_ylim(bottom=0)
    ax.set_xlabel("batch size (vehicles in one forward pass)")
    ax.set_ylabel("ms per vehicle")
    ax.set_title(f"{rows[0]['config']} model inference, median")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_fleet(echo: list[dict[str, Any]] | None, model: list[dict[str, Any]] | None, path: Path) -> None:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for rows, label, style in ((echo, "echo-step policy", "o-"), (model, "compact model", "s-")):
        if rows:
            ax.plot([r["vehicles"] for r in rows], [r["steps_per_s"] for r in rows], style, label=label)
    ax.axhline(20.0, color="grey", linestyle="--", linewidth=0.8, label="20 Hz")
    ax.set_yscale("log")
    ax.set_xlabel("vehicles in lockstep")
    ax.set_ylabel("steps/s (each step: every vehicle)")
    ax.set_title("whole system: detrive bench")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plots(out: Path) -> list[Path]:
    """Draws each plot whose figures are in ``out`` into ``out/plots``."""
    import matplotlib

    matplotlib.use("Agg")
    directory = out / "plots"
    directory.mkdir(parents=True, exist_ok=True)
    drawn = []
    bridge = _load(out / "bridge.json")
    if bridge is not None and plot_bridge(bridge, directory / "bridge.png"):
        drawn.append(directory / "bridge.png")
    sweep = (_load(out / "models-sweep.json") or {}).get("results")
    if sweep:
        plot_policy(sweep, directory / "policy.png")
        drawn.append(directory / "policy.png")
    echo, model = _load(out / "fleet.json"), _load(out / "fleet-model.json")
    if echo or model:
        plot_fleet(echo, model, directory / "fleet.png")
        drawn.append(directory / "fleet.png")
    return drawn


def wall_times(out: Path) -> dict[str, float]:
    """Each step's wall time in seconds (``bench/timed``), in run order."""
    try:
        lines = (out / "wall.tsv").read_text().splitlines()
    except OSError:
        return {}
    steps: dict[str, float] = {}
    for line in lines:
        name, _, seconds = line.partition("\t")
        try:
            steps[name] = steps.get(name, 0.0) + float(seconds)
        except ValueError:
            continue
    return steps


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "bench/out", help="the bench outputs")
    ap.add_argument("--json", type=Path, default=ROOT / "bench/results.json")
    args = ap.parse_args(argv)
    goals = [
        codec_goal(),
        *bridge_goals(args.out),
        *policy_goals(args.out),
        *fleet_goal(args.out),
    ]
    goals.append(train_goal(args.out))
    results = {
        "machine": {
            "platform": platform.platform(),
            "processor": platform.processor(),
            "cpus": _cpus(),
        },
        "goals": goals,
        "simulators": simulators(args.out),
        "python_codec": python_codec(args.out),
        "topologies": topologies(args.out),
        "rust_simulator": rust_simulator(args.out),
        "wall_s": wall_times(args.out),
    }
    args.json.write_text(json.dumps(results, indent=2))
    collection = results["simulators"]["collection"]
    if collection and collection.get("steps_per_s"):
        print(f"expert data collection (MuJoCo, rendered, labelled): {collection['steps_per_s']:.1f} steps/s")
    for row in (results["python_codec"] or {}).get("rows", []):
        print(f"Python codec, {row['case']}: {row['median_us']:.1f} us")
    for row in (results["topologies"] or {}).get("rows", []):
        p50, p99 = row["p50_ms"], row["p99_ms"]
        print(f"{row['layout']}: step p50 {p50['median']:.2f} ms, p99 {p99['median']:.2f} ms")
    for mode, label in (("shm_off", "shared memory off"), ("shm_on", "shared memory on")):
        row = (results["rust_simulator"] or {}).get(mode)
        if row:
            print(
                f"Rust simulator loop (what a native runtime would cost), {label}: "
                f"{row['rust_simulator_p50_ms']:.3f} ms against a raw loop from Rust of "
                f"{row['raw_p50_ms']:.3f} ms, ratio {row['paired_ratio_p50']:.2f}"
            )
    extras = {
        "deployments": results["topologies"],
        "Rust simulator loop": results["rust_simulator"],
        "Released-II": _load(args.out / "models-released.json"),
        "MuJoCo": results["simulators"]["mujoco"],
        "SUMO": results["simulators"]["sumo"],
        "collection": collection,
    }
    skipped = [name for name, found in extras.items() if found is None]
    if skipped:
        print(f"not run: {', '.join(skipped)} (`make bench-all` adds them)")
    width = max(len(g["goal"]) for g in goals)
    print(f"{'goal':<{width}}  {'met':<5} figure")
    for g in goals:
        met = {True: "yes", False: "NO", None: "-"}[g["met"]]
        print(f"{g['goal']:<{width}}  {met:<5} {g['figure']}")
    drawn = plots(args.out)
    if drawn:
        print(f"plots: {', '.join(str(p) for p in drawn)}")
    wall = results["wall_s"]
    if wall:
        steps = ", ".join(f"{name} {s:.0f}" for name, s in wall.items())
        print(f"wall time of the steps: {sum(wall.values()):.0f} s in all ({steps}; make setup not included)")
    print(f"wrote {args.json}")
    return 0


def _cpus() -> int:
    import os

    return len(os.sched_getaffinity(0))


if __name__ == "__main__":
    raise SystemExit(main())
