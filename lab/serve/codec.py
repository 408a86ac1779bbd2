"""Frames to and from compressed bytes (JPEG, lossless PNG) and base64, checking sizes before decoding.

Pillow (libjpeg-turbo) does the work. Encoding and decoding are deterministic for a given Pillow build, so a
client that round-trips a frame locally sees exactly the pixels the server decodes.
"""

from __future__ import annotations

import base64
import binascii
import io
import warnings
from typing import Literal

import numpy as np

Encoding = Literal["jpeg", "png"]
_PIL_FORMAT = {"jpeg": "JPEG", "png": "PNG"}


class ImageError(ValueError):
    """An image that cannot be decoded (bad base64, not the declared format, truncated); HTTP 400."""


class ImageTooLargeError(ValueError):
    """An image with more pixels than allowed, refused before its pixels are decoded; HTTP 413."""


def encode(rgb: np.ndarray, encoding: Encoding = "jpeg", quality: int = 90) -> bytes:
    """Compress a uint8 ``(H, W, 3)`` image.

    Args:
        rgb: the image.
        encoding: ``"jpeg"`` (lossy, 4:2:0 chroma subsampling, Pillow's default) or ``"png"`` (lossless).
        quality: JPEG quality 1..100; ignored for PNG.
    """
    from PIL import Image

    arr = np.ascontiguousarray(rgb)
    if arr.dtype != np.uint8 or arr.ndim != 3 or arr.shape[2] != 3:
        raise ValueError(f"expected a uint8 (H, W, 3) image, got {arr.dtype} {arr.shape}")
    buf = io.BytesIO()
    if encoding == "jpeg":
        Image.fromarray(arr, "RGB").save(buf, "JPEG", quality=int(quality))
    else:
        # compress_level 1: PNG's cost is zlib; level 1 is ~5x faster than the default 6 for ~10 % more bytes.
        Image.fromarray(arr, "RGB").save(buf, "PNG", compress_level=1)
    return buf.getvalue()


def decode(data: bytes, encoding: Encoding, max_pixels: int) -> np.ndarray:
    """Decompress bytes into a uint8 ``(H, W, 3)`` image.

    The header is read first: an image over ``max_pixels`` raises :class:`ImageTooLargeError` without its pixels
    ever being decompressed (a decompression bomb costs nothing). Grey or RGBA images are converted to RGB.

    Raises:
        ImageError: not a valid image of ``encoding``.
        ImageTooLargeError: more than ``max_pixels`` pixels.
    """
    from PIL import Image, UnidentifiedImageError

    try:
        with warnings.catch_warnings():  # the size is judged below against max_pixels, not Pillow's own limit
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            img = Image.open(io.BytesIO(data), formats=[_PIL_FORMAT[encoding]])
    except Image.DecompressionBombError:
        # Pillow refuses a header declaring over twice its MAX_IMAGE_PIXELS before reading any pixel
        raise ImageTooLargeError(f"image header declares more pixels than Pillow opens, over {max_pixels}") from None
    except (UnidentifiedImageError, OSError, ValueError) as exc:
        raise ImageError(f"not a valid {encoding} image ({type(exc).__name__})") from None
    w, h = img.size
    if w * h > max_pixels:
        raise ImageTooLargeError(f"{w}x{h} image has {w * h} pixels, over the limit of {max_pixels}")
    try:
        img.load()
        if img.mode != "RGB":
            img = img.convert("RGB")
        return np.asarray(img, dtype=np.uint8)
    except (OSError, ValueError, SyntaxError) as exc:  # truncated or corrupt data (SyntaxError: PIL's parser)
        raise ImageError(f"corrupt {encoding} image: {exc}") from None


def to_base64(data: bytes) -> str:
    """Standard base64 (RFC 4648, with padding) as ASCII text."""
    return base64.b64encode(data).decode("ascii")


def from_base64(text: str) -> bytes:
    """Decode standard base64, rejecting any character outside the alphabet (raises :class:`ImageError`)."""
    try:
        return base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError):
        raise ImageError("image data is not valid base64") from None


def round_trip(rgb: np.ndarray, encoding: Encoding = "jpeg", quality: int = 90) -> np.ndarray:
    """The pixels a server receives for ``rgb``: encode then decode (identity for PNG)."""
    return decode(encode(rgb, encoding, quality), encoding, max_pixels=rgb.shape[0] * rgb.shape[1])
