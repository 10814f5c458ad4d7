"""The explorers' PNG writer: Pillow reads back exactly the pixels written."""
import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from projlib.course.png import png_bytes


def _read(data):
    return np.asarray(Image.open(io.BytesIO(data)))


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 37), st.integers(1, 41), st.sampled_from([1, 3, 4]),
       st.integers(0, 9), st.integers(0, 2**32 - 1))
def test_pillow_reads_back_the_same_pixels(height, width, channels, level, seed):
    pixels = np.random.default_rng(seed).integers(0, 256, (height, width, channels), np.uint8)
    got = _read(png_bytes(pixels, level))
    assert got.shape[:2] == (height, width)
    assert np.array_equal(got.reshape(pixels.shape), pixels)


def test_an_rgb_view_of_an_rgba_buffer_is_written_as_rgb():
    rgba = np.random.default_rng(1).integers(0, 256, (30, 50, 4), np.uint8)
    got = Image.open(io.BytesIO(png_bytes(rgba[..., :3])))
    assert got.mode == "RGB" and np.array_equal(np.asarray(got), rgba[..., :3])


def test_an_explorers_picture_decodes_to_its_drawn_pixels():
    from projlib.course import widgets as W
    explorer = W.runup_explorer()
    rgba = W.draw_figure(explorer.figure)
    assert np.array_equal(_read(explorer.image.value), rgba[..., :3])


@pytest.mark.parametrize("pixels, level, word", [
    (np.zeros((4, 4, 2), np.uint8), 1, "channels"),
    (np.zeros((4, 4, 3), np.float64), 1, "uint8"),
    (np.zeros((0, 4, 3), np.uint8), 1, "at least one row"),
    (np.zeros((4, 4, 3), np.uint8), 10, "compress_level"),
])
def test_bad_input_names_what_is_wrong(pixels, level, word):
    with pytest.raises(ValueError, match=word):
        png_bytes(pixels, level)
