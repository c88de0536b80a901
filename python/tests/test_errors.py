"""Bad input: ValueError with the CLI's message (naming the key); TypeError for a scene of the wrong type."""

import copy

import numpy as np
import pytest

import enskog
from conftest import DSMC_TABLE, FIG1, MD_TABLE, physics, table, to_toml


def core(message: str) -> str:
    """The part of a message that does not depend on the TOML text: the last line (a TOML error ends with the
    reason, after the line and column and a snippet of the text)."""
    return message.rstrip().splitlines()[-1]


def edited(edit) -> dict:
    scene = copy.deepcopy(FIG1)
    edit(scene)
    return scene


BAD = {
    "missing key": edited(lambda s: s["species"][0].pop("mass")),
    "alpha = 1.5": edited(lambda s: s["restitution"].update(alpha=1.5)),
    "negative mass": edited(lambda s: s["species"][1].update(mass=-1.0)),
    "NaN": edited(lambda s: s["species"][0].update(mass=float("nan"))),
    "infinite diameter": edited(lambda s: s["species"][0].update(diameter=float("inf"))),
    "unknown key": edited(lambda s: s.update(temperature=1.0)),
    "unknown nested key": edited(lambda s: s["bath"].update(gamma=0.1)),
    "wrong type": edited(lambda s: s.update(dimension="three")),
    "beyond packing": edited(lambda s: s.update(volume_fraction=0.9)),
    "missing table": edited(lambda s: s.pop("restitution")),
    "one species": edited(lambda s: s["species"].pop()),
    "mixed composition": edited(lambda s: s["species"][0].update(mole_fraction=0.5)),
}


@pytest.mark.parametrize("case", list(BAD))
def test_bad_scene_raises_the_cli_message(cli, write, case):
    scene = BAD[case]
    path = write(to_toml(scene))
    msg = cli.error("steady", path)
    assert msg.startswith("scene: ")
    # The file: the very same message.
    with pytest.raises(ValueError) as e:
        enskog.steady(path)
    assert str(e.value) == msg
    # The dict: the same message, except the TOML snippet of a schema error, written from the dict.
    with pytest.raises(ValueError) as e:
        enskog.steady(scene)
    if "TOML parse error" in msg:
        assert core(str(e.value)) == core(msg)
    else:
        assert str(e.value) == msg
    # Every function reads scenes the same way.
    for call in [
        lambda: enskog.transient(scene),
        lambda: enskog.moments(scene, 0.9),
        lambda: enskog.dsmc(scene),
        lambda: enskog.md(dict(scene, md=MD_TABLE)),
    ]:
        with pytest.raises(ValueError) as e:
            call()
        assert core(str(e.value)) == core(msg)
    # (A sweep sets its parameter before it validates the scene, e.g. m1 = x m2: its errors are tested apart.)


def test_messages_name_the_key():
    cases = {
        "alpha = 1.5": "scene: `restitution.alpha` must lie in (0, 1], got 1.5",
        "negative mass": "scene: `species[2].mass` must be positive, got -1",
        "NaN": "scene: `species[1].mass` must be a finite number, got NaN",
    }
    for case, msg in cases.items():
        with pytest.raises(ValueError) as e:
            enskog.steady(BAD[case])
        assert str(e.value) == msg
    with pytest.raises(ValueError, match="missing field `mass`"):
        enskog.steady(BAD["missing key"])
    with pytest.raises(ValueError, match="unknown field `temperature`"):
        enskog.steady(BAD["unknown key"])


def test_unreadable_file(cli, tmp_path):
    path = tmp_path / "nowhere.toml"
    msg = cli.error("steady", path)
    with pytest.raises(ValueError) as e:
        enskog.steady(path)
    assert str(e.value) == msg and str(path) in msg


@pytest.mark.parametrize("method, table_name, keys", [("dsmc", "dsmc", DSMC_TABLE), ("md", "md", MD_TABLE)])
def test_unknown_override_key_is_named_as_in_a_file(cli, write, method, table_name, keys):
    base = physics("md-quick") + table(table_name, keys)
    msg = cli.error(method, write(base + "speed = 1.0\n"))
    assert "unknown field `speed`" in msg
    with pytest.raises(ValueError) as e:
        getattr(enskog, method)(write(base, "ok.toml"), speed=1.0)
    assert core(str(e.value)) == core(msg)
    # A value out of range names `TABLE.KEY`, word for word.
    msg = cli.error(method, write(base.replace("particles = ", "particles = 1#"), "one.toml"))
    with pytest.raises(ValueError) as e:
        getattr(enskog, method)(write(base, "ok.toml"), particles=1)
    assert str(e.value) == msg and f"`{table_name}.particles`" in msg


def test_md_needs_its_table(cli, write):
    path = write(physics("md-quick"))
    msg = cli.error("md", path)
    with pytest.raises(ValueError) as e:
        enskog.md(path)
    assert str(e.value) == msg and "[md]" in msg


def test_scene_types():
    for bad in [42, 1.5, ["fig1.toml"], b"\xff\xfe"]:
        with pytest.raises((TypeError, ValueError)):
            enskog.steady(bad)
    with pytest.raises(TypeError, match="scene must be None"):
        enskog.steady(42)
    with pytest.raises(ValueError, match="keys must be strings"):
        enskog.steady({1: 2})
    with pytest.raises(ValueError, match="`bath.gamma_b`"):
        enskog.steady(edited(lambda s: s["bath"].update(gamma_b={1, 2})))
    # None drops a key (TOML has no null): no bath is the homogeneous cooling state.
    assert enskog.steady(dict(FIG1, bath=None))["temperature"] is None
    # numpy scalars are numbers.
    scene = edited(lambda s: s.update(dimension=np.int64(3), volume_fraction=np.float32(0.00785)))
    assert enskog.steady(scene)["temperature_ratio"] > 0
    # Integers where the schema has floats, as in a TOML file.
    assert enskog.steady(edited(lambda s: s["species"][0].update(mass=10))) == enskog.steady()


def test_unknown_words():
    with pytest.raises(ValueError, match="unknown approximation `best`"):
        enskog.steady(approximation="best")
    with pytest.raises(ValueError, match="unknown method `euler`"):
        enskog.transient(method="euler")
    with pytest.raises(ValueError, match="`approximation`"):
        enskog.transient(approximation="printed")


def test_model_warnings_are_python_warnings(cli, write):
    """The CLI's stderr warnings (a volume fraction past the fluid range) are UserWarnings with the same text."""
    import warnings

    dense = dict(FIG1, volume_fraction=0.52)
    p = cli.run("steady", write(to_toml(dense)), "--json")
    assert p.returncode == 0, p.stderr
    lines = [line[len("warning: ") :] for line in p.stderr.splitlines() if line.startswith("warning: ")]
    assert lines
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        enskog.steady(dense)
    assert [str(w.message) for w in caught] == lines
    assert all(issubclass(w.category, UserWarning) for w in caught)
