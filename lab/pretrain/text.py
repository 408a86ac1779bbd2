"""The word-level tokenizer of the SigLIP text tower (no torch import).

The captions are built from a closed vocabulary (``lab.pretrain.captions.WORDS``), so one id per word is exact:
ids ``0, 1, 2`` are ``<pad>``, ``<unk>``, ``<eos>``, then the caption words in order. Text is lower-cased and
split on spaces and commas; every sequence ends with ``<eos>`` and is padded with ``<pad>`` to ``max_length``
(the text tower's ``max_position_embeddings``); a longer one is cut, keeping its ``<eos>``. The attention mask
marks the words and ``<eos>``: ``SiglipTextModel`` pools the last position, a padding query that attends to
them. Saved as JSON (``tokenizer.json``) beside the text tower.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np

PAD, UNK, EOS = "<pad>", "<unk>", "<eos>"
SPECIALS = (PAD, UNK, EOS)
TOKENIZER_FILE = "tokenizer.json"
_SPLIT = re.compile(r"[ ,]+")


class WordTokenizer:
    """Captions <-> padded id arrays (module docstring).

    Args:
        words: the vocabulary after the special tokens (default: every caption word).
        max_length: padded length, ``<eos>`` included.
    """

    def __init__(self, words: Sequence[str] | None = None, max_length: int = 40) -> None:
        if words is None:
            from lab.pretrain.captions import WORDS

            words = WORDS
        words = [w.lower() for w in words]
        if len(set(words)) != len(words) or set(words) & set(SPECIALS):
            raise ValueError("tokenizer words must be unique and not special tokens")
        if max_length < 1:
            raise ValueError(f"max_length must be >= 1, got {max_length}")
        self.vocab: list[str] = [*SPECIALS, *words]
        self.index = {w: i for i, w in enumerate(self.vocab)}
        self.max_length = max_length

    pad_id, unk_id, eos_id = 0, 1, 2

    @property
    def vocab_size(self) -> int:
        return len(self.vocab)

    @staticmethod
    def split(text: str) -> list[str]:
        """The words of ``text``: lower-cased, split on spaces and commas."""
        return [w for w in _SPLIT.split(text.lower().strip()) if w]

    def encode(self, text: str) -> list[int]:
        """Ids of ``text``'s words then ``<eos>`` (unpadded; at most ``max_length``)."""
        ids = [self.index.get(w, self.unk_id) for w in self.split(text)]
        return [*ids[: self.max_length - 1], self.eos_id]

    def decode(self, ids: Sequence[int]) -> str:
        """The words of ``ids`` up to the first ``<eos>``, padding skipped, joined by spaces."""
        out = []
        for i in ids:
            i = int(i)
            if i == self.eos_id:
                break
            if i != self.pad_id:
                out.append(self.vocab[i] if 0 <= i < len(self.vocab) else UNK)
        return " ".join(out)

    def __call__(self, texts: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """``(ids, attention_mask)``, int64 ``(len(texts), max_length)`` each, padded with ``<pad>`` / 0."""
        ids = np.full((len(texts), self.max_length), self.pad_id, dtype=np.int64)
        mask = np.zeros((len(texts), self.max_length), dtype=np.int64)
        for row, text in enumerate(texts):
            seq = self.encode(text)
            ids[row, : len(seq)] = seq
            mask[row, : len(seq)] = 1
        return ids, mask

    def text_config(self) -> dict[str, int | None]:
        """The ``SiglipTextConfig`` fields the tokenizer fixes."""
        return {
            "vocab_size": self.vocab_size,
            "pad_token_id": self.pad_id,
            "eos_token_id": self.eos_id,
            "bos_token_id": None,
            "max_position_embeddings": self.max_length,
        }

    def to_json(self) -> dict:
        return {
            "type": "word",
            "lowercase": True,
            "split": _SPLIT.pattern,
            "specials": list(SPECIALS),
            "pad": self.pad_id,
            "unk": self.unk_id,
            "eos": self.eos_id,
            "vocab": self.vocab,
            "max_length": self.max_length,
            "padding": "max_length",
            "attention_mask": True,
        }

    def save(self, directory: str | Path) -> Path:
        """Write ``directory/tokenizer.json``."""
        path = Path(directory) / TOKENIZER_FILE
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_json(), indent=1) + "\n")
        return path

    @classmethod
    def load(cls, path: str | Path) -> WordTokenizer:
        """Read a ``tokenizer.json`` (or the directory holding one)."""
        path = Path(path)
        if path.is_dir():
            path = path / TOKENIZER_FILE
        data = json.loads(path.read_text())
        if data.get("type") != "word" or data["vocab"][: len(SPECIALS)] != list(SPECIALS):
            raise ValueError(f"{path}: not a word tokenizer of lab.pretrain.text")
        return cls(data["vocab"][len(SPECIALS) :], int(data["max_length"]))


def swap_sides(text: str) -> str:
    """``text`` with ``left`` and ``right`` exchanged: the caption of the horizontally flipped view."""
    return re.sub(r"\b(left|right)\b", lambda m: "right" if m.group(1) == "left" else "left", text)
