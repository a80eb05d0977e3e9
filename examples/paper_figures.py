#!/usr/bin/env python3
"""The paper's five maneuver figures (Section 4) in matplotlib, through the Python API.

For each maneuver, a sweep along its straight activation path with a profile at each of its
levels, then two PNG figures: the glottal shapes at the levels (both folds, x2 and -x2 against
x1 in mm) and the induced moments M_ta, M_muc, M_r (and their sum) along the branch against
the varying activation -- the figures ``vfbeam paper`` draws as SVG.

    PYTHONPATH=build/python /usr/bin/python3 examples/paper_figures.py [OUTPUT_DIR] [--elements N]

Writes OUTPUT_DIR/<id>_shapes.png and OUTPUT_DIR/<id>_moments.png (default folder
paper-figures) and prints one line per file. Exit code 1 when a sweep did not reach its end.
"""

import argparse
import os
import sys
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vfbeam  # noqa: E402
import vfbeam.plot  # noqa: E402


@dataclass
class Maneuver:
    """A straight activation path as apps/lib/src/paper.cpp defines it (paper_maneuvers)."""

    id: str
    title: str
    varying: str  # the varying quantity (axis label)
    start: dict
    end: dict
    level_start: float  # the varying quantity at λ = 0 and λ = 1
    level_end: float
    levels: tuple  # values of the varying quantity with a shape curve

    def level_of(self, lam):
        return self.level_start + lam * (self.level_end - self.level_start)

    def lambda_of(self, level):
        return (level - self.level_start) / (self.level_end - self.level_start)


def _activations(lca=0.0, ia=0.0, pca=0.0, ct=0.0, ta=0.0):
    return dict(lca=lca, ia=ia, pca=pca, ct=ct, ta=ta)


#: The five maneuvers of the paper's Section 4, as in paper_maneuvers() (apps/lib/src/paper.cpp).
MANEUVERS = (
    Maneuver("1_lca_ia", "LCA and IA rising together, other muscles inactive (the paper's Fig. 4)", "a_lca = a_ia",
             _activations(), _activations(lca=1, ia=1), 0.0, 1.0, (0.0, 0.2, 0.4, 0.6, 0.8, 1.0)),
    Maneuver("2_ta", "TA rising, other muscles inactive (the paper's Fig. 5)", "a_ta",
             _activations(), _activations(ta=1), 0.0, 1.0, (0.0, 0.2, 0.4, 0.6, 0.8, 1.0)),
    Maneuver("3_ta_hourglass", "TA rising slightly at a_lca = a_ia = 0.6 (the paper's Fig. 6)", "a_ta",
             _activations(lca=0.6, ia=0.6), _activations(lca=0.6, ia=0.6, ta=0.3), 0.0, 0.3,
             (0.0, 0.05, 0.1, 0.15, 0.2)),
    Maneuver("4_adductors", "All adductors rising to (a_lca, a_ia, a_ta) = (0.45, 0.45, 0.7) (the paper's Fig. 7)",
             "s (adductors = s * (0.45, 0.45, 0.7))", _activations(), _activations(lca=0.45, ia=0.45, ta=0.7),
             0.0, 1.0, (0.0, 0.25, 0.5, 0.75, 1.0)),
    Maneuver("5_pca", "PCA rising at (a_lca, a_ia, a_ta) = (0.45, 0.45, 0.7) (the paper's Fig. 8)", "a_pca",
             _activations(lca=0.45, ia=0.45, ta=0.7), _activations(lca=0.45, ia=0.45, pca=0.6, ta=0.7), 0.0, 0.6,
             (0.0, 0.1, 0.2, 0.3, 0.4, 0.6)),
)


def profile_at(branch, lam):
    """The branch's profile at λ (within 1e-9, as branch_point_at in C++), or None."""
    for key, result in branch.profiles.items():
        if abs(key - lam) <= 1e-9:
            return result
    return None


def figures(m, branch, folder, dpi):
    """Writes the maneuver's two PNG figures; returns their paths."""
    curves = {}
    for level in m.levels:
        result = profile_at(branch, m.lambda_of(level))
        if result is None:
            print(f"{m.id}: no profile at {m.varying} = {level:g}", file=sys.stderr)
            continue
        curves[f"{m.varying} = {level:g} ({result.pattern})"] = result
    paths = []

    fig, ax = plt.subplots(figsize=(9.0, 4.6), layout="constrained")
    vfbeam.plot.shapes(curves, ax=ax, title=m.title)
    ax.set_xlabel("x1 (mm), along the medial plane, anterior to posterior")
    ax.set_ylabel("x2 (mm), both folds")
    paths.append(os.path.join(folder, f"{m.id}_shapes.png"))
    fig.savefig(paths[-1], dpi=dpi)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8.2, 4.6), layout="constrained")
    x = m.level_of(branch.points["lambda"])
    vfbeam.plot.moments(branch, ax=ax, against=x, total=True, title="Induced moments: " + m.title)
    ax.set_xlabel(m.varying)
    ax.title.set_fontsize("medium")
    paths.append(os.path.join(folder, f"{m.id}_moments.png"))
    fig.savefig(paths[-1], dpi=dpi)
    plt.close(fig)
    return paths


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output", nargs="?", default="paper-figures", help="output folder (default: paper-figures)")
    parser.add_argument("--elements", type=int, default=100, help="beam elements (default: 100, as the paper)")
    parser.add_argument("--max-step", type=float, default=0.05, help="largest continuation step in λ (default: 0.05)")
    parser.add_argument("--dpi", type=int, default=150, help="PNG resolution (default: 150)")
    args = parser.parse_args(argv)

    os.makedirs(args.output, exist_ok=True)
    all_finished = True
    for m in MANEUVERS:
        branch = vfbeam.sweep(start=m.start, end=m.end, at=[m.lambda_of(v) for v in m.levels],
                              max_step=args.max_step, elements=args.elements)
        if not branch.succeeded:
            all_finished = False
            print(f"{m.id}: the sweep stopped: {branch.status} ({branch.message})", file=sys.stderr)
        for path in figures(m, branch, args.output, args.dpi):
            print(path)
    return 0 if all_finished else 1


if __name__ == "__main__":
    sys.exit(main())
