"""Inference latency of the Rust model (tch) against its PyTorch twin, in
one run, on the same machine, with the same thread count.

Each side runs in a process of its own (``detrive model bench`` and
``twin.py bench``) so that peak memory is per side. Prints a table and
writes JSON; the ratio is tch / PyTorch per batch size (<= 1.0 means tch is
at least as fast). A figure, never a gate. The tch side is timed as a
policy serves the model, its batch norms folded into the convolutions; in
inference runs it is also timed unfolded (``tch_unfolded_ms``), the same
network as the twin's, layer for layer, and the GFLOP/s it reaches are set
against a large fp32 matrix product on the same threads (``--matmul``,
``matmul_peak_gflops``): where per-vehicle time stops falling with the
batch, that share says whether the arithmetic is the limit.

    python agent/tools/bench_models.py --configs compact,released-ii --batch 1,8

With ``--train`` it times training steps instead (forward in training
mode, the imitation loss, backward, one Adam update) and reports samples/s.

With ``--rounds R`` each side runs R times, the two sides taking turns and
the first of them alternating from round to round. The machine runs faster
or slower in spells of seconds, so a side timed alone could land in a fast
spell and the other in a slow one. A round's ratio is of two processes run
back to back, and the figure is the median of the rounds' ratios
(``ratio_each`` lists them); each side's time is the median of its rounds'
medians, its range the extremes of all its iterations.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]


def bench(command: list[str]) -> dict:
    out = subprocess.run(command, check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def take_turns(commands: dict[str, list[str]], rounds: int) -> dict[str, list[dict[str, Any]]]:
    """Each command's output, ``rounds`` times, the commands taking turns;
    the order turns round by one each round (so that no side always goes
    first)."""
    names = list(commands)
    runs: dict[str, list[dict[str, Any]]] = {name: [] for name in names}
    for r in range(rounds):
        k = r % len(names)
        for name in names[k:] + names[:k]:
            runs[name].append(bench(commands[name]))
    return runs


def pooled(runs: list[dict[str, Any]]) -> dict[str, Any]:
    """One side's rounds as one: per batch, the median of the rounds'
    medians and the extremes of their ranges; the largest peak memory."""
    rows = []
    for per_round in zip(*(run["rows"] for run in runs), strict=True):
        rows.append(
            {
                "batch": per_round[0]["batch"],
                "median_ms": statistics.median(row["median_ms"] for row in per_round),
                "round_medians_ms": [row["median_ms"] for row in per_round],
                "min_ms": min(row["min_ms"] for row in per_round),
                "max_ms": max(row["max_ms"] for row in per_round),
            }
        )
    return runs[0] | {"rows": rows, "peak_rss_mib": max(run["peak_rss_mib"] for run in runs)}


MATMUL_N = 1536


def matmul_peak_gflops(threads: int, reps: int = 10) -> float:
    """GFLOP/s of a square fp32 matrix product of side ``MATMUL_N`` in
    libtorch on ``threads`` threads (the best of ``reps``), in a process of
    its own: the rate the networks' convolutions are set against. Each
    product is 2 n^3 FLOP. Not a strict ceiling: a convolution that oneDNN
    computes with fewer multiplications than its nominal count, or a noisy
    minute during the product, puts a network above 100 %."""
    code = f"""
import time, torch
torch.set_num_threads({threads})
a, b = torch.randn({MATMUL_N}, {MATMUL_N}), torch.randn({MATMUL_N}, {MATMUL_N})
for _ in range(2):
    a @ b
times = []
for _ in range({reps}):
    t = time.perf_counter()
    a @ b
    times.append(time.perf_counter() - t)
print(2 * {MATMUL_N} ** 3 / min(times) / 1e9)
"""
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return float(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--configs", default="compact,released-ii")
    parser.add_argument("--batch", default="1,8")
    parser.add_argument("--iters", type=int, default=20)
    parser.add_argument("--warmup", type=int, default=3, help="untimed iterations first, each side")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--detrive", type=Path, default=ROOT / "target/release/detrive")
    parser.add_argument("--json", type=Path, help="write the results here")
    parser.add_argument("--train", action="store_true", help="time training steps, not inference")
    parser.add_argument(
        "--rounds",
        type=int,
        default=1,
        help="run each side this many times, taking turns (default: %(default)s; see above)",
    )
    parser.add_argument(
        "--matmul",
        action="store_true",
        help="also time a large fp32 matmul and report each network's share of its rate",
    )
    args = parser.parse_args(argv)
    if args.rounds < 1:
        parser.error("--rounds must be at least 1")
    common = ["--batch", args.batch, "--iters", str(args.iters), "--warmup", str(args.warmup)]
    common += ["--threads", str(args.threads)]
    if args.train:
        common.append("--train")
    results = []
    for config in args.configs.split(","):
        commands = {
            "rust": [str(args.detrive), "model", "bench", "--config", config, *common],
            "torch": [
                sys.executable,
                str(ROOT / "agent/tools/twin.py"),
                "bench",
                "--config",
                config,
                *common,
            ],
        }
        if not args.train:
            commands["unfolded"] = [
                str(args.detrive),
                "model",
                "bench",
                "--config",
                config,
                "--unfolded",
                *common,
            ]
        runs = take_turns(commands, args.rounds)
        rust, torch = pooled(runs["rust"]), pooled(runs["torch"])
        unfolded = pooled(runs["unfolded"]) if "unfolded" in runs else None
        plain = unfolded["rows"] if unfolded else [None] * len(rust["rows"])
        for r, u, t in zip(rust["rows"], plain, torch["rows"], strict=True):
            # Each round's tch / PyTorch, of two processes run back to back.
            each = [a / b for a, b in zip(r["round_medians_ms"], t["round_medians_ms"], strict=True)]
            each_unfolded = u and [
                a / b for a, b in zip(u["round_medians_ms"], t["round_medians_ms"], strict=True)
            ]
            results.append(
                {
                    "config": config,
                    "parameters": rust["parameters"],
                    "gflops_per_frame": torch["gflops_per_frame"],
                    "batch": r["batch"],
                    "tch_ms": r["median_ms"],
                    "tch_range_ms": [r["min_ms"], r["max_ms"]],
                    "pytorch_ms": t["median_ms"],
                    "pytorch_range_ms": [t["min_ms"], t["max_ms"]],
                    "tch_ms_per_frame": r["median_ms"] / r["batch"],
                    "tch_samples_per_s": 1e3 * r["batch"] / r["median_ms"],
                    "tch_gflops_per_s": torch["gflops_per_frame"] * r["batch"] / (r["median_ms"] / 1e3),
                    "pytorch_samples_per_s": 1e3 * t["batch"] / t["median_ms"],
                    "ratio": statistics.median(each),
                    "ratio_each": each,
                    "tch_unfolded_ms": u and u["median_ms"],
                    "unfolded_ratio": each_unfolded and statistics.median(each_unfolded),
                    "tch_peak_rss_mib": rust["peak_rss_mib"],
                    "pytorch_peak_rss_mib": torch["peak_rss_mib"],
                }
            )
    peak = matmul_peak_gflops(args.threads) if args.matmul and not args.train else None
    columns = ("config", 12), ("params", 11), ("GFLOP", 6), ("batch", 5), ("tch ms", 8)
    columns += ("unfolded", 9), ("torch ms", 9), ("ms/frame", 9), ("ratio", 6)
    columns += (("samples/s tch/torch", 20),)
    columns += (("RSS MiB tch/torch", 18),)
    print(("training steps" if args.train else "inference") + f", {args.threads} threads")
    print(" ".join(f"{name:>{width}}" for name, width in columns))
    for row in results:
        print(
            f"{row['config']:>12} {row['parameters']:>11,} {row['gflops_per_frame']:>6.2f}"
            f" {row['batch']:>5} {row['tch_ms']:>8.1f}"
            f" {'-' if row['tch_unfolded_ms'] is None else format(row['tch_unfolded_ms'], '.1f'):>9}"
            f" {row['pytorch_ms']:>9.1f}"
            f" {row['tch_ms_per_frame']:>9.2f} {row['ratio']:>6.2f}"
            f" {row['tch_samples_per_s']:>9.1f}/{row['pytorch_samples_per_s']:<10.1f}"
            f" {row['tch_peak_rss_mib']:>9.0f}/{row['pytorch_peak_rss_mib']:<8.0f}"
        )
    if peak is not None:
        print(f"fp32 matmul {MATMUL_N}x{MATMUL_N}, {args.threads} threads: {peak:.0f} GFLOP/s; tch reaches")
        for row in results:
            rate = row["tch_gflops_per_s"]
            print(f"  {row['config']} batch {row['batch']}: {rate:.0f} GFLOP/s ({rate / peak:.0%})")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        mode = "train" if args.train else "inference"
        figures = {"threads": args.threads, "mode": mode, "rounds": args.rounds, "results": results}
        if peak is not None:
            figures["matmul_peak_gflops"] = peak
        args.json.write_text(json.dumps(figures, indent=2))


if __name__ == "__main__":
    main()
