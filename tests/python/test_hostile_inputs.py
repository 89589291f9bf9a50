"""The hostile-input suite's Python rows (the command rows are tests/hostile): calls a careless or
hostile program makes, each with the error it must get, never a crash or a silent wrong value. The
rest live beside what they test: a kept buffer or context (D4, test_lent_objects.py), a seed that
is no integer and a NaN action (D13, D14, test_environment.py)."""
import numpy as np
import pytest

from rcdpr import diagrams, systems


class Sized(systems.LeafSystem):
    """A block whose input and output sizes are given."""

    def __init__(self, input_size, output_size):
        systems.LeafSystem.__init__(self, "sized")
        self.DeclareVectorInputPort("u", input_size)
        self.DeclareVectorOutputPort("y", output_size, self.calc, systems.Prerequisites.Nothing())

    def calc(self, context, y):
        y[:] = np.arange(3.0)  # three values, whatever the size


CASES = [
    # D13: a negative size was std::bad_alloc (MemoryError).
    ("gain_of_negative_size", lambda: systems.Gain(2.0, -1), ValueError, "Gain: size must be >= 0, got -1"),
    ("hold_of_negative_size", lambda: systems.ZeroOrderHold(0.1, -2), ValueError,
     "ZeroOrderHold: size must be >= 0, got -2"),
    ("log_of_negative_reservation", lambda: systems.VectorLogSink(2, 0.0, -1), ValueError,
     "VectorLog: the samples to reserve must be >= 0, got -1"),
    ("python_port_of_negative_size", lambda: Sized(-1, 3), ValueError,
     "input port .u. of system .sized. must have size >= 0, got -1"),
    ("saturation_of_crossed_bounds", lambda: systems.Saturation(np.array([1.0]), np.array([0.0])), ValueError,
     "Saturation"),
    ("adder_of_no_inputs", lambda: systems.Adder(0, 2), ValueError, "Adder: needs at least one input, got 0"),
]


@pytest.mark.parametrize("name, make, error, message", CASES, ids=[case[0] for case in CASES])
def test_a_bad_construction_is_a_clear_error(name, make, error, message):
    with pytest.raises(error, match=message):
        make()


def test_a_calc_that_fills_the_wrong_size_fails_and_changes_nothing():
    block = Sized(1, 2)
    context = block.CreateDefaultContext()
    block.get_input_port(0).FixValue(context, np.zeros(1))
    with pytest.raises(ValueError, match="could not broadcast"):
        block.get_output_port(0).Eval(context)


def test_connecting_ports_of_different_sizes_names_both():
    builder = diagrams.DiagramBuilder()
    source = builder.AddSystem(systems.ConstantVectorSource(np.zeros(3)))
    gain = builder.AddSystem(systems.Gain(1.0, 2))
    builder.Connect(source, gain)  # the builder collects the wiring's problems; Build names them all
    with pytest.raises(RuntimeError, match=r"mismatched sizes connecting output port 'y' \(size 3\) of system "
                                           r"'constant' to input port 'u' \(size 2\) of system 'gain'"):
        builder.Build("mismatched")
