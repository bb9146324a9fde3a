"""A random agent on the figure-1 gridworld, one frame rendered to PNG (numpy RGB -> PNG, stdlib only).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_agent_frame.py [out.png]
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
out = sys.argv[1] if len(sys.argv) > 1 else "random_agent.png"
env = satsim.GridWorldEnv(root / "scenarios" / "gridworld" / "figure1.toml", render_mode="rgb_array")
env.action_space.seed(0)
env.reset(seed=0, options={"start": "start"})
for _ in range(20):
    _, _, terminated, truncated, _ = env.step(env.action_space.sample())
    if terminated or truncated:
        break
frame = env.render()
write_png(out, frame)
env.close()
print(f"wrote {out} ({frame.shape[1]}x{frame.shape[0]})")
