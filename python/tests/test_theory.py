"""steady, sweep, transient, moments, audit and the version against the CLI's JSON on the same scene."""

import re
import warnings

import numpy as np
import pytest

import enskog
from conftest import FIG1, REPO, SCENES, assert_matches, to_toml

APPROXIMATIONS = ["sonine", "maxwellian", "sonine-nonlinear", "sonine2", "printed"]
HCS = {k: v for k, v in FIG1.items() if k != "bath"}


def test_version_is_the_crates(cli):
    root = (REPO / "Cargo.toml").read_text()
    version = re.search(r'^\[package\][^\[]*?^version\s*=\s*"([^"]+)"', root, re.M | re.S).group(1)
    assert enskog.__version__ == version
    assert cli.run("--version").stdout.split() == ["enskog", version]


@pytest.mark.parametrize("approximation", APPROXIMATIONS)
def test_steady_default_scene_equals_cli(cli, approximation):
    assert enskog.steady(approximation=approximation) == cli.json("steady", "--approximation", approximation)


def test_steady_path_dict_and_pathlike(cli, write):
    path = SCENES / "md-quick.toml"
    want = cli.json("steady", path)
    assert enskog.steady(str(path)) == want
    assert enskog.steady(path) == want
    # The same scene as a dict and as the file written from it.
    assert enskog.steady(FIG1) == cli.json("steady", write(to_toml(FIG1)))
    assert enskog.steady(FIG1) == enskog.steady()
    hcs = enskog.steady(HCS)
    assert hcs == cli.json("steady", write(to_toml(HCS), "hcs.toml"))
    assert hcs["temperature"] is None and hcs["xi_star"] is None


def test_steady_order_equals_cli_and_bad_orders_name_order(cli):
    assert enskog.steady(order=None) == enskog.steady()
    for k in [2, 4, 6]:
        got = enskog.steady(approximation="sonine-n", order=k)
        assert got == cli.json("steady", "--approximation", "sonine-n", "--order", str(k))
        assert got["order"] == k and len(got["sonine_coefficients"][0]) == k - 1
    for order in [1, 9, -3, 2.5, True, "first"]:
        with pytest.raises(ValueError, match=r"order"):
            enskog.steady(approximation="sonine-n", order=order)
    with pytest.raises(ValueError, match=r"order"):
        enskog.steady(approximation="sonine", order=4)


def check_columns(got: dict, want: list, n: int):
    """A dict of columns equals a CLI list of records: float64 arrays of shape (n, ...), null as NaN."""
    assert_matches(got, want)
    for key, col in got.items():
        if isinstance(col, np.ndarray):
            assert col.dtype == np.float64 and col.shape[0] == n, key


@pytest.mark.parametrize(
    "parameter, start, stop, points, log, approximation",
    [
        ("mass-ratio", 1.0, 10.0, 7, False, "sonine"),
        ("size-ratio", 0.5, 2.0, 5, True, "sonine2"),
        ("alpha", 0.6, 1.0, 5, False, "maxwellian"),
        ("volume-fraction", 0.0, 0.3, 4, False, "sonine"),
    ],
)
def test_sweep_equals_cli(cli, parameter, start, stop, points, log, approximation):
    args = ["sweep", "--parameter", parameter, "--from", start, "--to", stop, "--points", points]
    args += ["--approximation", approximation] + (["--log"] if log else [])
    want = cli.json(*args)
    got = enskog.sweep(None, parameter, start, stop, points, log=log, approximation=approximation)
    assert len(want) == points
    check_columns(got, want, points)
    for key in ["value", "temperature_ratio", "lambda1", "lambda2"]:
        assert got[key].shape == (points,) and got[key].dtype == np.float64
    if approximation == "sonine2":
        assert got["a3"].shape == (points, 2)
    failed = [p["failure"] is not None for p in want]
    assert [f is not None for f in got["failure"]] == failed
    if parameter == "volume-fraction":
        assert failed[0] and "no collisions" in got["failure"][0] and np.isnan(got["temperature_ratio"][0])
    else:
        assert not any(failed)


def test_sweep_keyword_names_and_errors(cli):
    got = enskog.sweep(scene=FIG1, parameter="mass_ratio", start=1, stop=2, points=3)
    np.testing.assert_array_equal(got["value"], [1.0, 1.5, 2.0])
    with pytest.raises(ValueError, match="unknown parameter `mass`"):
        enskog.sweep(None, "mass", 1, 2, 3)
    with pytest.raises(ValueError, match="`points` must be >= 2, got 1"):
        enskog.sweep(None, "alpha", 0.5, 1.0, 1)
    # An invalid value is an error of the whole sweep, as in the CLI.
    msg = cli.error("sweep", "--parameter", "alpha", "--from", "0.5", "--to", "1.5", "--points", "3")
    with pytest.raises(ValueError) as e:
        enskog.sweep(None, "alpha", 0.5, 1.5, 3)
    assert str(e.value) == msg == "scene: `restitution.alpha` must lie in (0, 1], got 1.5"


@pytest.mark.parametrize(
    "kwargs, flags",
    [
        ({}, []),
        (
            {"until": 50.0, "samples": 9, "method": "bdf", "initial_chi1": 0.8, "initial_temperature": 2.0},
            ["--until", 50.0, "--samples", 9, "--method", "bdf", "--initial-chi1", 0.8, "--initial-temperature", 2.0],
        ),
        ({"approximation": "sonine2", "samples": 6}, ["--approximation", "sonine2", "--samples", 6]),
        ({"method": "dop853", "initial_lambda1": -0.1, "initial_lambda2": 0.2, "rtol": 1e-8, "atol": 1e-10},
         ["--method", "dop853", "--initial-lambda1", -0.1, "--initial-lambda2", 0.2, "--rtol", 1e-8, "--atol", 1e-10]),
    ],
)
def test_transient_equals_cli(cli, kwargs, flags):
    want = cli.json("transient", *flags)
    got = enskog.transient(**kwargs)
    n = kwargs.get("samples", 25)
    assert len(want) == n
    check_columns(got, want, n)
    assert got["t"].shape == (n,) and got["t"][0] == 0.0
    if kwargs.get("approximation") == "sonine2":
        assert got["a3"].shape == (n, 2)


def test_transient_hcs_and_errors(cli, write):
    path = write(to_toml(HCS))
    want = cli.json("transient", path, "--until", 20.0, "--samples", 5)
    got = enskog.transient(HCS, until=20.0, samples=5)
    check_columns(got, want, 5)
    assert got["xi_star"] == [None] * 5  # null at every sample: no bath
    msg = cli.error("transient", "--initial-chi1", 5.0)
    with pytest.raises(ValueError) as e:
        enskog.transient(initial_chi1=5.0)
    assert str(e.value) == msg.replace("--initial-chi1", "initial_chi1")
    assert "`initial_chi1`" in str(e.value)
    for kwargs, name in [({"samples": 1}, "samples"), ({"until": -1.0}, "until")]:
        with pytest.raises(ValueError, match=f"`{name}`"):
            enskog.transient(**kwargs)
    # No collisions: the method cannot deliver (exit 1 in the CLI, RuntimeError here).
    empty = dict(FIG1, volume_fraction=0.0)
    msg = cli.error("transient", write(to_toml(empty), "empty.toml"), "--until", 1.0, code=1)
    with pytest.raises(RuntimeError) as e:
        enskog.transient(empty, until=1.0)
    assert str(e.value) == msg


def without_seconds(record: dict) -> dict:
    return {k: v for k, v in record.items() if k != "seconds"}


@pytest.mark.parametrize(
    "kwargs",
    [
        {"chi1": 0.95},
        {"chi1": 0.9, "lambda1": 0.1, "lambda2": -0.05},
        {"chi1": 0.9, "lambda1": 0.1, "method": "mc", "samples": 8192, "seed": 5},
        {"chi1": 1.1, "lambda2": 0.05, "method": "qmc", "samples": 8192, "seed": 1, "variant": "importance"},
        {"chi1": 0.9, "lambda1": 0.02, "method": "exact"},
    ],
)
def test_moments_equals_cli(cli, kwargs):
    flags = []
    for k, v in kwargs.items():
        flags += [f"--{k}", v]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        got = enskog.moments(None, **kwargs)
    want = cli.json("moments", *flags)
    assert without_seconds(got) == without_seconds(want)
    # The CLI's stderr warnings are Python warnings.
    assert [str(w.message) for w in caught] == want["warnings"]
    assert isinstance(got["seconds"], float) and got["seconds"] >= 0.0
    assert set(got["zeta1"]) == {"value", "err", "dof"}


def test_moments_errors(cli):
    msg = cli.error("moments", "--chi1", 3.0)
    with pytest.raises(ValueError) as e:
        enskog.moments(None, 3.0)
    assert str(e.value) == msg.replace("--chi1", "chi1") and "`chi1`" in str(e.value)
    for kwargs, name in [({"method": "nope"}, "method"), ({"variant": "nope"}, "variant")]:
        with pytest.raises(ValueError, match=f"`{name}`"):
            enskog.moments(None, 0.9, **kwargs)


def test_audit_equals_cli(cli):
    got = enskog.audit()
    assert got == cli.json("audit")
    assert isinstance(got, list) and all(isinstance(o, dict) for o in got)
    assert {o["verdict"] for o in got} <= {"verified", "corrected", "inconsistent", "unverifiable"}
    only = enskog.audit(only="a11")
    assert only == cli.json("audit", "--only", "a11") and 0 < len(only) < len(got)


def test_every_function_documents_its_units():
    for name in ["steady", "sweep", "transient", "moments", "audit", "md", "dsmc"]:
        doc = getattr(enskog, name).__doc__
        assert doc and len(doc) > 200, name
    for name in ["steady", "sweep", "transient", "moments", "md", "dsmc"]:
        assert re.search(r"\bT0\b|\bt0\b|T1/T", getattr(enskog, name).__doc__), name
    assert "t0" in enskog.__doc__ and "T0" in enskog.__doc__


def test_stubs_ship_with_the_package():
    import ast
    import importlib.util

    package = importlib.util.find_spec("enskog")
    root = REPO / "python" / "enskog.pyi"
    stub_names = {n.name for n in ast.parse(root.read_text()).body if isinstance(n, ast.FunctionDef)}
    assert stub_names == {"steady", "sweep", "transient", "moments", "audit", "md", "dsmc"}
    assert set(enskog.__all__) >= stub_names | {"__version__"}
    installed = [p for p in package.submodule_search_locations or []]
    assert installed, "enskog is installed as a package with its stubs"
    folder = installed[0]
    import os

    assert os.path.exists(os.path.join(folder, "__init__.pyi"))
    assert os.path.exists(os.path.join(folder, "py.typed"))


def test_stubs_match_the_signatures():
    """Every stub function has the runtime function's parameters, in order, with the same defaults."""
    import ast
    import inspect

    tree = ast.parse((REPO / "python" / "enskog.pyi").read_text())
    for node in (n for n in tree.body if isinstance(n, ast.FunctionDef)):
        runtime = inspect.signature(getattr(enskog, node.name))
        args = node.args
        names = [a.arg for a in args.args] + ([args.kwarg.arg] if args.kwarg else [])
        assert names == list(runtime.parameters), node.name
        defaults = [ast.literal_eval(d) for d in args.defaults]
        with_default = [p for p in runtime.parameters.values() if p.default is not inspect.Parameter.empty]
        assert defaults == [p.default for p in with_default], node.name
