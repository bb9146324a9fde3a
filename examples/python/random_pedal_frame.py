"""A random agent on PedalEnv (the quick-start scenario's training segment), one frame of the scene
rendered to PNG (satsim.write_png).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_pedal_frame.py [out.png]
"""

import pathlib
import sys

import satsim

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
satsim.write_png(out, frame)
env.close()
print(f"wrote {out} ({frame.shape[1]}x{frame.shape[0]}) at t = {env.segment_time_s:.2f} s, state bin {env.state_bin}")
