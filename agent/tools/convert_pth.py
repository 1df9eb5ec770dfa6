"""Convert a PyTorch checkpoint of the public Detrive code into a Detrive
checkpoint (safetensors, config embedded) that ``detrive serve --checkpoint``
loads.

The public code saves ``model.state_dict()`` of its ``DETRIVE`` module; its
parameter names are the ones of the ``released-i`` and ``released-ii``
presets (checked here name by name and shape by shape before anything is
written). Detrive-II is recognised by its ``image_encoder.linear_map``.

    python agent/tools/convert_pth.py best_model.pth --out detrive-ii.safetensors
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import torch

import twin


def state_dict_of(checkpoint: object) -> dict[str, torch.Tensor]:
    """The tensors of a ``.pth``: a bare state_dict, or one under a common key."""
    if isinstance(checkpoint, dict):
        for key in ("state_dict", "model", "model_state_dict"):
            inner = checkpoint.get(key)
            if isinstance(inner, dict):
                checkpoint = inner
                break
    if not isinstance(checkpoint, dict) or not all(isinstance(v, torch.Tensor) for v in checkpoint.values()):
        raise ValueError("the file holds no state_dict (a mapping of names to tensors)")
    return {k.removeprefix("module."): v for k, v in checkpoint.items()}


def convert(source: Path, out: Path, config_name: str | None) -> str:
    """Writes ``out``; returns the name of the config used."""
    tensors = state_dict_of(torch.load(source, map_location="cpu", weights_only=True))
    if config_name is None:
        residual = "image_encoder.linear_map.weight" in tensors
        config_name = "released-ii" if residual else "released-i"
    model = twin.Twin(twin.load_config(config_name))
    expected = model.net.state_dict()
    missing = sorted(set(expected) - set(tensors))
    unexpected = sorted(set(tensors) - set(expected))
    wrong = [
        f"{name}: file {tuple(tensors[name].shape)}, model {tuple(t.shape)}"
        for name, t in expected.items()
        if name in tensors and tensors[name].shape != t.shape
    ]
    if missing or unexpected or wrong:
        problems = [f"missing {name}" for name in missing[:10]]
        problems += [f"unexpected {name}" for name in unexpected[:10]]
        problems += wrong[:10]
        raise ValueError(f"{source} does not fit config {config_name}:\n  " + "\n  ".join(problems))
    model.net.load_state_dict(tensors)
    twin.save(model, out, extra={"detrive.source": source.name})
    return config_name


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source", type=Path, help="the .pth file")
    parser.add_argument("--out", type=Path, required=True, help="the .safetensors to write")
    parser.add_argument("--config", help="preset or JSON file (default: released-i or released-ii, detected)")
    args = parser.parse_args(argv)
    try:
        name = convert(args.source, args.out, args.config)
    except (ValueError, OSError, RuntimeError) as err:
        sys.exit(f"error: {err}")
    print(f"wrote {args.out} ({name})")


if __name__ == "__main__":
    main()
