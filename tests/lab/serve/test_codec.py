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
