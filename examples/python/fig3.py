"""The theory lines of Fig. 3 of Khalil & Garzo (J. Chem. Phys. 140, 164901 (2014)) from Python.

Case I of Sec. IV.C: T1/T2, lambda1 and lambda2 against the mass ratio m1/m2 (1 to 10) at sigma1 = sigma2 and
phi1 = phi2, for alpha = 0.8 and 0.9 at the solid fractions phi = 0.00785, 0.1 and 0.2, with the bath of
eq. (35) (gamma_b = 0.1, xi_b^2 = 0.2, beta = 1, lambda = 2). The diameters are those of `enskog reproduce`:
sigma = 0.01 sigma0 in the dilute case, sigma0 at phi = 0.1 and 0.2 (the paper does not give them; the reduced
bath parameters depend on them through n sigma^(d-1)).

    pip install ./python matplotlib
    python examples/python/fig3.py [OUT.png]

writes the figure to OUT.png (default: a file in the temporary directory) and prints its path.
"""

import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import enskog  # noqa: E402

VOLUME_FRACTIONS = [0.00785, 0.1, 0.2]
ALPHAS = [0.8, 0.9]
POINTS = 41


def scene(phi: float, alpha: float) -> dict:
    """The Fig. 3 scene at solid fraction phi and restitution alpha (m1 is set by the sweep)."""
    sigma = 0.01 if phi < 0.05 else 1.0
    species = {"mass": 1.0, "diameter": sigma, "volume_share": 0.5}
    return {
        "dimension": 3,
        "volume_fraction": phi,
        "species": [dict(species), dict(species)],
        "restitution": {"alpha": alpha},
        "bath": {"gamma_b": 0.1, "xi_b2": 0.2, "beta": 1.0, "lambda": 2.0},
        "contact": {"model": "bmcsl"},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    default = os.path.join(tempfile.gettempdir(), "enskog-fig3.png")
    parser.add_argument("out", nargs="?", default=default, help=f"PNG file to write (default {default})")
    out = parser.parse_args().out

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True)
    panels = [("temperature_ratio", "$T_1/T_2$"), ("lambda1", r"$\lambda_1$"), ("lambda2", r"$\lambda_2$")]
    colours = dict(zip(VOLUME_FRACTIONS, ["tab:blue", "tab:orange", "tab:green"]))
    styles = dict(zip(ALPHAS, ["-", "--"]))
    for phi in VOLUME_FRACTIONS:
        for alpha in ALPHAS:
            line = enskog.sweep(scene(phi, alpha), "mass-ratio", 1.0, 10.0, POINTS)
            for ax, (key, _) in zip(axes, panels):
                ax.plot(
                    line["value"],
                    line[key],
                    styles[alpha],
                    color=colours[phi],
                    label=rf"$\phi$ = {phi}, $\alpha$ = {alpha}",
                )
    for ax, (_, label) in zip(axes, panels):
        ax.set_xlabel("$m_1/m_2$")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"Fig. 3 theory lines (first Sonine), enskog {enskog.__version__}")
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
