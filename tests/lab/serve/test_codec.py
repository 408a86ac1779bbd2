"""The frame codec: PNG is lossless, JPEG close and deterministic, limits are checked before decoding."""

from __future__ import annotations

import numpy as np
import pytest

from lab.serve import codec


def _image(h=64, w=48, seed=0):
    return np.random.default_rng(seed).integers(0, 256, (h, w, 3), dtype=np.uint8)


def test_png_round_trip_is_exact_and_jpeg_is_close_and_repeatable():
    img = _image()
    assert np.array_equal(codec.round_trip(img, "png"), img)
    y, x = np.mgrid[0:64, 0:48]
    smooth = np.stack([2 * x + y, 3 * y, 255 - 4 * x], axis=-1).clip(0, 255).astype(np.uint8)  # camera-like
    jpeg = codec.round_trip(smooth, "jpeg", quality=90)
    assert jpeg.shape == smooth.shape and jpeg.dtype == np.uint8
    assert np.abs(jpeg.astype(int) - smooth).mean() < 3.0  # mean error under 3 grey levels at quality 90
    assert np.array_equal(codec.round_trip(smooth, "jpeg", quality=90), jpeg)  # the server sees these pixels


def test_base64_round_trip_and_garbage():
    data = codec.encode(_image(), "jpeg")
    assert codec.from_base64(codec.to_base64(data)) == data
    with pytest.raises(codec.ImageError, match="base64"):
        codec.from_base64("not*base64!")


def test_too_many_pixels_is_refused_from_the_header():
    big = codec.encode(np.zeros((3000, 3000, 3), np.uint8), "png")  # compresses to a few kB
    assert len(big) < 200_000  # a small upload
    with pytest.raises(codec.ImageTooLargeError, match="9000000 pixels"):
        codec.decode(big, "png", max_pixels=2048 * 2048)


def png_header_only(width: int, height: int) -> bytes:
    """A PNG whose header declares ``width`` x ``height`` and which holds no pixel data at all."""
    import struct
    import zlib

    def chunk(kind: bytes, body: bytes) -> bytes:
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IEND", b"")


def test_a_header_past_pillows_own_bomb_limit_is_too_large_not_a_crash():
    # 20000 x 20000 = 4e8 pixels: Pillow itself raises DecompressionBombError on open (over 2 x 89.5 Mpx)
    with pytest.raises(codec.ImageTooLargeError, match="more pixels"):
        codec.decode(png_header_only(20000, 20000), "png", max_pixels=2048 * 2048)
    # between Pillow's warning and error limits (1e8 px) the lab's own limit answers, with the count
    with pytest.raises(codec.ImageTooLargeError, match="100000000 pixels"):
        codec.decode(png_header_only(10000, 10000), "png", max_pixels=2048 * 2048)


def test_undecodable_bytes_are_image_errors():
    jpeg = codec.encode(_image(), "jpeg")
    with pytest.raises(codec.ImageError):
        codec.decode(b"hello, world", "jpeg", 10**6)
    with pytest.raises(codec.ImageError):
        codec.decode(jpeg, "png", 10**6)  # a JPEG declared as PNG
    with pytest.raises(codec.ImageError):
        codec.decode(jpeg[: len(jpeg) // 2], "jpeg", 10**6)  # truncated


def test_grey_png_becomes_rgb():
    from io import BytesIO

    from PIL import Image

    buf = BytesIO()
    Image.fromarray(np.full((10, 12), 77, np.uint8), "L").save(buf, "PNG")
    rgb = codec.decode(buf.getvalue(), "png", 10**6)
    assert rgb.shape == (10, 12, 3) and np.all(rgb == 77)
