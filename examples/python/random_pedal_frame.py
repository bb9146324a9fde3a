"""A random agent on PedalEnv (the quick-start scenario's training segment), one frame of the scene
rendered to PNG (numpy RGB -> PNG, stdlib only).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_pedal_frame.py [out.png]
"""

import pathlib
import struct
import sys
import zlib

import satsim


def write_png(path, rgb):
    """An (H, W, 3) uint8 array as an 8-bit RGB PNG."""
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[y].tobytes() for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))
    pathlib.Path(path).write_bytes(png)


root = pathlib.Path(__file__).resolve().parents[2]
out = sys.argv[1] if len(sys.argv) > 1 else "random_pedal.png"
env = satsim.PedalEnv(root / "scenarios" / "following" / "default.toml", render_mode="rgb_array")
env.action_space.seed(0)
env.reset(seed=0)
for _ in range(40):
    _, _, terminated, truncated, info = env.step(env.action_space.sample())
    if truncated:
        break
    if terminated:
        env.reset()
frame = env.render()
write_png(out, frame)
env.close()
print(f"wrote {out} ({frame.shape[1]}x{frame.shape[0]}) at t = {env.segment_time_s:.2f} s, state bin {env.state_bin}")
