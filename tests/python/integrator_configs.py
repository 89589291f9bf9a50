"""The integrator settings the Python tests share: RK4 at a fixed step, CVODE at tight tolerances."""
from rcdpr import systems


def rk4_config(step_s):
    config = systems.IntegratorConfig()
    config.type = systems.IntegratorType.kRungeKutta4
    config.fixed_step_s = step_s
    return config


def cvode_config():
    config = systems.IntegratorConfig()
    config.relative_tolerance, config.absolute_tolerance = 1e-10, 1e-12
    return config
