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


def estimate(got, cli, name, key=None, index=None, err_key=None):
    """A report estimate {value, err} (or a dict of arrays, at index) equals the CLI's flat key and key_err."""
    e = got[name]
    value, err = (e["value"], e["err"]) if index is None else (e["value"][index], e["err"][index])
    key = key or name
    err_key = err_key or f"{key}_err"
    assert value == cli[key], key
    assert (np.isnan(err) and cli[err_key] is None) or err == cli[err_key], key


@pytest.fixture(scope="module")
def dsmc_runs(cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("dsmc")
    path = folder / "scene.toml"
    path.write_text(physics("md-quick") + table("dsmc", DSMC_TABLE))
    bare = folder / "bare.toml"
    bare.write_text(physics("md-quick"))
    return path, bare, cli.json("dsmc", path), enskog.dsmc(path)


def test_dsmc_equals_cli(dsmc_runs):
    _, _, want, got = dsmc_runs
    for name in ["temperature_ratio", "chi1", "temperature", "cooling_rate"]:
        estimate(got, want, name)
    estimate(got, want, "collision_rate", "collision_rate_per_particle_per_t0", err_key="collision_rate_err")
    for i in range(2):
        estimate(got, want, "lambda", f"lambda{i + 1}", i)
        estimate(got, want, "sixth_cumulant", f"sixth_cumulant{i + 1}", i)
        estimate(got, want, "zeta", f"zeta{i + 1}", i)
        assert got["partial_temperatures"]["value"][i] == want["partial_temperatures"][i]
    for key in ["collisions", "candidates", "replicas", "blocks_per_replica", "steady_samples_per_replica",
                "error_method"]:
        assert got[key] == want[key], key
    np.testing.assert_array_equal(got["autocorrelation_samples"], want["autocorrelation_samples"])
    series = got["series"]
    n = len(want["series"])
    assert series["time"].shape == (n,) and series["time"].dtype == np.float64
    np.testing.assert_array_equal(series["time"], [p["t"] for p in want["series"]])
    np.testing.assert_array_equal(series["temperature"]["value"], [p["temperature"] for p in want["series"]])
    np.testing.assert_array_equal(series["chi1"]["value"], [p["chi1"] for p in want["series"]])
    assert series["lambda"]["value"].shape == (n, 2)
    np.testing.assert_array_equal(series["lambda"]["value"][:, 0], [p["lambda1"] for p in want["series"]])
    np.testing.assert_array_equal(series["lambda"]["value"][:, 1], [p["lambda2"] for p in want["series"]])
    speed = got["speed"]
    bins = speed["x"].shape[0]
    assert speed["density"]["value"].shape == (2, bins) and speed["sonine"].shape == (2, bins)
    # The theory next to it: the records of `steady` for the model with the Fokker-Planck bath of the run.
    for approximation in ["sonine", "maxwellian"]:
        th, cli_th = got["theory"][approximation], want["theory"][approximation]
        for key in ["temperature_ratio", "chi1", "lambda1", "lambda2", "temperature", "xi_star", "cooling_rate"]:
            assert th[key] == cli_th[key], (approximation, key)
    assert got["theory"]["effective_xi_b2"] == want["theory"]["effective_xi_b2"]
    assert got["wall_seconds"] > 0 and got["scene"].endswith("scene.toml")


def test_dsmc_overrides_equal_the_table(dsmc_runs):
    _, bare, _, got = dsmc_runs
    again = enskog.dsmc(bare, **DSMC_TABLE)
    for name in ["temperature_ratio", "chi1", "temperature", "lambda", "zeta", "cooling_rate"]:
        for k in ["value", "err"]:
            np.testing.assert_array_equal(np.asarray(again[name][k]), np.asarray(got[name][k]), err_msg=name)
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
    assert 0.5 < got["temperature_ratio"]["value"] < 1.5


@pytest.fixture(scope="module")
def md_runs(cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("md")
    path = folder / "scene.toml"
    path.write_text(physics("md-quick") + table("md", MD_TABLE))
    return path, cli.json("md", path), enskog.md(path)


def test_md_equals_cli(md_runs):
    path, want, got = md_runs
    varying = {"wall_seconds", "collisions_per_second"}
    assert set(got) == set(want)
    assert_matches({k: v for k, v in got.items() if k not in varying}, {k: v for k, v in want.items() if k not in varying})
    n = len(want["series"])
    series = got["series"]
    assert series["t"].shape == (n,) and series["t"].dtype == np.float64
    assert series["lambda"].shape == (n, 2) and series["lambda_err"].shape == (n, 2)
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
