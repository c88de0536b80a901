"""md and dsmc against the CLI on small seeded runs (replicas are seeded and thread-count independent, so the
numbers are identical), overrides, numpy shapes, the released GIL and KeyboardInterrupt."""

import json
import os
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import enskog
from conftest import DSMC_TABLE, MD_TABLE, REPO, assert_matches, physics, table


@pytest.fixture(scope="module")
def dsmc_runs(cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("dsmc")
    path = folder / "scene.toml"
    path.write_text(physics("md-quick") + table("dsmc", DSMC_TABLE))
    bare = folder / "bare.toml"
    bare.write_text(physics("md-quick"))
    return path, bare, cli.json("dsmc", path), enskog.dsmc(path)


VARYING = {"wall_seconds", "collisions_per_second"}


def test_dsmc_equals_cli(dsmc_runs):
    _, _, want, got = dsmc_runs
    assert set(got) == set(want)
    assert_matches({k: v for k, v in got.items() if k not in VARYING | {"scene"}},
                   {k: v for k, v in want.items() if k not in VARYING | {"scene"}})
    series = got["series"]
    n = len(want["series"])
    assert series["t"].shape == (n,) and series["t"].dtype == np.float64
    np.testing.assert_array_equal(series["lambda1"], [p["lambda1"] for p in want["series"]])
    np.testing.assert_array_equal(series["lambda2_err"], [p["lambda2_err"] for p in want["series"]])
    bins = got["speed"]["x"].shape[0]
    assert got["speed"]["p1"].shape == (bins,) and got["speed"]["p2_err"].shape == (bins,)
    assert got["wall_seconds"] > 0 and got["scene"].endswith("scene.toml")


def test_dsmc_and_md_share_their_keys(dsmc_runs, md_runs):
    """The same quantity has the same key in both reports (MD adds only its own: box, virial, TC, kick)."""
    md_only = {"box_length", "compressibility", "compressibility_err", "tc_events", "kick_interval"}
    assert set(md_runs[2]) - md_only <= set(dsmc_runs[3])
    assert set(md_runs[2]["series"]) <= set(dsmc_runs[3]["series"])


def test_dsmc_overrides_equal_the_table(dsmc_runs):
    _, bare, _, got = dsmc_runs
    again = enskog.dsmc(bare, **DSMC_TABLE)
    for name in ["temperature_ratio", "chi1", "temperature", "lambda1", "lambda2", "zeta1", "cooling_rate"]:
        for k in [name, f"{name}_err"]:
            assert again[k] == got[k], k
    assert again["collisions"] == got["collisions"]
    # Another seed, another trajectory.
    other = enskog.dsmc(bare, **dict(DSMC_TABLE, seed=4))
    assert other["collisions"] != got["collisions"]


def test_dsmc_from_dict_scene():
    from conftest import FIG1

    scene = dict(FIG1, species=[dict(s) for s in FIG1["species"]])
    scene["species"][0]["mass"] = 4.0
    got = enskog.dsmc(dict(scene, dsmc=dict(DSMC_TABLE, duration=5.0, replicas=1)))
    assert got["replicas"] == 1 and got["scene"] == "<dict>"
    assert 0.5 < got["temperature_ratio"] < 1.5


@pytest.fixture(scope="module")
def md_runs(cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("md")
    path = folder / "scene.toml"
    path.write_text(physics("md-quick") + table("md", MD_TABLE))
    return path, cli.json("md", path), enskog.md(path)


def test_md_equals_cli(md_runs):
    path, want, got = md_runs
    assert set(got) == set(want)
    assert_matches({k: v for k, v in got.items() if k not in VARYING}, {k: v for k, v in want.items() if k not in VARYING})
    n = len(want["series"])
    series = got["series"]
    assert series["t"].shape == (n,) and series["t"].dtype == np.float64
    assert series["lambda1"].shape == (n,) and series["lambda2_err"].shape == (n,)
    assert isinstance(got["partial_temperatures"], np.ndarray) and got["partial_temperatures"].shape == (2,)
    assert got["scene"] == str(path) and got["wall_seconds"] > 0


def test_md_overrides(md_runs, tmp_path):
    _, want, got = md_runs
    bare = tmp_path / "bare.toml"
    bare.write_text(physics("md-quick") + table("md", dict(MD_TABLE, seed=99, particles=200)))
    again = enskog.md(bare, seed=MD_TABLE["seed"], particles=MD_TABLE["particles"])
    assert again["collisions"] == got["collisions"]
    assert again["temperature_ratio"] == got["temperature_ratio"]


ONE_THREAD = (
    "import json, sys, enskog; r = getattr(enskog, sys.argv[1])(sys.argv[2]); "
    "print(json.dumps([r['temperature_ratio'], r['chi1'], r['collisions']], default=lambda a: a.tolist()))"
)


@pytest.mark.parametrize("kind", ["dsmc", "md"])
def test_numbers_do_not_depend_on_the_thread_count(kind, dsmc_runs, md_runs):
    """One rayon thread gives the numbers of the default pool, bit for bit (each replica has its own stream)."""
    path, got = (dsmc_runs[0], dsmc_runs[3]) if kind == "dsmc" else (md_runs[0], md_runs[2])
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    p = subprocess.run([sys.executable, "-c", ONE_THREAD, kind, str(path)], capture_output=True, text=True, env=env,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    want = json.loads(json.dumps([got["temperature_ratio"], got["chi1"], got["collisions"]],
                                 default=lambda a: a.tolist()))
    assert json.loads(p.stdout) == want


def test_runs_release_the_gil(tmp_path):
    """While dsmc runs on a thread, Python code keeps running on this one."""
    path = tmp_path / "scene.toml"
    # Long enough (about 2 s in a release build) that the check below does not depend on the machine's speed.
    path.write_text(physics("md-quick") + table("dsmc", dict(DSMC_TABLE, duration=5000.0, replicas=1)))
    done = {}
    worker = threading.Thread(target=lambda: done.update(r=enskog.dsmc(path)))
    start = time.perf_counter()
    worker.start()
    ticks = 0
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.perf_counter() - start
    worker.join()
    assert "r" in done
    # A run that held the GIL would leave this loop one or two turns.
    assert elapsed > 0.2 and ticks > 50, (elapsed, ticks)


INTERRUPT = textwrap.dedent(
    """
    import os, signal, sys, threading, time
    import enskog
    # A process started in the background by a non-interactive shell inherits SIGINT ignored, and Python then
    # keeps it ignored: install Python's own Ctrl-C handler, as an interactive session has it.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    kind, path = sys.argv[1], sys.argv[2]
    threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    start = time.perf_counter()
    try:
        getattr(enskog, kind)(path, duration=1e4)
    except KeyboardInterrupt:
        print("interrupted after", time.perf_counter() - start)
        sys.exit(0)
    sys.exit("the run was not interrupted")
    """
)


@pytest.mark.parametrize("kind, keys", [("dsmc", DSMC_TABLE), ("md", MD_TABLE)])
def test_ctrl_c_raises_keyboard_interrupt(tmp_path, kind, keys):
    path = tmp_path / "scene.toml"
    path.write_text(physics("md-quick") + table(kind, keys))
    start = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", INTERRUPT, kind, str(path)], capture_output=True, text=True,
                       timeout=120, cwd=REPO, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert "interrupted after" in p.stdout
    seconds = float(p.stdout.split()[-1])
    assert 0.9 < seconds < 20.0, seconds
    assert time.perf_counter() - start < 60
