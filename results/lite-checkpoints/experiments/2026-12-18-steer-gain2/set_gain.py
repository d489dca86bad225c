"""Copy a checkpoint with another controller steer gain in its input spec (the 2026-12-18-steer-gain2 drive-time probes).

    python set_gain.py SRC.pt DST.pt GAIN     # e.g. checkpoints/metdrive-lite.pt shipped-at2.pt 2
"""
import sys

import torch

src, dst, gain = sys.argv[1], sys.argv[2], float(sys.argv[3])
payload = torch.load(src, map_location="cpu", weights_only=True)
payload["extra"]["inputs"] = dict(payload["extra"]["inputs"], steer_gain=gain)
torch.save(payload, dst)
