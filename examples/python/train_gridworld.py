"""Train a satisficing learner on the figure-1 gridworld and print its test path length.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_gridworld.py [scenario.toml]
"""

import pathlib
import sys

import satsim

root = pathlib.Path(__file__).resolve().parents[2]
scenario = sys.argv[1] if len(sys.argv) > 1 else root / "scenarios" / "gridworld" / "figure1.toml"

env = satsim.GridWorldEnv(scenario)
agent = satsim.SatisficingLearner(env.observation_space.n, env.action_space.n, seed=1)
for epoch in range(3000):
    agent.begin_epoch(epoch)  # the learning rate and tremble schedules
    state, _ = env.reset()  # a uniformly drawn open cell, as satsim run's learning epochs
    while True:
        action = agent.act(state)
        next_state, reward, terminated, truncated, _ = env.step(action)
        agent.update(state, action, reward, next_state, terminated)
        state = next_state
        if terminated or truncated:
            break

# A test trial from the start cell with the test policy (uniform over the strongly satisficing set).
state, _ = env.reset(options={"start": "start"})
steps = collisions = 0
terminated = truncated = False
while not (terminated or truncated):
    state, _, terminated, truncated, info = env.step(agent.test_action(state))
    steps += 1
    collisions += info["collided"]
print(f"path length {steps} steps, {collisions} collisions, goal reached: {terminated}")
