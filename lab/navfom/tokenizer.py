"""Tokenizers: a tiny word-level one for the random-init preset, Qwen2's for real weights.

The tiny tokenizer is a ``tokenizers`` WordLevel model over a fixed, built-in vocabulary of navigation and QA
words (lower-cased; punctuation split off), wrapped as a transformers ``PreTrainedTokenizerFast`` so it saves
and loads with the checkpoint like any HF tokenizer. Unknown words map to ``<unk>``. The vocabulary is a
constant list, so its size (and with it the tiny LLM's ``vocab_size``) is known without building anything.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase

SPECIAL_TOKENS = ("<pad>", "<bos>", "<eos>", "<unk>", "<image>", "<act>")

_WORDS = """
go walk move turn head proceed continue stop wait follow find search locate reach approach enter exit leave
pass cross climb descend ascend fly land take off hover drive park yield merge overtake keep stay face look
left right forward backward back ahead straight around through past into onto out of to from toward towards
up down above below over under near far next beside behind front between inside outside along across until
after before then and or but the a an at on in by with your you it its is are was be this that there here
first second third last again once twice slowly quickly carefully
room kitchen bedroom bathroom living dining hallway corridor office garage stairs staircase door doorway
window wall floor ceiling table chair sofa couch bed desk shelf cabinet counter sink toilet tv television
plant lamp fridge refrigerator oven microwave picture painting rug carpet box bottle cup book laptop
person man woman child people car truck bus bicycle road street lane intersection crossing sidewalk
building tree house bridge parking lot traffic light sign tower roof field river
red green blue yellow orange purple pink black white gray grey brown silver gold dark light
big small large little tall short long wide narrow open closed round square wooden metal
zero one two three four five six seven eight nine ten meter meters metres degrees step steps
what where which who how many much color colour object objects is there any see visible count yes no
answer question image video frame describe shows showing
. , ? ! ' - :
0 1 2 3 4 5 6 7 8 9
"""


def vocabulary() -> list[str]:
    """The tiny tokenizer's vocabulary in id order: special tokens first, then unique built-in words."""
    words: list[str] = list(SPECIAL_TOKENS)
    seen = set(words)
    for w in _WORDS.split():
        if w not in seen:
            seen.add(w)
            words.append(w)
    return words


def tiny_vocab_size() -> int:
    """Number of ids of the tiny tokenizer (pure python: used by ``NavFoMConfig.preset('tiny')``)."""
    return len(vocabulary())


def build_tiny_tokenizer() -> PreTrainedTokenizerBase:
    """Build the tiny word-level tokenizer as a transformers ``PreTrainedTokenizerFast``."""
    from tokenizers import Tokenizer, decoders, normalizers, pre_tokenizers
    from tokenizers.models import WordLevel
    from transformers import PreTrainedTokenizerFast

    vocab = {w: i for i, w in enumerate(vocabulary())}
    tok = Tokenizer(WordLevel(vocab=vocab, unk_token="<unk>"))
    tok.normalizer = normalizers.Sequence([normalizers.NFKC(), normalizers.Lowercase()])
    # Whitespace + punctuation split, so "chair." -> "chair", "."; specials like <act> are matched first.
    tok.pre_tokenizer = pre_tokenizers.Sequence([pre_tokenizers.WhitespaceSplit(), pre_tokenizers.Punctuation()])
    tok.decoder = decoders.WordPiece(prefix="##", cleanup=True)  # joins words with spaces, tidies punctuation
    return PreTrainedTokenizerFast(
        tokenizer_object=tok,
        pad_token="<pad>",
        bos_token="<bos>",
        eos_token="<eos>",
        unk_token="<unk>",
        additional_special_tokens=["<image>", "<act>"],
    )


def load_tokenizer(path: str | Path) -> PreTrainedTokenizerBase:
    """Load a tokenizer saved with ``save_pretrained`` from a local directory (never downloads)."""
    from transformers import AutoTokenizer

    return AutoTokenizer.from_pretrained(str(path), local_files_only=True)
