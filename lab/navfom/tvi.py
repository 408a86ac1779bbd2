"""Temporal-viewpoint indicator (TVI) tokens (paper, Method: TVI Tokens).

One TVI token precedes each frame's visual tokens::

    navigation:  E_base + P_time(TimePE(t)) + P_angle(AnglePE(phi))
    video QA:    E_base + P_time(TimePE(t))
    image QA:    E_base

``t`` is the frame's time index (a float: BATS keeps irregularly spaced frames, so gaps are not one step);
``phi`` the camera azimuth [rad] on the body (0 forward, counter-clockwise positive).

Frequencies. TimePE is Vaswani's encoding (``sin / cos(t * w_k)``, ``w_k = 10000 ** (-2k / d)``): the fastest
component advances 1 rad per frame, the slowest has a period of ~63 000 frames, so every time index of an
episode (integer or not) maps to a distinct code. AnglePE encodes ``c = cos(phi)`` and ``s = sin(phi)``
separately, each with ``sin / cos(v * w_k)`` on a geometric ladder ``w_k`` from 0.9 rad down to 0.045 rad. The
inputs lie in [-1, 1], so a difference is at most 2 and the largest phase gap is 1.8 rad < pi: no component
wraps around. The top frequency 0.9 is the largest for which each component's code distance to ``phi = 0``
grows strictly with the separation ``|phi|`` on [0, pi] (needs ``sin(2 w) > w``, i.e. ``w < 0.947``); so
``d(0, eps) < d(0, pi)`` holds already at the PE level, and elsewhere the distance follows the chord between
the two viewing directions to second order. Vaswani's ``1 / 10000`` ladder would spend nearly all components
on frequencies too slow to move on [-1, 1]; faster ones would alias. Going through ``(cos, sin)`` makes
``phi`` and ``phi + 2 pi`` identical by construction.
"""

from __future__ import annotations

from typing import Literal

import torch
from torch import nn

Kind = Literal["nav", "video", "image"]


def sinusoidal(x: torch.Tensor, freqs: torch.Tensor) -> torch.Tensor:
    """``(...,)`` values -> ``(..., 2 * len(freqs))`` codes ``[sin(x w_0), cos(x w_0), sin(x w_1), ...]``."""
    ang = x.unsqueeze(-1) * freqs
    return torch.stack([ang.sin(), ang.cos()], dim=-1).flatten(-2)


def time_freqs(dim: int, base: float = 10000.0) -> torch.Tensor:
    """Vaswani's ``dim / 2`` frequencies [rad / frame]: ``base ** (-2k / dim)``."""
    return base ** (-torch.arange(0, dim, 2, dtype=torch.float64) / dim)


def angle_freqs(dim: int, w_max: float = 0.9, ratio: float = 20.0) -> torch.Tensor:
    """``dim / 4`` frequencies per component for values in [-1, 1]: geometric from ``w_max`` to ``w_max / ratio``."""
    n = dim // 4
    return w_max * ratio ** (-torch.arange(n, dtype=torch.float64) / max(n - 1, 1))


def time_pe(t: torch.Tensor, dim: int) -> torch.Tensor:
    """TimePE: ``(...,)`` frame times -> ``(..., dim)``."""
    return sinusoidal(t.double(), time_freqs(dim).to(t.device)).float()


def angle_pe(phi: torch.Tensor, dim: int) -> torch.Tensor:
    """AnglePE: ``(...,)`` azimuths [rad] -> ``(..., dim)``, ``[PE(cos phi), PE(sin phi)]`` each ``dim / 2`` wide."""
    phi = phi.double()
    w = angle_freqs(dim).to(phi.device)
    return torch.cat([sinusoidal(phi.cos(), w), sinusoidal(phi.sin(), w)], dim=-1).float()


def mlp2(d_in: int, d_out: int) -> nn.Sequential:
    """The LLaVA-style two-layer projector: Linear - GELU - Linear."""
    return nn.Sequential(nn.Linear(d_in, d_out), nn.GELU(), nn.Linear(d_out, d_out))


class TVI(nn.Module):
    """Builds TVI tokens of width ``hidden`` (the LLM's C).

    Args:
        hidden: token width C.
        time_dim: TimePE width (even).
        angle_dim: AnglePE width (multiple of 4).
    """

    def __init__(self, hidden: int, time_dim: int, angle_dim: int) -> None:
        super().__init__()
        self.time_dim, self.angle_dim = time_dim, angle_dim
        self.e_base = nn.Parameter(torch.randn(hidden) * 0.02)  # same scale as the LLM's word embeddings
        self.p_time = mlp2(time_dim, hidden)
        self.p_angle = mlp2(angle_dim, hidden)

    def forward(self, t: torch.Tensor | None = None, phi: torch.Tensor | None = None) -> torch.Tensor:
        """TVI tokens for ``n`` frames.

        Args:
            t: ``(n,)`` frame times, or None (image QA: no time term).
            phi: ``(n,)`` azimuths [rad], or None (video / image QA: no angle term).

        Returns:
            ``(n, hidden)`` tokens; ``(1, hidden)`` (just ``E_base``) when both are None.
        """
        n = t.shape[0] if t is not None else (phi.shape[0] if phi is not None else 1)
        out = self.e_base.expand(n, -1)
        dtype = self.e_base.dtype
        if t is not None:
            out = out + self.p_time(time_pe(t, self.time_dim).to(dtype))
        if phi is not None:
            out = out + self.p_angle(angle_pe(phi, self.angle_dim).to(dtype))
        return out

    def tokens(self, kind: Kind, t: list[float], phi: list[float]) -> torch.Tensor:
        """``(len(t), hidden)`` tokens of one kind: nav uses t and phi, video t only, image neither."""
        dev = self.e_base.device
        tt = torch.tensor(t, dtype=torch.float64, device=dev)
        if kind == "nav":
            return self(tt, torch.tensor(phi, dtype=torch.float64, device=dev))
        if kind == "video":
            return self(tt, None)
        if kind == "image":
            return self.e_base.expand(len(t), -1)
        raise ValueError(f"TVI kind must be 'nav', 'video' or 'image', got {kind!r}")
