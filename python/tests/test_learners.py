import numpy as np
import pytest

import satsim


def test_satisficing_shape_and_defaults():
    l = satsim.SatisficingLearner(24, 4, seed=3)
    assert (l.num_states, l.num_actions, l.algorithm, l.seed) == (24, 4, "satisficing", 3)
    assert l.params["gamma"] == 0.95 and l.params["alpha"] == "paper"
    assert l.G.shape == (24, 4) and l.G.dtype == np.float64 and (l.G == 1.0).all() and (l.L == 1.0).all()
    assert l.strongly_satisficing(0) == [0, 1, 2, 3]
    assert 0 <= l.act(0) < 4 and 0 <= l.test_action(0) < 4


def test_tables_are_copies():
    l = satsim.SatisficingLearner(4, 2)
    g = l.G
    g[:] = 7
    assert (l.G == 1.0).all()
    l.set_tables(G=np.full((4, 2), 2.0), L=np.ones((4, 2)))
    assert (l.G == 2.0).all()
    with pytest.raises(ValueError, match=r"G must have shape \(4, 2\)"):
        l.set_tables(G=np.ones((3, 2)), L=np.ones((4, 2)))


def test_hand_computed_update():
    # alpha 0.5 (paper decay at epoch 0), gamma 0.5, no tremble, terminal: G <- 0.5*1 + 0.5*1 = 1; L <- 0.5*1 = 0.5
    l = satsim.SatisficingLearner(2, 2, gamma=0.5, tremble_H=0)
    l.begin_epoch(0)
    l.update(0, 1, 1.0, 1, True)
    assert l.G[0].tolist() == [1.0, 1.0] and l.L[0].tolist() == [1.0, 0.5]
    q = satsim.QLearner(2, 2, "greedy", alpha=0.5)
    q.update(0, 0, 2.0, 1, True)
    assert q.Q[0].tolist() == [1.0, 0.0] and q.greedy_action(0) == 0


def test_largest_margin_action_is_the_runners_departure_rule():
    # G = 4 3 2 1, L = 3 1 3 3: mu_A = .4 .3 .2 .1, mu_R = .3 .1 .3 .3; the strongly satisficing
    # set is {0, 1} with margins 0.1 and 0.2, so the rule always takes 1 and the uniform test rule either.
    l = satsim.SatisficingLearner(1, 4, tremble_H=0, seed=2)
    l.set_tables(G=np.array([[4.0, 3.0, 2.0, 1.0]]), L=np.array([[3.0, 1.0, 3.0, 3.0]]))
    assert l.strongly_satisficing(0) == [0, 1]
    assert {l.largest_margin_action(0) for _ in range(200)} == {1}
    assert {l.test_action(0) for _ in range(200)} == {0, 1}


def test_same_seed_same_learning():
    def train(seed):
        l = satsim.SatisficingLearner(8, 4, seed=seed)
        for t in range(50):
            l.begin_epoch(t)
            s = t % 8
            a = l.act(s)
            l.update(s, a, -1.0 if a == 1 else 0.5, (s + 1) % 8, s == 7)
        return l.G, l.L
    g1, l1 = train(5)
    g2, l2 = train(5)
    assert np.array_equal(g1, g2) and np.array_equal(l1, l2)
    assert not np.array_equal(l1, train(6)[1])


@pytest.mark.parametrize("exploration", ["softmax", "greedy", "epsilon_greedy", "boltzmann"])
def test_q_learner_explorations(exploration):
    q = satsim.QLearner(5, 3, exploration=exploration, seed=1)
    assert q.exploration == exploration and q.algorithm == exploration
    for s in range(5):
        a = q.act(s)
        q.update(s, a, 1.0, (s + 1) % 5, False)
    assert abs(q.behaviour_probabilities(0).sum() - 1) < 1e-12


def test_normalized_softmax():
    n = satsim.NormalizedSoftmaxLearner(5, 4)
    assert n.exploration == "normalized_softmax" and n.margins(0) == [0.0] * 4
    assert satsim.NormalizedSoftmaxLearner(5, 4, exploration="boltzmann").exploration == "normalized_boltzmann"


def test_bad_arguments():
    with pytest.raises(TypeError, match=r"unknown keyword argument 'gama' \(did you mean 'gamma'\?\)"):
        satsim.SatisficingLearner(4, gama=0.9)
    with pytest.raises(ValueError, match=r"SatisficingLearner: gamma: "):
        satsim.SatisficingLearner(4, gamma=1.5)
    with pytest.raises(ValueError, match="exploration must be 'softmax', 'boltzmann', 'epsilon_greedy' or 'greedy'"):
        satsim.QLearner(4, 4, "satisficing")
    with pytest.raises(ValueError, match=r"num_actions must be in \[1, 8\]"):
        satsim.SatisficingLearner(4, 9)
    with pytest.raises(ValueError, match=r"seed must be an int in \[0, 2\*\*64\)"):
        satsim.SatisficingLearner(4, seed=-3)
    l = satsim.SatisficingLearner(4)
    with pytest.raises(ValueError, match=r"act: state must be in \[0, 4\), got 4"):
        l.act(4)
    with pytest.raises(ValueError, match=r"update: action must be in \[0, 4\), got 5"):
        l.update(0, 5, 1.0, 1, False)
    with pytest.raises(ValueError, match=r"update: reward must be finite, got nan"):
        l.update(0, 0, float("nan"), 1, False)
    l.set_tables(G=np.full((4, 4), 1.7e308), L=np.ones((4, 4)))
    with pytest.raises(satsim.NumericalError, match=r"SatisficingLearner.update: table G at state 0, action 0 is inf"):
        l.update(0, 0, 1e308, 1, False)


@pytest.mark.parametrize("make", [
    lambda: satsim.SatisficingLearner(6, 3, seed=9, gamma=0.9),
    lambda: satsim.QLearner(6, 3, "epsilon_greedy", seed=9, epsilon=0.2),
    lambda: satsim.NormalizedSoftmaxLearner(6, 3, seed=9),
])
def test_save_load_round_trip(tmp_path, make):
    l = make()
    for t in range(30):
        l.begin_epoch(t)
        a = l.act(t % 6)
        l.update(t % 6, a, 1.0 if a == 0 else -1.0, (t + 1) % 6, False)
    path = tmp_path / "x.tables"
    l.save(str(path))
    back = satsim.load_learner(path)
    assert type(back) is type(l) and back.algorithm == l.algorithm and back.params == l.params
    assert back.seed == 9 and back.epochs_trained == 30
    for name in ("G", "L", "Q"):
        if hasattr(l, name):
            assert np.array_equal(getattr(back, name), getattr(l, name))
    back.save(str(tmp_path / "y.tables"))
    assert (tmp_path / "y.tables").read_bytes() == path.read_bytes()


def test_load_errors(tmp_path):
    bad = tmp_path / "bad.tables"
    bad.write_text("satsim-tables 1\nalgorithm satisficing\nstates x\n")
    with pytest.raises(satsim.InputError, match=r"bad.tables:3:8: states: "):
        satsim.load_learner(bad)
    q = tmp_path / "q.tables"
    satsim.QLearner(2, 2).save(str(q))
    with pytest.raises(ValueError, match="holds softmax tables"):
        satsim.SatisficingLearner.load(str(q))


def test_train_on_a_python_environment():
    """A learner on the user's own environment: a 5-state chain, goal at the right end."""
    agent = satsim.SatisficingLearner(5, 2, seed=1)
    for t in range(300):
        agent.begin_epoch(t)
        s = 0
        for _ in range(1000):
            a = agent.act(s)
            s2 = min(4, s + 1) if a == 1 else max(0, s - 1)
            r = 1.0 if s2 == 4 else (-1.0 if s2 == s else 0.0)
            agent.update(s, a, r, s2, s2 == 4)
            s = s2
            if s == 4:
                break
    assert all(agent.strongly_satisficing(s) == [1] for s in range(4))
