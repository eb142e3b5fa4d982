"""Plots a three-axis time-synchronized trajectory: position, velocity, acceleration and
jerk over time, with the limits. Usage: plot_trajectory.py [OUT.png] (default
plot_trajectory.png). Needs the otgen module on PYTHONPATH (see README, "Python")."""
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import otgen  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "plot_trajectory.png"

inp = otgen.InputParameter(3)
inp.current = [otgen.State(0.0, 0.0, 0.0), otgen.State(0.0, -0.5, 0.0), otgen.State(1.0)]
inp.target = [otgen.State(5.0), otgen.State(-2.0, 0.0, 0.0), otgen.State(3.0, 0.2, 0.0)]
limits = otgen.Limits(vmax=1.0, vmin=-1.0, amax=0.5, amin=-0.5, jmax=1.0)
inp.limits = limits
inp.synchronization = otgen.Synchronization.Time

trajectory = otgen.Generator(0.001).calculate(inp)
times = np.linspace(0.0, trajectory.duration, 2000)
p, v, a, j = trajectory.sample(times)

fig, axes = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
rows = [(p, "position [units]", None), (v, "velocity [units/s]", (limits.vmin, limits.vmax)),
        (a, "acceleration [units/s²]", (limits.amin, limits.amax)),
        (j, "jerk [units/s³]", (-limits.jmax, limits.jmax))]
for ax, (values, label, bounds) in zip(axes, rows):
    for k in range(trajectory.dofs):
        ax.plot(times, values[:, k], label=f"axis {k}")
    if bounds:
        for bound in bounds:
            ax.axhline(bound, color="grey", linestyle="--", linewidth=0.8)
    ax.set_ylabel(label)
    ax.grid(True, alpha=0.3)
axes[0].legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
axes[-1].set_xlabel("time [s]")
fig.suptitle(f"otgen: 3 axes, time-synchronized, {trajectory.duration:.3f} s")
fig.tight_layout()
fig.savefig(out, dpi=100)
print(f"wrote {out} ({trajectory.duration:.6f} s)")
