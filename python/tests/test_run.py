import subprocess

import pytest

import satsim


def test_validate_ok(source_dir):
    assert satsim.validate(source_dir / "scenarios" / "gridworld" / "figure1.toml") is None
    assert satsim.validate(source_dir / "scenarios" / "sweeps" / "bench_paper_4_2.toml") > 0


def test_validate_raises_the_cli_message(tmp_path, satsim_tool):
    bad = tmp_path / "bad.toml"
    bad.write_text('mode = "gridworld"\n[world]\nmap_text = "S.G"\nrc = 1.5\n')
    with pytest.raises(satsim.InputError) as e:
        satsim.validate(bad)
    cli = subprocess.run([satsim_tool, "validate", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    assert str(e.value) == cli.stderr.strip()
    assert (e.value.file, e.value.line, e.value.column, e.value.key) == (str(bad), 4, 6, "world.rc")
    assert str(e.value).startswith(f"{bad}:4:6: world.rc: ")


def test_unknown_key_and_bad_set(tmp_path, source_dir):
    fig = source_dir / "scenarios" / "gridworld" / "figure1.toml"
    with pytest.raises(satsim.InputError, match=r"learner.gama"):
        satsim.validate(fig, set={"learner.gama": 0.9})
    with pytest.raises(TypeError, match=r"set\['x'\]: a value must be"):
        satsim.run(fig, set={"x": object()})
    with pytest.raises(satsim.InputError, match=r"nothing.toml"):
        satsim.run(tmp_path / "nothing.toml")
    with pytest.raises(ValueError, match="threads must be an int >= 0"):
        satsim.run(fig, threads=-1)
