"""satsim.write_png: an (height, width, 3) uint8 array to an 8-bit RGB PNG, read back here by hand
(the stdlib's zlib and the PNG format: IHDR, then IDAT rows with the Sub filter the tool uses)."""

import struct
import zlib

import numpy as np
import pytest

import satsim


def read_png_rgb(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    at, chunks = 8, {}
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        kind = data[at + 4:at + 8]
        chunks[kind] = chunks.get(kind, b"") + data[at + 8:at + 8 + length]
        at += 12 + length
    width, height, depth, color = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
    raw = zlib.decompress(chunks[b"IDAT"])
    rows, stride = [], 1 + 3 * width
    for y in range(height):
        line = raw[y * stride:(y + 1) * stride]
        assert line[0] in (0, 1), "filter None or Sub"
        px = bytearray(line[1:])
        if line[0] == 1:  # Sub: each byte adds the byte one pixel (3 bytes) to its left
            for x in range(3, len(px)):
                px[x] = (px[x] + px[x - 3]) & 0xFF
        rows.append(list(px))
    return width, height, depth, color, rows


def test_pixels_come_back_as_written(tmp_path):
    rgb = np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255]],
                    [[10, 20, 30], [200, 100, 50], [1, 2, 3]]], dtype=np.uint8)
    out = tmp_path / "two_rows.png"
    satsim.write_png(out, rgb)
    width, height, depth, color, rows = read_png_rgb(out)
    assert (width, height, depth, color) == (3, 2, 8, 2)  # 8-bit RGB
    assert rows == [[255, 0, 0, 0, 255, 0, 0, 0, 255], [10, 20, 30, 200, 100, 50, 1, 2, 3]]


def test_the_same_array_gives_the_same_bytes(tmp_path):
    rgb = np.arange(4 * 5 * 3, dtype=np.uint8).reshape(4, 5, 3)
    satsim.write_png(tmp_path / "a.png", rgb)
    satsim.write_png(tmp_path / "b.png", rgb)
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "b.png").read_bytes()


def test_a_rendered_frame_is_written_whole(tmp_path):
    env = satsim.GridWorldEnv(map_text="SG", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    satsim.write_png(tmp_path / "frame.png", frame)
    width, height, _, _, rows = read_png_rgb(tmp_path / "frame.png")
    assert (height, width) == frame.shape[:2]
    assert rows[0] == list(frame[0].reshape(-1))
    env.close()


@pytest.mark.parametrize("shape", [(4, 4), (4, 4, 4), (0, 3, 3), (3, 0, 3)])
def test_an_array_that_is_not_rgb_is_a_value_error(tmp_path, shape):
    with pytest.raises(ValueError, match=r"\(height, width, 3\) uint8"):
        satsim.write_png(tmp_path / "bad.png", np.zeros(shape, dtype=np.uint8))
    assert not (tmp_path / "bad.png").exists()


def test_a_float_array_is_refused(tmp_path):
    with pytest.raises(TypeError):
        satsim.write_png(tmp_path / "bad.png", np.zeros((2, 2, 3), dtype=np.float64))
