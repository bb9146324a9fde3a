"""A random agent on the figure-1 gridworld, one frame rendered to PNG (satsim.write_png).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_agent_frame.py [out.png]
"""

import pathlib
import sys

import satsim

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
satsim.write_png(out, frame)
env.close()
print(f"wrote {out} ({frame.shape[1]}x{frame.shape[0]})")
