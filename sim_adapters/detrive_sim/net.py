"""Zenoh session set-up for the simulator side: the same flags as every
Detrive command (``--mode``, ``--connect``, ``--listen``, ``--zenoh-config``,
``--scouting``), with the same defaults (peer mode, multicast scouting off).
"""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass, field

import zenoh

__all__ = ["ZenohArgs", "add_zenoh_args"]


@dataclass
class ZenohArgs:
    """How to reach the other processes."""

    mode: str | None = None
    connect: list[str] = field(default_factory=list)
    listen: list[str] = field(default_factory=list)
    zenoh_config: str | None = None
    scouting: bool = False

    @staticmethod
    def from_namespace(ns: argparse.Namespace) -> ZenohArgs:
        return ZenohArgs(ns.mode, ns.connect or [], ns.listen or [], ns.zenoh_config, ns.scouting)

    def config(self) -> zenoh.Config:
        config = zenoh.Config.from_file(self.zenoh_config) if self.zenoh_config else zenoh.Config()
        if self.mode:
            config.insert_json5("mode", json.dumps(self.mode))
        elif not self.zenoh_config:
            config.insert_json5("mode", '"peer"')
        if self.connect:
            config.insert_json5("connect/endpoints", json.dumps(self.connect))
        if self.listen:
            config.insert_json5("listen/endpoints", json.dumps(self.listen))
        if not self.zenoh_config or self.scouting:
            config.insert_json5("scouting/multicast/enabled", json.dumps(self.scouting))
        return config

    def open(self) -> zenoh.Session:
        return zenoh.open(self.config())


def add_zenoh_args(parser: argparse.ArgumentParser) -> None:
    """Adds the shared Zenoh flags to ``parser``."""
    g = parser.add_argument_group("zenoh")
    g.add_argument("--mode", choices=["peer", "client", "router"], help="Zenoh mode (default: peer)")
    g.add_argument(
        "--connect",
        action="append",
        metavar="ENDPOINT",
        help="endpoint to connect to, e.g. tcp/127.0.0.1:7447 (repeatable)",
    )
    g.add_argument(
        "--listen",
        action="append",
        metavar="ENDPOINT",
        help="endpoint to listen on, e.g. tcp/0.0.0.0:7447 (repeatable)",
    )
    g.add_argument("--zenoh-config", metavar="FILE", help="Zenoh JSON5 config file, passed through unchanged")
    g.add_argument("--scouting", action="store_true", help="turn multicast scouting on (off by default)")
