"""The simulation's entry points, kept here while callers move to :mod:`sim.execute` (which
runs the program the plan job wrote; see its docstring)."""
from __future__ import annotations

from sim.execute import (  # noqa: F401
    FAULT_KINDS,
    SCHEMA,
    TRACE_RATE,
    TRACE_SCHEMA,
    FaultSpec,
    SimOptions,
    SimResult,
    plan_program,
    run_simulation,
    simulate_plan,
)
from sim.execute.phases.brick import seg_distance as _seg_distance  # noqa: F401
from sim.execute.phases.brick import seg_distance_xyz as _seg_distance_xyz  # noqa: F401
