"""Lifetimes across the language boundary: what Python holds keeps its owners alive, and a diagram
Python drops is freed (checked with weak references after a garbage collection)."""
import gc
import weakref

import numpy as np
import pytest

from rcdpr import diagrams, systems


class Doubler(systems.LeafSystem):
    """y = 2 u, written in Python."""

    def __init__(self):
        systems.LeafSystem.__init__(self, "doubler")
        self.DeclareVectorInputPort("u", 2)
        self.DeclareVectorOutputPort("y", 2, self.calc, systems.Prerequisites.Input(0))

    def calc(self, context, y):
        y[:] = 2.0 * self.get_input_port(0).Eval(context)


def build():
    builder = diagrams.DiagramBuilder()
    source = builder.AddSystem(systems.ConstantVectorSource(np.array([1.0, -2.0])))
    doubler = builder.AddSystem(Doubler())
    builder.Connect(source, doubler)
    builder.ExportOutput(doubler.get_output_port(0), "y")
    return builder, builder.Build("outer"), source, doubler


def test_systems_and_ports_outlive_the_python_builder_and_diagram():
    builder, diagram, source, doubler = build()
    port = doubler.get_output_port(0)
    del builder, diagram
    gc.collect()
    # The C++ systems are the diagram's; the Python objects keep it alive.
    assert port.get_name() == "y" and source.get_name() == "constant"
    diagram = doubler._rcdpr_owner
    context = diagram.CreateDefaultContext()
    np.testing.assert_array_equal(diagram.get_output_port(0).Eval(context), [2.0, -4.0])


def test_a_context_keeps_its_diagram_alive():
    builder, diagram, source, doubler = build()
    context = diagram.CreateDefaultContext()
    output = diagram.get_output_port(0)
    del builder, diagram, source, doubler
    gc.collect()
    np.testing.assert_array_equal(output.Eval(context), [2.0, -4.0])


def test_dropped_diagrams_are_freed_with_their_python_blocks():
    builder, diagram, source, doubler = build()
    simulator = systems.Simulator(diagram)
    simulator.AdvanceTo(0.1)
    watched = [weakref.ref(x) for x in (builder, diagram, source, doubler, simulator)]
    del builder, diagram, source, doubler, simulator
    gc.collect()
    assert all(ref() is None for ref in watched)


def test_nested_diagrams_keep_the_python_block_alive():
    inner_builder, inner, source, doubler = build()
    doubler_ref = weakref.ref(doubler)
    del inner_builder, source, doubler
    outer_builder = diagrams.DiagramBuilder()
    outer_builder.AddSystem(inner)
    log = outer_builder.AddSystem(systems.VectorLogSink(2))
    outer_builder.Connect(inner, log)
    outer = outer_builder.Build("top")
    del inner, outer_builder
    gc.collect()
    assert doubler_ref() is not None  # the C++ doubler needs its Python object for its callback
    simulator = systems.Simulator(outer)
    simulator.AdvanceTo(0.01)
    logged = log.GetLog(outer.GetSubsystemContext(log, simulator.get_context()))
    np.testing.assert_array_equal(logged.data()[:, -1], [2.0, -4.0])
    del simulator, outer, log, logged
    gc.collect()
    assert doubler_ref() is None


class Stray(systems.LeafSystem):
    """A tension block with an input that is no signal of the closed loop."""

    def __init__(self):
        systems.LeafSystem.__init__(self, "stray")
        self.DeclareVectorInputPort("no_such_signal", 3)
        self.DeclareVectorOutputPort("tension_command", 4, self.calc, systems.Prerequisites.Nothing())

    def calc(self, context, y):
        y[:] = 1.0


def test_an_owner_that_refuses_its_blocks_leaves_them_to_python(experiment_config):
    slider, tension = systems.ConstantVectorSource(np.zeros(4)), Stray()
    with pytest.raises(ValueError, match="no_such_signal"):
        diagrams.ClosedLoop(experiment_config.cdpr, slider=slider, tension=tension)
    context = tension.CreateDefaultContext()  # still Python's, whole
    np.testing.assert_array_equal(tension.get_output_port(0).Eval(context), np.ones(4))
    builder = diagrams.DiagramBuilder()
    builder.AddSystem(slider)
    builder.AddSystem(tension)
    builder.Build()
    with pytest.raises(RuntimeError, match="already built"):
        builder.AddSystem(systems.Gain(1.0, 1))
