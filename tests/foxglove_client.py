"""A Foxglove app as the tests see it: a WebSocket client (subprotocol ``foxglove.sdk.v1``) subscribing to
every advertised channel and counting the messages per topic."""

from __future__ import annotations

import asyncio
import json
import struct
import time

import websockets


def receive(url: str, wanted: set[str], timeout_s: float) -> tuple[dict[str, dict], dict[str, int]]:
    """The channels the server at `url` advertises and the messages received per topic, once every
    wanted topic has one (or the server closed, or `timeout_s` passed)."""
    return asyncio.run(_receive(url, wanted, timeout_s))


async def _receive(url: str, wanted: set[str], timeout_s: float) -> tuple[dict[str, dict], dict[str, int]]:
    """Subscribe to every channel the server advertises; its channels and the messages per topic, once
    every wanted topic has one (or the episode ended and the server closed)."""
    channels, counts, topic_of = {}, {}, {}
    async with websockets.connect(url, subprotocols=["foxglove.sdk.v1"], max_size=None) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        deadline = time.monotonic() + timeout_s
        try:
            while not wanted <= {t for t, n in counts.items() if n} and time.monotonic() < deadline:
                message = await asyncio.wait_for(ws.recv(), deadline - time.monotonic())
                if isinstance(message, str):
                    op = json.loads(message)
                    if op["op"] == "advertise":
                        channels.update({c["topic"]: c for c in op["channels"]})
                        topic_of.update({c["id"]: c["topic"] for c in op["channels"]})
                        await _subscribe(ws, [c["id"] for c in op["channels"]])
                    assert op["op"] != "status", op  # e.g. a subscription to a channel not yet registered
                elif message[0] == 1:  # message data: opcode, subscription id (u32), log time (u64), payload
                    subscription, _ = struct.unpack_from("<IQ", message, 1)
                    counts[topic_of[subscription]] = counts.get(topic_of[subscription], 0) + 1
        except websockets.ConnectionClosed:
            pass
    return channels, counts


async def _subscribe(ws: websockets.ClientConnection, channel_ids: list[int]) -> None:
    await ws.send(json.dumps({"op": "subscribe", "subscriptions": [{"id": i, "channelId": i} for i in channel_ids]}))
