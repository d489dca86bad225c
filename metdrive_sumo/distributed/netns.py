"""Machines on one Linux host: a LAN of network namespaces, to try, test and benchmark a distributed run
without more machines (root only).

Each host is a network namespace with its own loopback and one veth link to a switch (a bridge in a
namespace of its own); host i has the address ``10.77.0.<i + 1>/24``. `cut` takes a host's link down
at the switch (a partition: the host keeps running, its packets go nowhere), `restore` brings it back.
All namespaces carry the LAN's unique name and are deleted on `close`, even after a failure.
"""

from __future__ import annotations

import os
import subprocess
import uuid
from collections.abc import Sequence

SUBNET = "10.77.0"


class NetnsError(RuntimeError):
    """Network namespaces cannot be made here (not root, no `ip`, no veth or bridge support)."""


def _ip(*args: str) -> None:
    done = subprocess.run(["ip", *args], capture_output=True, text=True)
    if done.returncode != 0:
        raise NetnsError(f"ip {' '.join(args)}: {done.stderr.strip()}")


class NamespaceLan:
    """`hosts` namespaces on one switch; use as a context manager."""

    def __init__(self, hosts: int = 3) -> None:
        if os.geteuid() != 0:
            raise NetnsError("network namespaces need root")
        self.name = f"md{uuid.uuid4().hex[:6]}"  # interface names stay within 15 characters
        self.switch = f"{self.name}-sw"
        self.hosts = [f"{self.name}-h{i}" for i in range(hosts)]
        self._made: list[str] = []
        try:
            self._build()
        except (NetnsError, OSError):
            self.close()
            raise

    def _build(self) -> None:
        for namespace in (self.switch, *self.hosts):
            _ip("netns", "add", namespace)
            self._made.append(namespace)
            _ip("-n", namespace, "link", "set", "lo", "up")
        _ip("-n", self.switch, "link", "add", "br0", "type", "bridge")
        _ip("-n", self.switch, "link", "set", "br0", "up")
        for i, host in enumerate(self.hosts):
            _ip("-n", self.switch, "link", "add", self.port(i), "type", "veth", "peer", "name", "eth0",
                "netns", host)
            _ip("-n", self.switch, "link", "set", self.port(i), "master", "br0", "up")
            _ip("-n", host, "addr", "add", f"{self.address(i)}/24", "dev", "eth0")
            _ip("-n", host, "link", "set", "eth0", "up")

    def port(self, host: int) -> str:
        """The switch's end of a host's link."""
        return f"{self.name}p{host}"

    @staticmethod
    def address(host: int) -> str:
        return f"{SUBNET}.{host + 1}"

    def command(self, host: int, argv: Sequence[str]) -> list[str]:
        """`argv` run on a host (in its namespace)."""
        return ["ip", "netns", "exec", self.hosts[host], *argv]

    def cut(self, host: int) -> None:
        _ip("-n", self.switch, "link", "set", self.port(host), "down")

    def restore(self, host: int) -> None:
        _ip("-n", self.switch, "link", "set", self.port(host), "up")

    def close(self) -> None:
        for namespace in reversed(self._made):
            subprocess.run(["ip", "netns", "del", namespace], capture_output=True)
        self._made.clear()

    def __enter__(self) -> NamespaceLan:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
