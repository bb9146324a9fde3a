"""Trains the haptic pedal on PedalEnv for 15 simulated minutes as `satsim run` does (the quick-start
scenario's training segment, its learner stream and its try-every-action-first behaviour policy), then
prints the learned policy's force states (the Section 5.2 rule: no force where it is strongly
satisficing, else the satisficing action of maximal acceptability).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/train_pedal.py
"""

import pathlib

import satsim

root = pathlib.Path(__file__).resolve().parents[2]
env = satsim.PedalEnv(root / "scenarios" / "following" / "default.toml", set={"simulation.train_duration_s": 900})
rng = satsim.Rng(env.learner_seed)  # one stream for the behaviour policy and the updates, as the runner's
agent = satsim.SatisficingLearner(env.num_states, env.num_actions, seed=env.learner_seed, rng=rng,
                                  **env.learner_params)
behaviour = satsim.TryEveryActionFirst(env.num_states, env.num_actions, env.min_tries_per_action)

_, info = env.reset()
s = info["state_bin"]
decisions = rewarded = penalised = 0
while True:
    a = behaviour(agent, s)
    _, r, terminated, truncated, info = env.step(a)
    if info["complete"]:  # the decision the segment's end cuts short teaches nothing
        agent.begin_epoch(decisions)
        decisions += 1
        rewarded += info["reward"] > 0
        penalised += info["penalty"] < 0
        agent.update(s, a, r, info["state_bin"], info["collision"] or terminated)
    if truncated:
        break
    s = env.reset()[1]["state_bin"] if terminated else info["state_bin"]

policy = agent.policy(preferred=0)
force = [(st, a) for st, a in enumerate(policy) if a != 0]
print(f"trained {env.segment_time_s:g} s: {decisions} decisions, {rewarded} rewarded, {penalised} penalised")
print(f"policy force states: {len(force)} of {env.num_states}")
for st, a in force:
    print(f"  state {st:2d} (headway bin {st // 9}, iTTC bin {st % 9}): {'small' if a == 1 else 'large'} force")
