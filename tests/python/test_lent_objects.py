"""What a callback is lent lives for the call only: the buffer it fills is an array of its own, the
context it reads expires when the call returns, and arrays read through that context are copies. A
block that keeps any of them can neither change the simulation later nor reach freed memory."""
import gc

import numpy as np
import pytest

from rcdpr import diagrams, systems


class Keeper(systems.LeafSystem):
    """y = 2 u, keeping what its calc was given when asked to."""

    def __init__(self, keep_context=False):
        systems.LeafSystem.__init__(self, "keeper")
        self.keep_context = keep_context
        self.DeclareVectorInputPort("u", 2)
        self.DeclareVectorOutputPort("y", 2, self.calc, systems.Prerequisites.Input(0))

    def calc(self, context, y):
        self.buffer = y
        self.input = self.get_input_port(0).Eval(context)
        if self.keep_context:
            self.context = context
        y[:] = 2.0 * self.input


def build(keeper):
    builder = diagrams.DiagramBuilder()
    source = builder.AddSystem(systems.ConstantVectorSource(np.array([1.0, -2.0])))
    builder.AddSystem(keeper)
    builder.Connect(source, keeper)
    builder.ExportOutput(keeper.get_output_port(0), "y")
    return builder.Build("outer")


def test_a_kept_output_buffer_cannot_change_the_cached_output():
    keeper = Keeper()
    diagram = build(keeper)
    context = diagram.CreateDefaultContext()
    np.testing.assert_array_equal(diagram.get_output_port(0).Eval(context), [2.0, -4.0])
    keeper.buffer[:] = 42.0  # was a view into the output cache: Eval then returned [42, 42]
    np.testing.assert_array_equal(diagram.get_output_port(0).Eval(context), [2.0, -4.0])


def test_what_a_block_kept_stays_usable_after_the_diagram_is_freed():
    keeper = Keeper()
    diagram = build(keeper)
    simulator = systems.Simulator(diagram)
    simulator.AdvanceTo(0.01)
    np.testing.assert_array_equal(diagram.get_output_port(0).Eval(simulator.get_context()), [2.0, -4.0])
    buffer, read = keeper.buffer, keeper.input
    del simulator, diagram, keeper
    gc.collect()
    buffer[:] = 7.0  # wrote into freed memory ("double free or corruption") when it was a view
    np.testing.assert_array_equal(buffer, [7.0, 7.0])
    np.testing.assert_array_equal(read, [1.0, -2.0])  # a copy of the input, read in the callback


def test_a_block_that_keeps_its_context_fails_naming_itself_and_the_kept_context_expires():
    keeper = Keeper(keep_context=True)
    diagram = build(keeper)
    simulator = systems.Simulator(diagram)
    simulator.AdvanceTo(0.01)
    with pytest.raises(RuntimeError, match="LeafSystem 'keeper': an output's calc kept the Context"):
        diagram.get_output_port(0).Eval(simulator.get_context())
    del simulator, diagram
    gc.collect()
    with pytest.raises(RuntimeError, match="lent to a callback and expired"):
        keeper.context.get_time()
    with pytest.raises(Exception, match="expired context"):
        keeper.get_input_port(0).FixValue(keeper.context, np.zeros(2))


def test_a_monitor_that_keeps_a_subcontext_fails_and_the_subcontext_expires():
    diagram = build(Keeper())
    simulator = systems.Simulator(diagram)
    kept = []

    def monitor(context):
        kept.append(context.get_subcontext(1))

    simulator.set_monitor(monitor)
    with pytest.raises(RuntimeError, match="the simulator's monitor kept the Context"):
        simulator.Initialize()
    simulator.set_monitor(None)
    with pytest.raises(RuntimeError, match="expired"):
        kept[0].get_time()


def test_callbacks_that_keep_nothing_see_views_of_contexts_python_owns():
    keeper = Keeper()
    diagram = build(keeper)
    context = diagram.CreateDefaultContext()
    times = []
    simulator = systems.Simulator(diagram)
    simulator.set_monitor(lambda c: times.append(c.get_time()))
    simulator.AdvanceTo(0.02)
    assert times[0] == 0.0 and times[-1] == pytest.approx(0.02)
    state_view = context.get_subcontext(1)  # Python's own context: a view that lives with it
    assert state_view.get_system().get_name() == "keeper"
    np.testing.assert_array_equal(diagram.get_output_port(0).Eval(context), [2.0, -4.0])
