"""A rollout of a shipped policy from Python, drawn with matplotlib: any registered controller
(default pi3, the shipped dA_tau on the Ipopt slider priors) on the reference of a seed, exactly
as `rcdpr simulate --controller NAME --seed N` runs it; the figure shows the desired and actual
path, the position error, the tensions and the sliders from the log's named columns.
Usage: rollout_policy.py [controller] [seed] [out.png]   (needs python3-matplotlib)"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rcdpr import experiments  # noqa: E402


def main(controller, seed, png):
    config = experiments.LoadExperimentConfig(experiments.ShippedPath("config/default.yaml"))
    episode = experiments.ControllerEpisode(experiments.BuiltInControllers(), controller, config, seed=seed)
    episode.Run()
    log = episode.log()
    metrics = episode.metrics()
    t = log["time"]
    error_mm = 1e3 * np.hypot(log["x"] - log["x_d"], log["y"] - log["y_d"])
    figure, axes = plt.subplots(2, 2, figsize=(11, 8))
    path = axes[0, 0]
    path.plot(log["x_d"], log["y_d"], "k--", label="desired")
    path.plot(log["x"], log["y"], "C0", label="actual")
    path.set_aspect("equal")
    path.set(xlabel="x (m)", ylabel="y (m)", title=f"{controller}, seed {seed}: {metrics.rmse_mm:.3g} mm RMSE")
    path.legend()
    axes[0, 1].plot(t, error_mm)
    axes[0, 1].set(xlabel="t (s)", ylabel="position error (mm)")
    for i in range(1, 5):
        axes[1, 0].plot(t, log[f"tau{i}"], label=f"tau{i}")
        axes[1, 1].plot(t, log[f"ls{i}"], label=f"ls{i}")
    axes[1, 0].set(xlabel="t (s)", ylabel="tension (N)")
    axes[1, 1].set(xlabel="t (s)", ylabel="slider (m)")
    axes[1, 0].legend()
    axes[1, 1].legend()
    figure.tight_layout()
    figure.savefig(png, dpi=100)
    for name, value in metrics.named():
        print(f"  {name:26s} {value:.6g}")
    print(f"wrote {png}")


if __name__ == "__main__":
    arguments = sys.argv[1:]
    main(arguments[0] if arguments else "pi3", int(arguments[1]) if len(arguments) > 1 else 1,
         arguments[2] if len(arguments) > 2 else "rollout.png")
