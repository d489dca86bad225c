"""Training losses: TransFuser's L1 waypoint loss and METDrive's temporal-guidance (TG) loss.

Our precise reading of the paper's Eq. 5
----------------------------------------
The paper writes, over n history steps,

    L_TG = α ‖y([F_g, F_t]_{t=0}^{n/2}) − ŷ_{[0..n/2]}‖² + β ‖y([F_g, F_t]_{t=n/2}^{n}) − ŷ_{[n/2..n]}‖²

and says the features "from the perception and states closer to the current time are assigned
higher importance" with α > β. For α to weigh the states closer to now, the paper's t counts back
from the current step (t = 0 is now). In our arrays (oldest first, current last, indices 0..n-1):

- *recent* window: array steps [n/2, n) (the paper's t ∈ [0, n/2]) -> F_t^recent,
- *past* window: array steps [0, n/2) (the paper's t ∈ [n/2, n]) -> F_t^past,
- *full*: all n steps -> F_t, decoded to the full-span prediction ŷ (the one trained with L1).

The temporal branch alone is masked (:mod:`.temporal`): the perception input is one frame, so
F_g is shared. Each masked feature [F_g, F_t^window] goes through the same waypoint decoder y(·)
and yields a partial trajectory of K waypoints, of which "the corresponding part" is compared:

    L_TG = α · mean_{b, k < K/2} ‖y_recent[b,k] − ŷ[b,k]‖²  +  β · mean_{b, k ≥ K/2} ‖y_past[b,k] − ŷ[b,k]‖²

i.e. the recent history must already explain the near-future half of the full prediction
(weight α, default 1.0) and the older history its far-future half (weight β, default 0.5);
‖·‖² is the squared Euclidean distance of a waypoint in metres², averaged over batch and waypoints.

ŷ is detached by default (``ModelConfig.tg_detach_full``): the full-span prediction is the target,
supervised by the ground truth through L1, and TG pulls each half-window's prediction toward it,
so the temporal branch must carry consistent information in both halves of the history; without
the stop-gradient the TG term would also drag the full prediction toward the weaker partial ones.

Total loss = L1(ŷ, ground truth) + λ · L_TG (λ = ``ModelConfig.tg_weight``), plus, with an
occupancy head, ``occupancy_weight`` · the auxiliary BEV occupancy BCE (:func:`occupancy_loss`) and,
with a light head, ``light_weight`` · the light-hazard BCE (:func:`light_loss`; frames standing at a green
light's line weigh ``light_standing_green_weight``) and, with a path head,
``path_weight`` · the L1 of its points (:func:`path_l1_loss`).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F


def waypoint_l1_loss(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean absolute error over batch, waypoints and x/y (TransFuser's loss_wp)."""
    return torch.mean(torch.abs(predicted - target))


def path_l1_loss(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean absolute error of (B, P, 2) path points over the samples whose label is known (finite);
    zero when none is."""
    known = torch.isfinite(target).all(dim=2).all(dim=1)
    if not known.any():
        return predicted.sum() * 0.0
    return torch.mean(torch.abs(predicted[known] - target[known]))


def temporal_guidance_loss(full: torch.Tensor, recent: torch.Tensor, past: torch.Tensor,
                           alpha: float, beta: float, detach_full: bool = True) -> torch.Tensor:
    """L_TG as read above; all inputs (B, K, 2). Zero iff the compared halves agree."""
    target = full.detach() if detach_full else full
    half = full.shape[1] // 2
    near = ((recent[:, :half] - target[:, :half]) ** 2).sum(-1).mean()
    far = ((past[:, half:] - target[:, half:]) ** 2).sum(-1).mean()
    return alpha * near + beta * far


def occupancy_loss(logits: torch.Tensor, target: torch.Tensor, pos_weight: float) -> torch.Tensor:
    """Binary cross-entropy of (B, 1, h, w) occupancy logits against a {0, 1} grid, occupied cells
    weighted ``pos_weight`` (they are a few percent of the grid), averaged over all cells."""
    return F.binary_cross_entropy_with_logits(logits, target, pos_weight=logits.new_tensor(pos_weight))


def light_loss(logits: torch.Tensor, target: torch.Tensor, weight: torch.Tensor | None = None) -> torch.Tensor:
    """Binary cross-entropy of (B,) light-hazard logits against {0, 1} labels, each sample weighted by
    ``weight`` (B,) if given (a weighted mean)."""
    if weight is None:
        return F.binary_cross_entropy_with_logits(logits, target)
    per_sample = F.binary_cross_entropy_with_logits(logits, target, reduction="none")
    return (per_sample * weight).sum() / weight.sum()
