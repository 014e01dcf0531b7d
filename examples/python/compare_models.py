"""a_L' = a_L / a_H against the roughness parameter alpha for every model of roughsphere.

A notebook-style example of the Python module (python/README.md). One contact (rho 25 mm,
E' 112 GPa, sigma 1 um, m 0.1) over six decades of load, so alpha runs from about 0.08 to 800;
each model is one array call. Run from a build tree with
    PYTHONPATH=build/python python3 examples/python/compare_models.py --out compare_models.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import roughsphere as rs  # noqa: E402

contact = dict(rho_m=25e-3, Eprime_Pa=112e9, sigma_m=1e-6, m=0.1, F_N=np.logspace(-3, 3, 40))

models = {
    "Hertz (smooth)": rs.hertz(**contact),
    "compact, Eq. 18": rs.compact(**contact),
    "compact, alternative a_L'": rs.compact(**contact, radius_correlation="alt"),
    "extended (c1 6.27 GPa, c2 -0.23)": rs.extended(**contact, c1_Pa=6.27e9, c2=-0.23),
    # u_num=False: no grid-convergence uncertainty (it costs two more solves per load)
    "full model, plastic (c1 6.27 GPa, c2 -0.23)": rs.full(**contact, c1_Pa=6.27e9, c2=-0.23, u_num=False),
    "Greenwood-Tripp (mu 5)": rs.gt(**contact, mu=5.0, u_num=False),
}

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="compare_models.png", help="PNG file to write")
args = parser.parse_args()

fig, ax = plt.subplots(figsize=(7, 4.5))
for label, r in models.items():
    usable = r.status == "converged"  # outside_validity and not_converged points are left out
    ax.loglog(r.alpha[usable], r.a_L_ratio[usable], marker="." if "full" in label else None, label=label)
ax.set_xlabel(r"roughness parameter $\alpha = \sigma \rho / a_H^2$")
ax.set_ylabel(r"$a_L' = a_L / a_H$")
ax.set_title(r"Contact radius: $\rho$ 25 mm, $E'$ 112 GPa, $\sigma$ 1 µm, $m$ 0.1")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print(f"wrote {args.out}: {len(models)} models")
