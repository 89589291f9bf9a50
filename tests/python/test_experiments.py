"""Configurations, registered controllers and their episodes through the bindings, against the
rcdpr tool's own output (the C++ results, to the last printed digit)."""
import subprocess

import numpy as np
import pytest

from rcdpr import experiments, optim, systems


def tool_summary(tool, tmp_path, *arguments):
    """simulate's summary lines ("  name   value") as printed by the tool."""
    output = subprocess.run([tool, "simulate", "--out", str(tmp_path), "--no-plot", *arguments],
                            check=True, capture_output=True, text=True).stdout
    lines = output.split("summary:\n", 1)[1].splitlines()
    return [line for line in lines if line.startswith("  ") and not line.startswith("  slider priors")]


def python_summary(episode):
    return ["  %-26s %.6g" % (name, value) for name, value in episode.metrics().named()]


@pytest.mark.parametrize("controller", ["computed-torque", "pi0", "pi1", "pi2", "pi3", "pi4"])
def test_episode_reproduces_rcdpr_simulate_seed_1(controller, experiment_config, rcdpr_tool, tmp_path):
    episode = experiments.ControllerEpisode(experiments.BuiltInControllers(), controller, experiment_config, seed=1)
    episode.Run()
    expected = tool_summary(rcdpr_tool, tmp_path, "--controller", controller, "--seed", "1")
    assert len(expected) == 12
    assert python_summary(episode) == expected


def test_episode_log_has_named_columns_as_in_log_csv(experiment_config, rcdpr_tool, tmp_path):
    episode = experiments.ControllerEpisode(experiments.BuiltInControllers(), "computed-torque", experiment_config,
                                            seed=1)
    episode.Run()
    log = episode.log()
    tool_summary(rcdpr_tool, tmp_path, "--seed", "1")
    header = (tmp_path / "log.csv").read_text().splitlines()[0].split(",")
    table = np.loadtxt(tmp_path / "log.csv", delimiter=",", skiprows=1)
    assert list(log.keys()) == header
    for index, column in enumerate(header):
        np.testing.assert_array_equal(log[column], table[:, index], err_msg=column)


def test_registry_lists_the_papers_policies():
    registry = experiments.BuiltInControllers()
    assert registry.Names()[:5] == ["pi0", "pi1", "pi2", "pi3", "pi4"]
    with pytest.raises(ValueError, match="no controller 'pi9'|'pi9'"):
        registry.Get("pi9")


def test_config_errors_name_file_line_and_field_as_the_tool_does(default_config_path, rcdpr_tool, tmp_path):
    text = open(default_config_path).read()
    assert "  mass_kg: 0.1\n" in text
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("  mass_kg: 0.1\n", "  mass_kg: -0.1\n"))
    line = text.splitlines().index("  mass_kg: 0.1") + 1
    with pytest.raises(systems.ConfigError) as error:
        systems.LoadCdprConfig(str(bad))
    assert str(error.value) == f"{bad}:{line}: field 'robot.mass_kg': expected a mass > 0 kg, got '-0.1'"
    tool = subprocess.run([rcdpr_tool, "simulate", "--config", str(bad), "--out", str(tmp_path / "out")],
                          capture_output=True, text=True)
    assert tool.returncode == 1 and str(error.value) in tool.stderr
    with pytest.raises(systems.ConfigError, match="robot.mass_kg"):
        experiments.LoadExperimentConfig(str(bad))


def test_slider_prior_solves_as_rcdpr_prior(experiment_config, rcdpr_tool):
    model = systems.CdprModel(experiment_config.cdpr.robot)
    solver = optim.SliderPriorSolver(model, experiment_config.prior)
    pose = np.array([0.3, 0.35, 0.0])
    prior = solver.SolveCold(pose)
    printed = subprocess.run([rcdpr_tool, "prior", "--pose", "0.3,0.35,0"], check=True, capture_output=True,
                             text=True).stdout.splitlines()
    assert "sliders_m       " + " ".join("%.6f" % value for value in prior.sliders_m) in printed
    assert model.CalcPoseQuality(pose, prior.sliders_m).kappa == pytest.approx(prior.kappa, abs=1e-12)
    assert prior.kappa > model.CalcPoseQuality(pose, np.zeros(4)).kappa
    assert model.SlidersWithinTravel(prior.sliders_m)


def test_robustness_study_reproduces_rcdpr_robustness(experiment_config, rcdpr_tool, tmp_path):
    """A small study run from Python gives the tool's robustness.csv, run for run (CPU time aside)."""
    study_path = tmp_path / "study.yaml"
    study_path.write_text("robustness:\n  axes:\n    - {field: mass_scale, levels: [1.0, 1.3]}\n"
                          "  scenarios:\n    - {name: late, true_robot: {measurement_delay_s: 0.005}}\n")
    registry = experiments.BuiltInControllers()
    spec = experiments.RobustnessSpec()
    spec.controllers = ["computed-torque", "pi1"]
    spec.study = experiments.ReadRobustnessStudy(str(study_path), experiment_config)
    spec.references = 2
    spec.first_seed = 3000000
    policies = experiments.ShippedPath("policies")
    result = experiments.RunRobustness(registry, experiment_config, spec, policies)
    assert [axis.name for axis in result.study.axes] == ["mass_scale", "late"]
    assert result.learned == [False, True] and result.SetsOf(0) == 1 and result.SetsOf(1) == 5
    metrics, compute_us, outcome = result.Run(0, 1, 1, 4, 1)
    assert outcome == "completed" and compute_us > 0 and metrics.rmse_mm > 0
    with pytest.raises(IndexError):
        result.Run(0, 0, 0, 1, 0)  # computed torque has one set
    verdicts = experiments.EvaluateRobustness(result)
    assert len(verdicts) == 2 * 2 * 2
    assert {v.verdict for v in verdicts} <= {"holds", "reversed", "not distinguishable", "untestable"}
    assert "axis mass_scale:" in experiments.FormatRobustnessReport(result, verdicts)

    experiments.WriteRobustnessCsv(result, str(tmp_path / "python.csv"))
    subprocess.run([rcdpr_tool, "robustness", "--study", str(study_path), "--only", "computed-torque,pi1",
                    "--trajectories", "2", "--out", str(tmp_path / "tool"), "--no-plot"], check=True,
                   capture_output=True)
    ours = [line.rsplit(",", 1)[0] for line in (tmp_path / "python.csv").read_text().splitlines()]
    tools = [line.rsplit(",", 1)[0] for line in (tmp_path / "tool" / "robustness.csv").read_text().splitlines()]
    assert len(ours) == 1 + 4 * 2 * (1 + 5)  # (2 + 2 levels) x 2 references x (1 + 5 sets)
    assert ours == tools
