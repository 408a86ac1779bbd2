"""Training samples, batching and the co-training loss ``L = beta * L_nav + L_QA`` (paper, Trajectory prediction).

A batch mixes navigation and QA samples in one padded sequence batch (right padding); one LLM pass serves both:
nav rows read the hidden state at their last real position (the action token) into the planning head, QA rows
go through the LM head for next-token cross-entropy.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import torch
from torch import nn

IGNORE = -100  # label of positions that carry no next-token target (prompt, padding, nav rows)


@dataclass
class NavSample:
    """One navigation sample.

    Attributes:
        embeds: ``(L, C)`` sequence from ``NavFoM.build_nav_sequence`` (ends with the action token).
        target: ``(8, 4)`` ground-truth waypoints ``(x, y, z, yaw)`` divided by the family's ``alpha_task``.
        valid: ``(4,)`` bool, the dims the family uses (``lab.types.VALID_DIMS``).
        weight: ``(4,)`` weight of each dim's squared error (the family's ``nav_weights``); None: all 1.
    """

    embeds: torch.Tensor
    target: torch.Tensor
    valid: torch.Tensor
    weight: torch.Tensor | None = None


@dataclass
class QASample:
    """One QA sample: ``embeds`` ``(L, C)`` = prompt + answer tokens; ``labels`` ``(L,)`` long, the token id
    at each answer position and ``IGNORE`` on the prompt (HF convention: position i's label is the token *at* i,
    predicted from position i - 1)."""

    embeds: torch.Tensor
    labels: torch.Tensor


@dataclass
class Batch:
    """A padded mixed batch of B sequences of length L.

    Attributes:
        embeds: ``(B, L, C)``; attention_mask: ``(B, L)`` long, 1 on real positions (right padded).
        is_nav: ``(B,)`` bool; target: ``(B, 8, 4)`` and valid: ``(B, 4)`` (zeros / False on QA rows).
        labels: ``(B, L)`` long (``IGNORE`` on nav rows and padding).
        weight: ``(B, 4)`` per-dim weights of the nav rows' squared errors (ones elsewhere).
    """

    embeds: torch.Tensor
    attention_mask: torch.Tensor
    is_nav: torch.Tensor
    target: torch.Tensor
    valid: torch.Tensor
    labels: torch.Tensor
    weight: torch.Tensor


def collate(samples: Sequence[NavSample | QASample], num_waypoints: int = 8) -> Batch:
    """Right-pad a list of nav / QA samples into one :class:`Batch`."""
    if not samples:
        raise ValueError("collate: no samples")
    B, L = len(samples), max(s.embeds.shape[0] for s in samples)
    ref = samples[0].embeds
    embeds = ref.new_zeros(B, L, ref.shape[1])
    mask = torch.zeros(B, L, dtype=torch.long, device=ref.device)
    is_nav = torch.zeros(B, dtype=torch.bool, device=ref.device)
    target = torch.zeros(B, num_waypoints, 4, device=ref.device)
    valid = torch.zeros(B, 4, dtype=torch.bool, device=ref.device)
    weight = torch.ones(B, 4, device=ref.device)
    labels = torch.full((B, L), IGNORE, dtype=torch.long, device=ref.device)
    rows = []
    for i, s in enumerate(samples):
        n = s.embeds.shape[0]
        rows.append(nn.functional.pad(s.embeds, (0, 0, 0, L - n)))  # stack (not slice-assign) keeps each sample's graph
        mask[i, :n] = 1
        if isinstance(s, NavSample):
            is_nav[i] = True
            target[i] = s.target
            valid[i] = torch.as_tensor(s.valid, dtype=torch.bool)
            if s.weight is not None:
                weight[i] = torch.as_tensor(s.weight, dtype=weight.dtype)
        else:
            labels[i, :n] = s.labels
    embeds = torch.stack(rows)
    return Batch(embeds, mask, is_nav, target, valid, labels, weight)


def last_positions(attention_mask: torch.Tensor) -> torch.Tensor:
    """``(B, L)`` mask -> ``(B,)`` index of each row's last real position (left or right padding)."""
    L = attention_mask.shape[1]
    return L - 1 - attention_mask.flip(-1).to(torch.long).argmax(-1)


def position_ids(attention_mask: torch.Tensor) -> torch.Tensor:
    """``(B, L)`` positions 0, 1, ... counted over real tokens only, so padding on either side changes nothing."""
    return (attention_mask.long().cumsum(-1) - 1).clamp_(min=0)


def nav_mse(
    pred: torch.Tensor, target: torch.Tensor, valid_mask: torch.Tensor, weight: torch.Tensor | None = None
) -> torch.Tensor:
    """MSE over the valid dims only, each dim's squared error weighted.

    Args:
        pred, target: ``(B, M, 4)`` normalised waypoints.
        valid_mask: ``(B, 4)`` or ``(4,)`` bool.
        weight: ``(B, 4)`` or ``(4,)`` per-dim weights; None: all 1.

    Returns:
        Scalar: the weighted sum of the squared errors over every valid (sample, waypoint, dim) element divided
        by their count (with unit weights, their mean); 0 when none.
    """
    pred = pred.float()  # reduce in float32 even for a bfloat16 model
    m = valid_mask.to(pred.dtype).expand(pred.shape[0], 4).unsqueeze(1).expand_as(pred)
    sq = (pred - target.to(pred.dtype)).square() * m  # masking (not indexing) keeps invalid targets out of the graph
    if weight is not None:
        sq = sq * weight.to(pred.dtype).expand(pred.shape[0], 4).unsqueeze(1)
    return sq.sum() / m.sum().clamp(min=1.0)


def qa_ce(logits: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """Next-token cross-entropy: logits ``(B, L, V)`` at position i predict ``labels[:, i + 1]``; 0 when no target."""
    shift_logits, shift_labels = logits[:, :-1].float(), labels[:, 1:]
    if not (shift_labels != IGNORE).any():
        return shift_logits.sum() * 0.0
    return nn.functional.cross_entropy(
        shift_logits.reshape(-1, shift_logits.shape[-1]), shift_labels.reshape(-1), ignore_index=IGNORE
    )


def next_token_targets(labels: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Where next-token targets exist: ``labels`` ``(B, L)`` -> ``sel`` ``(B, L - 1)`` bool over the predicting
    positions ``0 .. L - 2`` and the ``(N,)`` target ids there. ``qa_ce`` equals CE of ``logits[:, :-1][sel]``."""
    shifted = labels[:, 1:]
    sel = shifted != IGNORE
    return sel, shifted[sel]


def total_loss(nav_loss: torch.Tensor, qa_loss: torch.Tensor, beta: float) -> torch.Tensor:
    """``L = beta * L_nav + L_QA`` (beta = 10 in the paper: the MSE of normalised waypoints is numerically small)."""
    return beta * nav_loss + qa_loss


def co_training_loss(
    hidden: torch.Tensor,
    batch: Batch,
    plan_head: Callable[[torch.Tensor], torch.Tensor],
    lm_head: Callable[[torch.Tensor], torch.Tensor],
    beta: float,
) -> dict[str, torch.Tensor]:
    """The loss of one mixed batch from the LLM's last hidden states.

    Args:
        hidden: ``(B, L, C)`` last hidden states of ``batch.embeds``.
        batch: the collated batch.
        plan_head: ``(n, C)`` action hidden states -> ``(n, M, 4)`` normalised waypoints.
        lm_head: ``(n, C)`` -> ``(n, V)`` logits.
        beta: weight of the nav loss.

    Returns:
        ``{"loss", "nav_loss", "qa_loss"}`` scalars; a term with no samples is 0 (still on the graph).
    """
    zero = hidden.sum() * 0.0
    nav_loss, qa_loss = zero, zero
    nav = batch.is_nav
    if nav.any():
        h = hidden[nav]
        last = last_positions(batch.attention_mask[nav])
        pred = plan_head(h[torch.arange(h.shape[0], device=h.device), last])
        nav_loss = nav_mse(pred, batch.target[nav], batch.valid[nav], batch.weight[nav])
    if (~nav).any():
        # LM head only where a next-token target exists: full (L x 152k) logits would not fit for 7B
        sel, targets = next_token_targets(batch.labels[~nav])
        if targets.numel():
            logits = lm_head(hidden[~nav][:, :-1][sel])
            qa_loss = nn.functional.cross_entropy(logits.float(), targets)
    return {"loss": total_loss(nav_loss, qa_loss, beta), "nav_loss": nav_loss, "qa_loss": qa_loss}
