"""The README's figure: inside step 1 of the tutorial's rope bridge, every rod's lambda per
Gauss-Seidel iteration; and in step 100, how far the iterations are from the exact answer.

    PYTHONPATH=build/python /usr/bin/python3 examples/bridge_lambda_plot.py OUT.png

The notebook rope_bridge_step1.ipynb beside it walks through the same numbers.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import tether  # noqa: E402


def main(out):
    step1 = tether.load("seed_rope_bridge").trace(steps=1)

    world = tether.load("seed_rope_bridge")
    world.step(99)
    world.update_settings(iterations=200)  # step 100 from the same state, 200 sweeps
    step100 = world.trace(steps=1)
    gap = (step100["lambda"] - step100.exact_lambda).abs().groupby(step100.iteration).max()

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
    names = list(dict.fromkeys(step1.constraint))
    for k, name in enumerate(names):
        rod = step1[step1.constraint == name]
        left.plot(rod.iteration, rod["lambda"], marker="o", markersize=3, label=name,
                  color=plt.cm.viridis(k / (len(names) - 1)))
    left.set(xlabel="iteration", ylabel="lambda (accumulated impulse)",
             title="Step 1: each rod's lambda per sweep")
    left.legend(ncol=2, fontsize=8)
    right.semilogy(gap.index, gap.values)
    right.semilogy(gap.index[:10], gap.values[:10], "o", label="the first 10 (the scene's iterations)")
    right.set(xlabel="iteration", ylabel="max |lambda - exact_lambda| over the rods",
              title="Step 100: Gauss-Seidel closing in on the exact answer")
    right.legend()
    fig.suptitle("seed_rope_bridge, Gauss-Seidel, beta 0.1, h = 1/120 s (from tether in Python)")
    fig.tight_layout()
    fig.savefig(out, dpi=80)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: bridge_lambda_plot.py OUT.png")
    main(sys.argv[1])
