"""The PyTorch twin of the Rust model: the same configs, the same parameter
names, the same safetensors checkpoints.

It is what a user of the reference code would otherwise run, and the
yardstick of the Rust port: ``tests/tests/twin_parity.rs`` feeds both the
same checkpoint and inputs and compares the waypoints, and
``agent/tools/bench_models.py`` times both in one run.

The released configurations use PyTorch's own ``nn.Transformer`` (as the
public code does); the paper and compact ones DETR's layers with
positions in every attention layer, written here with
``nn.MultiheadAttention``.

    python agent/tools/twin.py forward --checkpoint m.safetensors \\
        --inputs in.safetensors --out out.safetensors
    python agent/tools/twin.py bench --config compact --batch 1,8
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path
from typing import Any

import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file
from torch import Tensor, nn

CONFIG_KEY = "detrive.config"
FORMAT_KEY = "detrive.format"
FORMAT = "detrive-checkpoint/1"
COMMANDS = 6
CONFIG_DIR = Path(__file__).resolve().parent.parent / "configs"
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)


def load_config(name_or_path: str) -> dict[str, Any]:
    """A preset name (``agent/configs/<name>.json``) or a JSON file."""
    path = Path(name_or_path)
    if not path.suffix:
        alias = {"released": "released-ii"}.get(name_or_path, name_or_path)
        path = CONFIG_DIR / f"{alias}.json"
    return check_config(json.loads(path.read_text()))


# Every enumerated field the twin branches on, with the values it knows, so
# that a config the twin does not understand fails instead of defaulting.
CHOICES = {
    ("image", "normalisation"): {"imagenet", "imagenet_on_255"},
    ("architecture", "kind"): {"detrive", "cilrs"},
    ("architecture", "detr", "positional", "kind"): {"sine", "learned"},
    ("architecture", "detr", "box_head"): {"linear", "mlp"},
    ("architecture", "fusion", "labels"): {"argmax", "objectness"},
    ("architecture", "fusion", "layout"): {"blocks", "per_query"},
}


def check_config(config: dict[str, Any]) -> dict[str, Any]:
    for path, allowed in CHOICES.items():
        value: Any = config
        for key in path:
            value = value.get(key) if isinstance(value, dict) else None
        if value is not None and value not in allowed:
            raise ValueError(f"config {'.'.join(path)} = {value!r}: the twin knows {allowed}")
    return config


# --- backbone -------------------------------------------------------------


class Block(nn.Module):
    """A torchvision residual block (basic or bottleneck, stride on the 3x3)."""

    def __init__(self, c_in: int, width: int, stride: int, *, bottleneck: bool) -> None:
        super().__init__()
        self.bottleneck = bottleneck
        if bottleneck:
            c_out = width * 4
            self.conv1 = nn.Conv2d(c_in, width, 1, bias=False)
            self.bn1 = nn.BatchNorm2d(width)
            self.conv2 = nn.Conv2d(width, width, 3, stride, 1, bias=False)
            self.bn2 = nn.BatchNorm2d(width)
            self.conv3 = nn.Conv2d(width, c_out, 1, bias=False)
            self.bn3 = nn.BatchNorm2d(c_out)
        else:
            c_out = width
            self.conv1 = nn.Conv2d(c_in, width, 3, stride, 1, bias=False)
            self.bn1 = nn.BatchNorm2d(width)
            self.conv2 = nn.Conv2d(width, width, 3, 1, 1, bias=False)
            self.bn2 = nn.BatchNorm2d(width)
        self.downsample = None
        if stride != 1 or c_in != c_out:
            self.downsample = nn.Sequential(
                nn.Conv2d(c_in, c_out, 1, stride, bias=False), nn.BatchNorm2d(c_out)
            )
        self.c_out = c_out

    def forward(self, x: Tensor) -> Tensor:
        y = self.bn1(self.conv1(x)).relu()
        if self.bottleneck:
            y = self.bn2(self.conv2(y)).relu()
            y = self.bn3(self.conv3(y))
        else:
            y = self.bn2(self.conv2(y))
        identity = x if self.downsample is None else self.downsample(x)
        return (y + identity).relu()


STAGES = {18: ([2, 2, 2, 2], False), 34: ([3, 4, 6, 3], False), 50: ([3, 4, 6, 3], True)}


class ResNet(nn.Module):
    """torchvision's ResNet without ``avgpool``/``fc``, returning layer4's map."""

    def __init__(self, depth: int, base_width: int) -> None:
        super().__init__()
        blocks, bottleneck = STAGES[depth]
        self.conv1 = nn.Conv2d(3, base_width, 7, 2, 3, bias=False)
        self.bn1 = nn.BatchNorm2d(base_width)
        c_in = base_width
        for stage, count in enumerate(blocks):
            layer = []
            for i in range(count):
                stride = 2 if stage > 0 and i == 0 else 1
                block = Block(c_in, base_width << stage, stride, bottleneck=bottleneck)
                c_in = block.c_out
                layer.append(block)
            setattr(self, f"layer{stage + 1}", nn.Sequential(*layer))
        self.out_channels = c_in

    def forward(self, x: Tensor) -> Tensor:
        x = nn.functional.max_pool2d(self.bn1(self.conv1(x)).relu(), 3, 2, 1)
        for stage in range(1, 5):
            x = getattr(self, f"layer{stage}")(x)
        return x


# --- DETR -----------------------------------------------------------------


class EncoderLayer(nn.Module):
    """DETR's post-norm encoder layer (positions on queries and keys)."""

    def __init__(self, d: int, heads: int, ff: int, dropout: float) -> None:
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d, heads, dropout=dropout, batch_first=True)
        self.linear1, self.linear2 = nn.Linear(d, ff), nn.Linear(ff, d)
        self.norm1, self.norm2 = nn.LayerNorm(d), nn.LayerNorm(d)
        self.dropout = nn.Dropout(dropout)

    def forward(self, src: Tensor, pos: Tensor) -> Tensor:
        qk = src + pos
        src = self.norm1(src + self.dropout(self.self_attn(qk, qk, src, need_weights=False)[0]))
        fed = self.linear2(self.dropout(self.linear1(src).relu()))
        return self.norm2(src + self.dropout(fed))


class DecoderLayer(nn.Module):
    """DETR's post-norm decoder layer."""

    def __init__(self, d: int, heads: int, ff: int, dropout: float) -> None:
        super().__init__()
        self.self_attn = nn.MultiheadAttention(d, heads, dropout=dropout, batch_first=True)
        self.multihead_attn = nn.MultiheadAttention(d, heads, dropout=dropout, batch_first=True)
        self.linear1, self.linear2 = nn.Linear(d, ff), nn.Linear(ff, d)
        self.norm1, self.norm2, self.norm3 = nn.LayerNorm(d), nn.LayerNorm(d), nn.LayerNorm(d)
        self.dropout = nn.Dropout(dropout)

    def forward(self, tgt: Tensor, memory: Tensor, pos: Tensor, query: Tensor) -> Tensor:
        qk = tgt + query
        tgt = self.norm1(tgt + self.dropout(self.self_attn(qk, qk, tgt, need_weights=False)[0]))
        attended = self.multihead_attn(tgt + query, memory + pos, memory, need_weights=False)[0]
        tgt = self.norm2(tgt + self.dropout(attended))
        fed = self.linear2(self.dropout(self.linear1(tgt).relu()))
        return self.norm3(tgt + self.dropout(fed))


class Stack(nn.Module):
    """``layers`` and a final ``norm``, as ``nn.TransformerEncoder`` names them."""

    def __init__(self, layers: list[nn.Module], d: int) -> None:
        super().__init__()
        self.layers = nn.ModuleList(layers)
        self.norm = nn.LayerNorm(d)


class DetrTransformer(nn.Module):
    """Encoder and decoder with positions in every attention layer (batch-first)."""

    def __init__(self, cfg: dict[str, Any]) -> None:
        super().__init__()
        d, heads, ff, p = cfg["d_model"], cfg["heads"], cfg["feedforward_dim"], cfg["dropout"]
        self.encoder = Stack([EncoderLayer(d, heads, ff, p) for _ in range(cfg["encoder_layers"])], d)
        self.decoder = Stack([DecoderLayer(d, heads, ff, p) for _ in range(cfg["decoder_layers"])], d)

    def forward(self, src: Tensor, pos: Tensor, query: Tensor) -> Tensor:
        for layer in self.encoder.layers:
            src = layer(src, pos)
        memory = self.encoder.norm(src)
        tgt = torch.zeros_like(query)
        for layer in self.decoder.layers:
            tgt = layer(tgt, memory, pos, query)
        return self.decoder.norm(tgt)


def sine_position(h: int, w: int, d: int) -> Tensor:
    """DETR's ``PositionEmbeddingSine(d / 2, normalize=True)``: [1, h*w, d]."""
    features = d // 2
    eps, scale = 1e-6, 2 * math.pi
    y = (torch.arange(h, dtype=torch.float32) + 1) / (h + eps) * scale
    x = (torch.arange(w, dtype=torch.float32) + 1) / (w + eps) * scale
    i = torch.arange(features, dtype=torch.float32)
    dim_t = torch.exp(torch.floor(i / 2) * 2 / features * math.log(10000.0))

    def encode(t: Tensor) -> Tensor:
        angles = t[:, None] / dim_t[None, :]
        return torch.stack((angles[:, 0::2].sin(), angles[:, 1::2].cos()), dim=2).flatten(1)

    pos_y = encode(y)[:, None, :].expand(h, w, features)
    pos_x = encode(x)[None, :, :].expand(h, w, features)
    return torch.cat((pos_y, pos_x), dim=-1).reshape(1, h * w, d)


class BoxMlp(nn.Module):
    """DETR's three-layer box MLP (``layers.{0,1,2}``)."""

    def __init__(self, d: int) -> None:
        super().__init__()
        self.layers = nn.ModuleList([nn.Linear(d, d), nn.Linear(d, d), nn.Linear(d, 4)])

    def forward(self, x: Tensor) -> Tensor:
        for i, layer in enumerate(self.layers):
            x = layer(x)
            if i < 2:
                x = x.relu()
        return x


class Detr(nn.Module):
    """The perception module, parameter names as the release's ``DETR``."""

    def __init__(self, config: dict[str, Any], detr: dict[str, Any]) -> None:
        super().__init__()
        d = detr["d_model"]
        backbone = config["backbone"]
        self.backbone = ResNet(backbone["depth"], backbone["base_width"])
        self.conv = nn.Conv2d(self.backbone.out_channels, d, 1)
        self.positional = detr["positional"]
        if self.positional["kind"] == "learned":
            self.transformer: nn.Module = nn.Transformer(
                d,
                detr["heads"],
                detr["encoder_layers"],
                detr["decoder_layers"],
                detr["feedforward_dim"],
                detr["dropout"],
            )
            self.row_embed = nn.Parameter(torch.rand(self.positional["rows"], d // 2))
            self.col_embed = nn.Parameter(torch.rand(self.positional["cols"], d // 2))
        else:
            self.transformer = DetrTransformer(detr)
        self.query_pos = nn.Parameter(torch.rand(detr["queries"], d))
        self.linear_class = nn.Linear(d, detr["classes"] + 1)
        self.linear_bbox = nn.Linear(d, 4) if detr["box_head"] == "linear" else BoxMlp(d)

    def forward(self, images: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """-> logits [b, q, c + 1], boxes [b, q, 4], features [b, d, h*w]."""
        fmap = self.conv(self.backbone(images))
        b, d, h, w = fmap.shape
        tokens = fmap.flatten(2).transpose(1, 2)
        queries = self.query_pos.unsqueeze(0).expand(b, -1, -1)
        if self.positional["kind"] == "learned":
            pos = torch.cat(
                (
                    self.col_embed[:w].unsqueeze(0).repeat(h, 1, 1),
                    self.row_embed[:h].unsqueeze(1).repeat(1, w, 1),
                ),
                dim=-1,
            ).flatten(0, 1)
            src = pos.unsqueeze(1) + self.positional["feature_scale"] * tokens.transpose(0, 1)
            decoded = self.transformer(src, queries.transpose(0, 1)).transpose(0, 1)
        else:
            decoded = self.transformer(tokens, sine_position(h, w, d).to(images), queries)
        return self.linear_class(decoded), self.linear_bbox(decoded).sigmoid(), fmap.flatten(2)


class ImageEncoder(nn.Module):
    """``image_encoder``: detections (+ the residual path) to one vector."""

    def __init__(self, config: dict[str, Any]) -> None:
        super().__init__()
        arch = config["architecture"]
        detr, fusion = arch["detr"], arch["fusion"]
        self.fusion = fusion
        self.features = Detr(config, detr)
        h, w = (config["image"]["height"] + 31) // 32, (config["image"]["width"] + 31) // 32
        residual = 0
        if fusion["residual"]:
            self.linear_map = nn.Linear(h * w, 1)
            residual = detr["d_model"]
        self.linear = nn.Linear(5 * detr["queries"] + residual, fusion["out_dim"])

    def forward(self, images: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        logits, boxes, features = self.features(images)
        probabilities = logits.softmax(-1)
        if self.fusion["labels"] == "argmax":
            labels = probabilities[:, :, :-1].argmax(-1).float()
        else:
            labels = 1 - probabilities[:, :, -1]
        if self.fusion["layout"] == "blocks":
            detected = torch.cat((labels, boxes.flatten(1)), dim=1)
        else:
            detected = torch.cat((labels.unsqueeze(2), boxes), dim=2).flatten(1)
        if self.fusion["residual"]:
            detected = torch.cat((detected, self.linear_map(features).flatten(1)), dim=1)
        return self.linear(detected), logits, boxes


class Detrive(nn.Module):
    """The whole Detrive network, names as the release's ``DETRIVE``."""

    def __init__(self, config: dict[str, Any]) -> None:
        super().__init__()
        arch = config["architecture"]
        fusion, planner = arch["fusion"], arch["planner"]
        self.image_encoder = ImageEncoder(config)
        self.measurements = None
        if fusion["measurements"] is not None:
            m = fusion["measurements"]
            self.measurements = nn.Sequential(
                nn.Linear(1 + COMMANDS, m), nn.ReLU(), nn.Linear(m, fusion["out_dim"])
            )
        d0, d1, d2 = planner["join_dims"]
        self.join = nn.Sequential(
            nn.Linear(planner["input_dim"], d0),
            nn.ReLU(),
            nn.Linear(d0, d1),
            nn.ReLU(),
            nn.Linear(d1, d2),
            nn.ReLU(),
        )
        self.decoder = nn.GRUCell(4, d2)
        self.output = nn.Linear(d2, 2)
        self.waypoints = planner["waypoints"]

    def forward(self, images: Tensor, speed: Tensor, command: Tensor, target: Tensor) -> dict:
        fused, logits, boxes = self.image_encoder(images)
        if self.measurements is not None:
            one_hot = nn.functional.one_hot(command, COMMANDS).float()
            fused = fused + self.measurements(torch.cat((speed[:, None], one_hot), dim=1))
        z = self.join(fused)
        x = torch.zeros_like(target)
        out = []
        for _ in range(self.waypoints):
            z = self.decoder(torch.cat((x, target), dim=1), z)
            x = self.output(z) + x
            out.append(x)
        return {"waypoints": torch.stack(out, dim=1), "logits": logits, "boxes": boxes}


class Cilrs(nn.Module):
    """The classification baseline, names as ``agent/src/model/cilrs.rs``."""

    def __init__(self, config: dict[str, Any]) -> None:
        super().__init__()
        cilrs = config["architecture"]
        backbone = config["backbone"]
        self.backbone = ResNet(backbone["depth"], backbone["base_width"])
        c, s, hidden, p = (
            self.backbone.out_channels,
            cilrs["speed_dim"],
            cilrs["hidden_dim"],
            cilrs["dropout"],
        )
        self.speed_encoder = nn.Sequential(nn.Linear(1, s), nn.ReLU(), nn.Linear(s, s), nn.ReLU())
        self.join = nn.Linear(c + s, hidden)

        def head(n_in: int, n_out: int) -> nn.Sequential:
            return nn.Sequential(nn.Linear(n_in, hidden), nn.ReLU(), nn.Dropout(p), nn.Linear(hidden, n_out))

        self.branches = nn.ModuleList([head(hidden, 3) for _ in range(COMMANDS)])
        self.speed_branch = head(c, 1)

    def forward(self, images: Tensor, speed: Tensor, command: Tensor, target: Tensor) -> dict:
        del target  # CILRS reads the command, not the target point
        pooled = self.backbone(images).mean(dim=(2, 3))
        joint = self.join(torch.cat((pooled, self.speed_encoder(speed[:, None])), dim=1)).relu()
        every = torch.stack([branch(joint) for branch in self.branches], dim=1)
        raw = every[torch.arange(len(command)), command]
        controls = torch.cat((raw[:, :1].tanh(), raw[:, 1:].sigmoid()), dim=1)
        return {"controls": controls, "speed_mps": self.speed_branch(pooled).squeeze(1)}


class Twin(nn.Module):
    """Normalisation plus the network of ``config``."""

    def __init__(self, config: dict[str, Any]) -> None:
        super().__init__()
        self.config = config
        kind = config["architecture"]["kind"]
        self.net = Detrive(config) if kind == "detrive" else Cilrs(config)
        self.on_255 = config["image"]["normalisation"] == "imagenet_on_255"
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1), False)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1), False)

    def forward(self, images: Tensor, speed: Tensor, command: Tensor, target: Tensor) -> dict:
        x = images if self.on_255 else images / 255.0
        return self.net((x - self.mean) / self.std, speed, command, target)

    def state_dict_names(self) -> dict[str, Tensor]:
        return self.net.state_dict()


def load(path: Path) -> Twin:
    """A twin with the weights and embedded config of a Rust checkpoint."""
    with safe_open(str(path), "pt") as f:
        metadata = f.metadata() or {}
    if CONFIG_KEY not in metadata:
        sys.exit(f"{path}: no embedded config ({CONFIG_KEY})")
    twin = Twin(check_config(json.loads(metadata[CONFIG_KEY])))
    missing, unexpected = twin.net.load_state_dict(load_file(str(path)), strict=False)
    if missing or unexpected:
        sys.exit(f"{path}: missing {missing[:5]}, unexpected {unexpected[:5]}")
    return twin.eval()


def save(twin: Twin, path: Path, extra: dict[str, str] | None = None) -> None:
    """Writes the twin's weights in the Rust checkpoint layout."""
    tensors = {k: v.detach().contiguous() for k, v in twin.net.state_dict().items()}
    metadata = {**(extra or {}), FORMAT_KEY: FORMAT, CONFIG_KEY: json.dumps(twin.config)}
    save_file(tensors, str(path), metadata=metadata)


def random_inputs(config: dict[str, Any], batch: int, seed: int) -> dict[str, Tensor]:
    g = torch.Generator().manual_seed(seed)
    h, w = config["image"]["height"], config["image"]["width"]
    return {
        "images": torch.rand(batch, 3, h, w, generator=g) * 255,
        "speed_mps": torch.rand(batch, generator=g) * 8,
        "command": torch.arange(batch) % COMMANDS,
        "target_point": torch.randn(batch, 2, generator=g) * 10,
    }


def run(twin: Twin, inputs: dict[str, Tensor]) -> dict[str, Tensor]:
    with torch.inference_mode():
        return twin(inputs["images"], inputs["speed_mps"], inputs["command"], inputs["target_point"])


def cmd_forward(args: argparse.Namespace) -> None:
    twin = load(args.checkpoint)
    outputs = run(twin, load_file(str(args.inputs)))
    save_file({k: v.contiguous() for k, v in outputs.items()}, str(args.out))


def cmd_init(args: argparse.Namespace) -> None:
    torch.manual_seed(args.seed)
    save(Twin(load_config(args.config)), args.out)


def cmd_inputs(args: argparse.Namespace) -> None:
    save_file(random_inputs(load_config(args.config), args.batch, args.seed), str(args.out))


def imitation_loss(out: dict[str, Tensor], targets: dict[str, Tensor]) -> Tensor:
    """The Rust side's imitation loss (agent/src/model/loss.rs)."""
    if "waypoints" in out:
        return nn.functional.l1_loss(out["waypoints"], targets["waypoints"])
    return nn.functional.l1_loss(out["controls"], targets["controls"]) + 0.05 * nn.functional.l1_loss(
        out["speed_mps"], targets["speed_mps"]
    )


def bench_step(
    twin: Twin,
    optimiser: torch.optim.Optimizer,
    inputs: dict[str, Tensor],
    targets: dict[str, Tensor],
    *,
    train: bool,
) -> None:
    """One timed unit: an inference pass, or a training step (forward, loss, backward, Adam)."""
    if not train:
        run(twin, inputs)
        return
    out = twin(inputs["images"], inputs["speed_mps"], inputs["command"], inputs["target_point"])
    optimiser.zero_grad(set_to_none=True)
    imitation_loss(out, targets).backward()
    optimiser.step()


def cmd_bench(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    twin = Twin(load_config(args.config))
    twin.train(args.train)
    optimiser = torch.optim.Adam(twin.parameters(), lr=1e-4)
    rows = []
    for batch in args.batch:
        inputs = random_inputs(twin.config, batch, seed=0)
        g = torch.Generator().manual_seed(1)
        targets = {
            "waypoints": torch.randn(batch, 4, 2, generator=g) * 5,
            "controls": torch.rand(batch, 3, generator=g),
            "speed_mps": torch.rand(batch, generator=g) * 8,
        }

        for _ in range(args.warmup):
            bench_step(twin, optimiser, inputs, targets, train=args.train)
        times = []
        for _ in range(args.iters):
            start = time.perf_counter()
            bench_step(twin, optimiser, inputs, targets, train=args.train)
            times.append(time.perf_counter() - start)
        rows.append(
            {
                "batch": batch,
                "median_ms": statistics.median(times) * 1e3,
                "min_ms": min(times) * 1e3,
                "max_ms": max(times) * 1e3,
            }
        )
    params = sum(p.numel() for p in twin.parameters())
    report = {
        "config": twin.config["name"],
        "mode": "train" if args.train else "inference",
        "parameters": params,
        "gflops_per_frame": flops_per_frame(twin) / 1e9,
        "peak_rss_mib": peak_rss_mib(),
        "rows": rows,
    }
    print(json.dumps(report))


def flops_per_frame(twin: Twin) -> float:
    """Floating-point operations of one frame's forward pass (a multiply-add is 2)."""
    from torch.utils.flop_counter import FlopCounterMode

    inputs = random_inputs(twin.config, 1, seed=0)
    counter = FlopCounterMode(display=False)
    # FlopCounterMode needs autograd on (it hooks the backward graph); the
    # forward's count is the same.
    with counter:
        twin(inputs["images"], inputs["speed_mps"], inputs["command"], inputs["target_point"])
    return float(counter.get_total_flops())


def peak_rss_mib() -> float:
    """The process's peak resident memory so far."""
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    forward = sub.add_parser("forward", help="run a checkpoint on an inputs file")
    forward.add_argument("--checkpoint", type=Path, required=True)
    forward.add_argument("--inputs", type=Path, required=True)
    forward.add_argument("--out", type=Path, required=True)
    forward.set_defaults(run=cmd_forward)
    init = sub.add_parser("init", help="write a freshly initialised checkpoint")
    init.add_argument("--config", required=True, help="preset name or JSON file")
    init.add_argument("--seed", type=int, default=0)
    init.add_argument("--out", type=Path, required=True)
    init.set_defaults(run=cmd_init)
    inputs = sub.add_parser("inputs", help="write a seeded random inputs file")
    inputs.add_argument("--config", required=True)
    inputs.add_argument("--batch", type=int, default=3)
    inputs.add_argument("--seed", type=int, default=0)
    inputs.add_argument("--out", type=Path, required=True)
    inputs.set_defaults(run=cmd_inputs)
    bench = sub.add_parser("bench", help="time inference; prints one JSON line")
    bench.add_argument("--config", required=True)
    bench.add_argument("--batch", type=lambda s: [int(b) for b in s.split(",")], default=[1, 8])
    bench.add_argument("--iters", type=int, default=20)
    bench.add_argument("--warmup", type=int, default=3)
    bench.add_argument("--threads", type=int, default=2)
    bench.add_argument(
        "--train", action="store_true", help="time training steps (forward, L1, backward, Adam)"
    )
    bench.set_defaults(run=cmd_bench)
    args = parser.parse_args(argv)
    args.run(args)


if __name__ == "__main__":
    main()
