"""Type stubs of the extension module ``enskog`` (Rust, pyo3).

Units are the paper's (Khalil & Garzo, J. Chem. Phys. 140, 164901 (2014), Sec. IV.A): masses in m0, lengths in
sigma0, temperatures in T0, times in t0 = sigma0 sqrt(m0 / (2 T0)). Every ``err`` / ``_err`` is ONE standard
error.

A scene is None (the embedded default scene, Fig. 1 of the paper), a path (str or os.PathLike) to a TOML scene
file, or a dict with the TOML schema. Bad input raises ValueError with the CLI's message, naming the key; a
method that cannot deliver raises RuntimeError saying why.
"""

import os
from typing import Any, Dict, List, Literal, Mapping, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str
"""The version of the enskog crate."""

DEFAULT_SCENE: str
"""The TOML text of the embedded default scene (Fig. 1 of the paper)."""

_source_hash: str
"""A hash of the enskog crate's sources the module was built from (the tests compare it with the checkout)."""

Scene = Union[None, str, "os.PathLike[str]", Mapping[str, Any]]
"""None (the embedded default), a path to a TOML scene file, or a dict with the TOML schema."""

Approximation = Literal["sonine", "maxwellian", "sonine-nonlinear", "sonine2", "sonine-n", "printed"]
Parameter = Literal["mass-ratio", "size-ratio", "composition", "volume-fraction", "alpha"]
FloatArray = npt.NDArray[np.float64]
Columns = Dict[str, Any]
"""A dict of columns: numpy float64 arrays (NaN for null), nested dicts of columns, or lists (strings, None)."""

def steady(scene: Scene = None, approximation: Approximation = "sonine", order: Optional[int] = None) -> Dict[str, Any]:
    """Steady state (or homogeneous cooling state without a bath): the dict of ``enskog steady --json``.

    Keys: temperature_ratio (T1/T2), chi1, chi2 (T_i/T), lambda1, lambda2 (fourth cumulants, eq. 26), a3
    (sonine2 only), xi_star, omega_star (reduced noise and drag; None without a bath), temperature (T/T0; None
    without a bath), partial_temperatures (T_i/T0), zeta1, zeta2 (reduced partial cooling rates),
    cooling_rate (zeta*), iterations, evaluations, residual, approximation.

    ``order`` is the Sonine order K of ``"sonine-n"`` (2..8, None: the default 6; the CLI's ``--order``), which
    adds ``order`` and ``sonine_coefficients`` ([[a_2..a_K], [a_2..a_K]]); an order with another approximation, a
    non-integer or an order outside 2..8 raises ValueError naming ``order``.
    """

def sweep(
    scene: Scene,
    parameter: Parameter,
    start: float,
    stop: float,
    points: int = 41,
    log: bool = False,
    approximation: Approximation = "sonine",
) -> Columns:
    """Steady state against one parameter (Figs. 3-5): ``enskog sweep --json`` as columns.

    Returns numpy float64 arrays of shape (points,): value (the parameter: m1/m2, sigma1/sigma2, phi1/phi2,
    phi or alpha), temperature_ratio (T1/T2), lambda1, lambda2, xi_star, temperature (T/T0); a3 (sonine2
    only) of shape (points, 2); NaN where the solver failed, with the reason in the list ``failure``.
    A field null at every point (e.g. xi_star without a bath) stays a list of None.
    """

def transient(
    scene: Scene = None,
    initial_temperature: float = 1.0,
    initial_chi1: float = 1.0,
    initial_lambda1: float = 0.3,
    initial_lambda2: float = 0.3,
    until: Optional[float] = None,
    samples: int = 25,
    method: Literal["radau5", "bdf", "dop853"] = "radau5",
    approximation: Literal["sonine", "maxwellian", "sonine-nonlinear", "sonine2"] = "sonine",
    rtol: float = 1e-10,
    atol: float = 1e-12,
) -> Columns:
    """Approach to the steady state (Figs. 1-2): ``enskog transient --json`` as columns.

    ``initial_temperature`` in T0, ``until`` in t0 (None: 40 e-folds of the slowest mode); sample times are
    t = 0, then log-spaced over 6 decades. Returns float64 arrays of shape (samples,): t (t0), temperature
    (T/T0), xi_star (a list of None without a bath), chi1, lambda1, lambda2; a3 (sonine2) of shape (samples, 2).
    """

def moments(
    scene: Scene,
    chi1: float,
    lambda1: float = 0.0,
    lambda2: float = 0.0,
    method: Literal["closed", "mc", "qmc", "exact"] = "closed",
    samples: int = 1048576,
    seed: int = 0,
    variant: Literal["plain", "hemisphere", "importance", "antithetic", "control", "widened"] = "antithetic",
) -> Dict[str, Any]:
    """Collision moments at (chi1 = T1/T, lambda1, lambda2): the dict of ``enskog moments --json``.

    zeta1, zeta2 (zeta_i*), Sigma1, Sigma2 (eq. 29) and the twelve Appendix ``coefficients``, each
    {value, err, dof}; method; seconds (wall time, s); warnings.
    """

def audit(only: Optional[str] = None) -> List[Dict[str, Any]]:
    """The audit of the paper: ``enskog audit --json``, one dict {id, equation, claim, proof, verdict, detail}
    per printed statement (``only``: the checks whose id or equation label contains this text)."""

def md(scene: Scene = None, **overrides: Any) -> Columns:
    """Event-driven MD of the scene's ``[md]`` table (``overrides`` set its keys, e.g. particles=500,
    duration=50.0 in t0, seed=3): the dict of ``enskog md --json`` with lists as numpy arrays; ``series`` is a
    dict of arrays over sample times (t in t0, temperature in T0, chi1, lambda1, lambda2, each with ``_err``).

    Releases the GIL; Ctrl-C raises KeyboardInterrupt after stopping the run.
    """

def dsmc(scene: Scene = None, **overrides: Any) -> Columns:
    """DSMC of the homogeneous kinetic equation (the scene's ``[dsmc]`` table or its defaults; ``overrides``
    set its keys, e.g. particles=500, duration=20.0 in t0, replicas=2, seed=3): the dict of ``enskog dsmc
    --json`` (the keys of ``md`` for the same quantities, each estimate with ``_err``), ``series`` and ``speed``
    as dicts of arrays, ``theory`` with the Sonine and Maxwellian steady states.

    Releases the GIL; Ctrl-C raises KeyboardInterrupt after stopping the run.
    """
