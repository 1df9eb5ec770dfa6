"""Plots of driven routes: the ego's trajectory over the map, coloured by
speed, with the planned route and every infraction marked, one PNG per
route (``run --plots DIR``, which ``detrive eval`` turns on), beside it the
route's timeline (speed, controls, the next stop line and its light over
time, ``<route>-timeline.png``) and the same step by step as CSV
(``<route>.csv``); and the RL
expert's training curves (``python -m detrive_sim.plots rewards LOG PNG``,
which ``detrive expert train`` runs after every update) and its training
log as a table in blocks of updates (``python -m detrive_sim.plots summary
LOG --every 10``); and what a driver did before red lights and how long
it stood at stop lines, by the light's state, from the routes' CSV traces
(``python -m detrive_sim.plots red-lights OUT/plots/*.csv``, ``... waits
OUT/plots/*.csv``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import protocol as p
from . import scoring

__all__ = ["RoadMap", "Trace", "reward_curves_png", "timeline_png", "trajectory_png"]


@dataclass
class RoadMap:
    """A top view of a world's static map."""

    rgb: np.ndarray
    """[h, w, 3] uint8, row 0 at the largest y."""
    origin: tuple[float, float]
    """World (x, y) of the top-left corner of pixel (0, 0): (min x, max y)."""
    px_per_m: float

    def extent(self) -> tuple[float, float, float, float]:
        """(left, right, bottom, top) in metres, for ``imshow``."""
        h, w = self.rgb.shape[:2]
        x0, y1 = self.origin
        return (x0, x0 + w / self.px_per_m, y1 - h / self.px_per_m, y1)


TRACE_COLUMNS = (
    "time_s",
    "x_m",
    "y_m",
    "speed_mps",
    "steer",
    "throttle",
    "brake",
    "stop_line_m",
    "light",
    "expert_steer",
    "expert_throttle",
    "expert_brake",
    "events",
)
"""The columns of :meth:`Trace.write_csv`, in order."""


@dataclass
class Trace:
    """What one ego did during an episode, step by step."""

    xy: list[tuple[float, float]] = field(default_factory=list)
    speed_mps: list[float] = field(default_factory=list)
    time_s: list[float] = field(default_factory=list)
    controls: list[tuple[float, float, float]] = field(default_factory=list)
    """(steer, throttle, brake) applied in the step."""
    teacher: list[tuple[float, float, float]] = field(default_factory=list)
    """(steer, throttle, brake) the rule-based expert would have applied in
    the step's state (NaN where the expert drove or it was not asked)."""
    stop_m: list[float] = field(default_factory=list)
    """Distance along the route to the next stop line, m (NaN: none ahead)."""
    light: list[str] = field(default_factory=list)
    """That stop line's light state (``red``, ``yellow``, ``green``, ``off``; ``""``: none ahead)."""
    events: list[tuple[float, float, float, str]] = field(default_factory=list)
    """(time, x, y, kind name) of each infraction."""

    def add(
        self,
        xy: np.ndarray,
        speed_mps: float,
        kinds: list[p.EventKind],
        *,
        time_s: float,
        controls: p.Controls,
        stop: tuple[float, p.TrafficLightState] | None,
        teacher: p.Controls | None = None,
    ) -> None:
        """One step: where the ego is after it, its speed, the step's events,
        the simulation time, the controls applied, the next stop line
        (distance, light state) after it and what the rule-based expert
        would have done instead (``teacher``)."""
        self.xy.append((float(xy[0]), float(xy[1])))
        self.speed_mps.append(float(speed_mps))
        self.time_s.append(float(time_s))
        self.controls.append((float(controls.steer), float(controls.throttle), float(controls.brake)))
        t = (math.nan,) * 3 if teacher is None else (teacher.steer, teacher.throttle, teacher.brake)
        self.teacher.append((float(t[0]), float(t[1]), float(t[2])))
        self.stop_m.append(math.nan if stop is None else float(stop[0]))
        self.light.append("" if stop is None else stop[1].name.lower())
        for kind in kinds:
            if not isinstance(kind, p.RouteProgress | p.OutsideRouteLanes):
                self.events.append((float(time_s), float(xy[0]), float(xy[1]), _label(kind)))

    def write_csv(self, path: Path) -> None:
        """The trace as CSV, one row a step (atomically): ``time_s, x_m, y_m,
        speed_mps, steer, throttle, brake, stop_line_m, light, expert_steer,
        expert_throttle, expert_brake, events`` (the ``expert_`` columns
        empty where the expert drove)."""
        rows = [",".join(TRACE_COLUMNS)]
        by_time: dict[float, list[str]] = {}
        for t, _, _, label in self.events:
            by_time.setdefault(t, []).append(label)
        for k, t in enumerate(self.time_s):
            x, y = self.xy[k]
            steer, throttle, brake = self.controls[k]
            stop = "" if math.isnan(self.stop_m[k]) else f"{self.stop_m[k]:.2f}"
            cells = [f"{t:.2f}", f"{x:.3f}", f"{y:.3f}", f"{self.speed_mps[k]:.3f}"]
            cells += [f"{steer:.4f}", f"{throttle:.4f}", f"{brake:.4f}", stop, self.light[k]]
            cells += ["" if math.isnan(v) else f"{v:.4f}" for v in self.teacher[k]]
            cells.append("; ".join(by_time.pop(t, [])))
            rows.append(",".join(cells))
        _write_atomically(path, ("\n".join(rows) + "\n").encode())


def _write_atomically(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(path.name + ".partial")
    partial.write_bytes(data)
    partial.replace(path)


def _save_figure(fig, path: Path, **savefig: object) -> None:
    """Saves a figure as PNG atomically (the partial file keeps the
    extension matplotlib reads the format from)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_suffix(".partial.png")
    fig.savefig(partial, **savefig)
    partial.replace(path)


def _route_title(score: scoring.RouteScore) -> str:
    return (
        f"{score.name}: DS {score.driving_score:.1f}, RC {100 * score.completion:.1f} %, "
        f"IP {score.penalty:.2f} ({score.end})"
    )


def _label(kind: p.EventKind) -> str:
    if isinstance(kind, p.Collision):
        return f"collision ({kind.target.name.lower()})"
    return "".join(" " + c.lower() if c.isupper() else c for c in type(kind).__name__).strip()


def trajectory_png(
    path: Path,
    road: RoadMap,
    route: np.ndarray,
    trace: Trace,
    score: scoring.RouteScore,
    margin_m: float = 25.0,
) -> None:
    """Writes the plot of one route (atomically)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    driven = np.array(trace.xy, dtype=float).reshape(-1, 2)
    both = np.concatenate([route[:, :2], driven]) if len(driven) else route[:, :2]
    lo, hi = both.min(axis=0) - margin_m, both.max(axis=0) + margin_m
    span = hi - lo
    fig, ax = plt.subplots(figsize=(7.0, 7.0 * float(span[1] / max(span[0], 1.0)) ** 0.5 + 0.8), dpi=110)
    try:
        ax.imshow(road.rgb, extent=road.extent(), interpolation="bilinear", zorder=0)
        ax.plot(route[:, 0], route[:, 1], "--", color="#1f5fff", lw=1.6, label="planned route", zorder=2)
        if len(driven) > 1:
            points = ax.scatter(
                driven[:, 0], driven[:, 1], c=trace.speed_mps, cmap="viridis", s=4, zorder=3, vmin=0.0
            )
            fig.colorbar(points, ax=ax, shrink=0.7, label="speed (m/s)")
            ax.plot(*driven[0], "o", color="white", mec="black", ms=8, label="start", zorder=4)
            ax.plot(*driven[-1], "s", color="white", mec="black", ms=8, label="end", zorder=4)
        seen: set[str] = set()
        for _, x, y, label in trace.events:
            ax.plot(
                x,
                y,
                "X",
                color="#e8143c",
                mec="black",
                ms=11,
                zorder=5,
                label=None if label in seen else label,
            )
            if label not in seen:
                # Alternate above and below, so that neighbouring labels do not overlap.
                offset = (6, -14) if len(seen) % 2 else (6, 6)
                ax.annotate(
                    label, (x, y), xytext=offset, textcoords="offset points", fontsize=8, color="#e8143c"
                )
            seen.add(label)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(_route_title(score), fontsize=10)
        ax.legend(loc="upper right", fontsize=8, framealpha=0.85)
        fig.tight_layout()
        _save_figure(fig, path, bbox_inches="tight")
    finally:
        plt.close(fig)


LIGHT_COLOURS = {"red": "#e8143c", "yellow": "#f0b400", "green": "#1aa34a"}
STOP_LINE_VIEW_M = 60.0
"""The timeline shows a stop line from this far ahead."""


def timeline_png(path: Path, trace: Trace, score: scoring.RouteScore) -> None:
    """Writes one route's timeline (atomically): the speed; the steer,
    throttle and brake applied (and, where another driver drove, the
    rule-based expert's throttle minus brake in the same states); and the distance to the next stop line
    coloured by its light's state; every infraction a vertical line across
    the three panels. Where the trajectory plot shows where, this shows
    when, and what the driver did about it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.array(trace.time_s, dtype=float)
    fig, axes = plt.subplots(3, 1, figsize=(9.0, 7.5), sharex=True, dpi=100)
    try:
        speed, controls, stops = axes
        speed.plot(t, trace.speed_mps, color="tab:blue", lw=1.4)
        speed.set_ylabel("speed (m/s)")
        speed.set_ylim(bottom=0.0)
        c = np.array(trace.controls, dtype=float).reshape(-1, 3)
        controls.plot(t, c[:, 1], color="tab:green", lw=1.2, label="throttle")
        controls.plot(t, c[:, 2], color="tab:red", lw=1.2, label="brake")
        controls.plot(t, c[:, 0], color="tab:purple", lw=0.9, alpha=0.7, label="steer")
        e = np.array(trace.teacher, dtype=float).reshape(-1, 3)
        if (~np.isnan(e[:, 1])).any():
            label = "rule-based expert: throttle - brake"
            controls.plot(t, e[:, 1] - e[:, 2], ":", color="black", lw=1.0, label=label)
        controls.set_ylim(-1.05, 1.05)
        controls.set_ylabel("controls")
        controls.legend(loc="lower right", fontsize=8, ncol=4, framealpha=0.85)
        d = np.array(trace.stop_m, dtype=float)
        shown = ~np.isnan(d) & (d <= STOP_LINE_VIEW_M)
        for state, colour in LIGHT_COLOURS.items():
            mask = shown & np.array([s == state for s in trace.light], dtype=bool)
            if mask.any():
                stops.scatter(t[mask], d[mask], s=4, color=colour, label=state)
        if shown.any():
            stops.legend(loc="upper right", fontsize=8, ncol=3, framealpha=0.85, markerscale=3)
        else:
            stops.text(
                0.5,
                0.5,
                f"no stop line within {STOP_LINE_VIEW_M:.0f} m",
                transform=stops.transAxes,
                ha="center",
                va="center",
                color="0.4",
            )
        stops.set_ylim(0.0, STOP_LINE_VIEW_M)
        stops.set_ylabel("next stop line (m)")
        stops.set_xlabel("simulated time (s)")
        seen: set[str] = set()
        for when, _, _, label in trace.events:
            for ax in axes:
                ax.axvline(when, color="#e8143c", lw=0.9, ls="--", alpha=0.8)
            if label not in seen:
                speed.annotate(
                    label,
                    (when, 1.0),
                    xycoords=("data", "axes fraction"),
                    xytext=(3, -12),
                    textcoords="offset points",
                    fontsize=8,
                    color="#e8143c",
                )
            seen.add(label)
        for ax in axes:
            ax.grid(alpha=0.3)
        speed.set_title(_route_title(score), fontsize=10)
        fig.tight_layout()
        _save_figure(fig, path)
    finally:
        plt.close(fig)


def reward_curves_png(log: list[dict], path: Path) -> None:
    """The RL expert's training log (``expert_log.json``: one entry per PPO
    update) as three panels over environment steps: mean reward per step
    and the returns of the trajectories that ended; terminations by kind;
    the KL estimate and the entropy; and, for a run that imitates the
    rule-based expert (``expert train --imitate``), a fourth: the imitation
    term, the L1 distance of the policy's mode to the expert's actions, on
    the rollout's states, (``--imitate-memory``) on those drawn from the
    memory of past rollouts and (``--mode-episodes``) on the states of the
    episodes driven with the mode. A rollout of mode episodes only has no
    reward per step, KL or entropy (PPO learnt nothing from it): its
    update is left out of those curves."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = [u["total_steps"] for u in log]
    imitating = any(u.get("labelled", 0) > 0 or u.get("mode_steps", 0) > 0 for u in log)
    # The updates PPO learnt from (older logs have no "samples": all).
    ppo = [(s, u) for u, s in zip(log, steps, strict=True) if u.get("samples", 1) > 0]
    ppo_steps = [s for s, _ in ppo]
    panels = 4 if imitating else 3
    fig, axes = plt.subplots(panels, 1, figsize=(8, 3 * panels), sharex=True)
    ax = axes[0]
    ax.plot(ppo_steps, [u["mean_reward"] for _, u in ppo], "o-", color="tab:blue", label="reward per step")
    ax.set_ylabel("reward per step")
    ax.grid(alpha=0.3)
    twin = ax.twinx()
    xs = [s for u, s in zip(log, steps, strict=True) for _ in u["trajectory_returns"]]
    ys = [r for u in log for r in u["trajectory_returns"]]
    twin.scatter(xs, ys, s=8, color="tab:orange", alpha=0.5, label="trajectory returns")
    means = [
        (s, float(np.mean(u["trajectory_returns"])))
        for u, s in zip(log, steps, strict=True)
        if u["trajectory_returns"]
    ]
    if means:
        twin.plot(*zip(*means, strict=True), color="tab:orange", label="mean return")
    twin.set_ylabel("return of an ended trajectory")
    ax.legend(loc="upper left")
    twin.legend(loc="lower right")
    ax.set_title("RL expert training")
    # "other" counts leaving the route and timeouts; "deviations" (absent
    # from older logs) the first of them.
    off_route = [u.get("deviations", 0) for u in log]
    kinds = {
        "collision": [u["terminations"][0] for u in log],
        "red light": [u["terminations"][1] for u in log],
        "blocked": [u["terminations"][2] for u in log],
        "off the route": off_route,
        "other": [u["terminations"][3] - d for u, d in zip(log, off_route, strict=True)],
        "completed": [u["terminations"][4] for u in log],
    }
    bottom = np.zeros(len(log))
    width = (steps[-1] - steps[0]) / max(len(log) - 1, 1) * 0.8 if len(log) > 1 else 1.0
    for name, values in kinds.items():
        counts = np.array(values, dtype=float)
        axes[1].bar(steps, counts, width=width, bottom=bottom, label=name)
        bottom += counts
    axes[1].set_ylabel("terminations per update")
    axes[1].legend(fontsize=8, ncol=6)
    axes[2].plot(ppo_steps, [u["approx_kl"] for _, u in ppo], "o-", label="KL estimate")
    axes[2].set_ylabel("KL")
    twin = axes[2].twinx()
    twin.plot(ppo_steps, [u["entropy"] for _, u in ppo], "s-", color="tab:green", label="entropy")
    twin.set_ylabel("entropy")
    axes[2].legend(loc="upper left")
    twin.legend(loc="upper right")
    if imitating:
        # An update learnt the imitation term if PPO had rows or it learnt
        # the mode episodes' states (an older build learnt nothing from a
        # rollout of mode episodes only).
        learnt = [
            (s, u)
            for u, s in zip(log, steps, strict=True)
            if u.get("samples", 1) > 0 or u.get("mode_imitation_loss")
        ]
        labelled = [(s, u["imitation_loss"]) for s, u in learnt if u.get("labelled")]
        if labelled:
            axes[3].plot(*zip(*labelled, strict=True), "o-", color="tab:red", label="this rollout's states")
        past = [(s, u["memory_imitation_loss"]) for s, u in learnt if u.get("memory_states")]
        if past:
            label = "past rollouts' states (memory)"
            axes[3].plot(*zip(*past, strict=True), "s-", color="tab:purple", label=label)
        moded = [(s, u["mode_imitation_loss"]) for s, u in learnt if u.get("mode_steps")]
        if moded:
            axes[3].plot(*zip(*moded, strict=True), "^-", color="tab:brown", label="mode episodes' states")
        axes[3].legend(loc="upper right")
        axes[3].set_ylabel("imitation L1")
        axes[3].set_title("L1 distance of the policy's mode to the rule-based expert's action", fontsize=9)
        axes[3].grid(alpha=0.3)
    axes[-1].set_xlabel("environment steps (all vehicles)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def training_summary(log: list[dict], every: int) -> list[dict]:
    """The RL expert's training log in blocks of ``every`` updates: the
    mean of the updates' rewards per step (over the updates with sampled
    steps: a rollout of mode episodes only has none), the trajectories that
    ended and how, the mean imitation terms (``None`` where no update of the
    block learnt one), the steps of mode episodes (``expert train
    --mode-episodes``) and the mean seconds an update took."""
    if every < 1:
        raise ValueError(f"blocks of {every} updates")
    rows = []
    for start in range(0, len(log), every):
        block = log[start : start + every]
        ends = [sum(u["terminations"][k] for u in block) for k in range(5)]

        def mean_of(key: str, present: str, block: list[dict] = block) -> float | None:
            values = [u[key] for u in block if u.get(present)]
            return sum(values) / len(values) if values else None

        sampled = [u["mean_reward"] for u in block if u.get("samples", 1) > 0]
        rows.append(
            {
                "updates": (block[0]["update"], block[-1]["update"]),
                "steps": block[-1]["total_steps"],
                "reward_per_step": sum(sampled) / len(sampled) if sampled else None,
                "ended": sum(len(u["trajectory_returns"]) for u in block),
                "collisions": ends[0],
                "red_lights": ends[1],
                "blocked": ends[2],
                "off_route": sum(u.get("deviations", 0) for u in block),
                "completed": ends[4],
                "imitation_l1": mean_of("imitation_loss", "labelled"),
                "memory_l1": mean_of("memory_imitation_loss", "memory_states"),
                "mode_steps": sum(u.get("mode_steps", 0) for u in block),
                "mode_l1": mean_of("mode_imitation_loss", "mode_steps"),
                "update_s": sum(u.get("update_s", 0.0) for u in block) / len(block),
            }
        )
    return rows


def summary_table(rows: list[dict]) -> str:
    """:func:`training_summary`'s rows as a Markdown table."""

    def l1(x: float | None) -> str:
        return "-" if x is None else f"{x:.3f}"

    lines = [
        "| updates | steps | reward/step | ended | collisions | red lights | blocked | off route | completed "
        "| imitation L1 | L1 on the memory | mode steps | L1 on their states | update s |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        first, last = r["updates"]
        cells = [f"{first}-{last}", r["steps"], l1(r["reward_per_step"]), r["ended"], r["collisions"]]
        cells += [r["red_lights"], r["blocked"], r["off_route"], r["completed"]]
        cells += [l1(r["imitation_l1"]), l1(r["memory_l1"]), r["mode_steps"], l1(r["mode_l1"])]
        cells += [f"{r['update_s']:.1f}"]
        lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(lines)


RED_BANDS_M = ((20.0, 30.0), (10.0, 20.0), (4.0, 10.0), (0.0, 4.0))
"""The distance bands before a red stop line :func:`red_approaches` averages over."""


def _trace_rows(csv_path: Path) -> list[dict]:
    import csv

    with csv_path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = set(TRACE_COLUMNS) - set(reader.fieldnames or ())
        if missing:
            raise ValueError(f"{csv_path}: not a route trace (no {', '.join(sorted(missing))} column)")
        return list(reader)


def red_approaches(csv_path: Path) -> list[dict]:
    """One route's trace (:meth:`Trace.write_csv`) before red stop lines:
    per distance band of :data:`RED_BANDS_M`, the steps with a red light
    ahead in it, the driver's mean speed, throttle and brake, and the
    rule-based expert's mean throttle minus brake in the same states
    (``None`` where the expert drove); bands without such a step are left
    out."""
    return _red_bands(_trace_rows(csv_path))


def _red_bands(trace: list[dict]) -> list[dict]:
    rows = [r for r in trace if r["light"] == "red" and r["stop_line_m"]]
    out = []
    for lo, hi in RED_BANDS_M:
        band = [r for r in rows if lo <= float(r["stop_line_m"]) < hi]
        if not band:
            continue

        def mean(key: str, band: list[dict] = band) -> float:
            return sum(float(r[key]) for r in band) / len(band)

        taught = all(r["expert_throttle"] for r in band)
        out.append(
            {
                "band_m": (lo, hi),
                "steps": len(band),
                "speed_mps": mean("speed_mps"),
                "throttle": mean("throttle"),
                "brake": mean("brake"),
                "expert": mean("expert_throttle") - mean("expert_brake") if taught else None,
            }
        )
    return out


def red_approach_table(paths: list[Path]) -> str:
    """:func:`red_approaches` of each route's CSV as a Markdown table, with
    the red lights the route's trace records."""
    lines = [
        "| route | red lights run | metres before the red line | steps | speed m/s | throttle | brake "
        "| rule-based expert: throttle - brake |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for path in paths:
        trace = _trace_rows(path)
        runs = sum(r["events"].split("; ").count("red light") for r in trace)
        route = path.stem
        bands = _red_bands(trace)
        if not bands:
            lines.append(f"| {route} | {runs} | no red light ahead | | | | | |")
        for b in bands:
            lo, hi = b["band_m"]
            expert = "-" if b["expert"] is None else f"{b['expert']:+.2f}"
            cells = [route, runs, f"{lo:.0f}-{hi:.0f}", b["steps"], f"{b['speed_mps']:.1f}"]
            cells += [f"{b['throttle']:.2f}", f"{b['brake']:.2f}", expert]
            lines.append("| " + " | ".join(str(c) for c in cells) + " |")
    return "\n".join(lines)


WAIT_WITHIN_M = 10.0
"""A car standing (under :data:`STANDING_MPS`) this near a stop line waits at it
(``waits --within`` sets another: students stop 9.5-13 m back)."""
STANDING_MPS = 0.1


def light_waits(csv_path: Path, within_m: float = WAIT_WITHIN_M) -> dict:
    """How long one route's driver (its trace, :meth:`Trace.write_csv`)
    stood within ``within_m`` of a stop line, in simulated
    seconds, by the light's state then (``red``, ``yellow``, ``green``,
    ``off``); the longest unbroken such stand; the green phases it stood
    through (green until the light changed, the car standing all along);
    and the route's simulated time."""
    return _waits(_trace_rows(csv_path), within_m)


def _waits(trace: list[dict], within_m: float) -> dict:
    by_light = {"red": 0.0, "yellow": 0.0, "green": 0.0, "off": 0.0}
    longest = stand = previous_t = 0.0
    greens_missed = 0
    light_before = ""  # the light at the stand's step before; "" out of a stand
    for r in trace:
        t = float(r["time_s"])
        dt, previous_t = t - previous_t, t
        waiting = (
            r["stop_line_m"] != ""
            and float(r["stop_line_m"]) <= within_m
            and abs(float(r["speed_mps"])) < STANDING_MPS
        )
        if waiting:
            by_light[r["light"]] += dt
            stand += dt
            greens_missed += int(light_before == "green" and r["light"] != "green")
            light_before = r["light"]
        else:
            stand, light_before = 0.0, ""
        longest = max(longest, stand)
    return {
        "by_light_s": by_light,
        "longest_s": longest,
        "greens_missed": greens_missed,
        "route_s": previous_t,
    }


def wait_table(paths: list[Path], within_m: float = WAIT_WITHIN_M) -> str:
    """:func:`light_waits` of each route's CSV as a Markdown table, with a
    total row."""
    lines = [
        f"| route | standing within {within_m:g} m of a stop line: at red s | yellow s | green s "
        "| longest stand s | green phases stood through | route s |",
        "|---|---|---|---|---|---|---|",
    ]
    total = {"red": 0.0, "yellow": 0.0, "green": 0.0}
    longest, missed, route_s = 0.0, 0, 0.0
    for path in paths:
        w = light_waits(path, within_m)
        for k in total:
            total[k] += w["by_light_s"][k]
        longest, missed = max(longest, w["longest_s"]), missed + w["greens_missed"]
        route_s += w["route_s"]
        cells = [path.stem, *(f"{w['by_light_s'][k]:.2f}" for k in total)]
        cells += [f"{w['longest_s']:.2f}", str(w["greens_missed"]), f"{w['route_s']:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    cells = [f"all {len(paths)}", *(f"{total[k]:.2f}" for k in total), f"{longest:.2f}", str(missed)]
    lines.append("| " + " | ".join([*cells, f"{route_s:.2f}"]) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    import argparse
    import json

    parser = argparse.ArgumentParser(prog="python -m detrive_sim.plots", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rewards = sub.add_parser("rewards", help="the RL expert's training curves from expert_log.json")
    rewards.add_argument("log", type=Path)
    rewards.add_argument("png", type=Path)
    summary = sub.add_parser(
        "summary",
        help="the RL expert's training log as a table, in blocks of --every updates",
        description="Prints expert_log.json in blocks of updates: mean reward per step, the "
        "trajectories that ended by kind, the imitation terms (expert train --imitate).",
    )
    summary.add_argument("log", type=Path)
    summary.add_argument("--every", type=int, default=10, help="updates per row (default: 10)")
    lights = sub.add_parser(
        "red-lights",
        help="what the driver did before red lights, from detrive eval's OUT/plots/<route>.csv",
        description="For each route's trace (detrive eval writes OUT/plots/<route>.csv), the steps "
        "with a red light ahead in bands of 20-30, 10-20, 4-10 and 0-4 m before its stop line: the "
        "driver's mean speed, throttle and brake, and what the rule-based expert would have done in "
        "the same states (throttle minus brake).",
    )
    lights.add_argument("csv", type=Path, nargs="+", help="OUT/plots/<route>.csv files")
    waits = sub.add_parser(
        "waits",
        help="how long the driver stood at stop lines, by the light's state, from OUT/plots/<route>.csv",
        description=f"For each route's trace (detrive eval writes OUT/plots/<route>.csv), the simulated "
        f"seconds the driver stood (under {STANDING_MPS} m/s) within --within metres (default "
        f"{WAIT_WITHIN_M:g}) of a stop line while its light was red, yellow or green, the longest "
        "unbroken such stand, the green phases it stood through until the light changed, and the "
        "route's simulated time; a last row sums them (the longest: over all routes). Waiting at "
        "green costs a route nothing on the leaderboard short of its timeout: this shows it.",
    )
    waits.add_argument("csv", type=Path, nargs="+", help="OUT/plots/<route>.csv files")
    waits.add_argument(
        "--within",
        type=float,
        default=WAIT_WITHIN_M,
        metavar="M",
        help=f"count stands this near a stop line, in metres (default: {WAIT_WITHIN_M:g}; the "
        "compact students stop 9.5-13 m back)",
    )
    args = parser.parse_args(argv)
    if args.command == "waits" and not args.within > 0:
        parser.error(f"--within {args.within}: give a distance above 0 m")
    if args.command in ("red-lights", "waits"):
        try:
            if args.command == "red-lights":
                print(red_approach_table(args.csv))
            else:
                print(wait_table(args.csv, args.within))
        except (OSError, ValueError) as e:
            parser.error(f"{e}; give the CSV files detrive eval writes in OUT/plots/")
        return 0
    try:
        log = json.loads(args.log.read_text())
    except (OSError, ValueError) as e:
        parser.error(f"{args.log}: {e}")
    if not log:
        parser.error(f"{args.log}: no updates yet")
    if args.command == "summary":
        if args.every < 1:
            parser.error(f"--every {args.every}: give 1 or more")
        print(summary_table(training_summary(log, args.every)))
    else:
        reward_curves_png(log, args.png)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
