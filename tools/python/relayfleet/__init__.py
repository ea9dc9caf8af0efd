"""relayfleet from Python: multi-robot pickup and delivery with handoffs between robots.

The same libraries as the ``relayfleet`` command line, called directly (docs/python.md)::

    import relayfleet as rf

    world = rf.load_world(rf.world_path("small-dense"))
    scenario = world.sample(seed=1)
    plan = rf.plan(scenario, "cvrp", time_limit=2)
    log = rf.simulate(scenario, plan)
    print(plan, log.summary, rf.check(plan, log))

Units are SI throughout: positions and distances in m, times in s, speeds in m/s.

Worlds and scenarios: load_world, world_from_dict, sample, load_scenario, Scenario.
Planning: methods, method_info, plan, load_plan, validate, bound.
Running: simulate, load_log, load_summary, check, render, render_still.
Studies: run_batch, read_results (a list of records, or a pandas DataFrame).
Files shipped with relayfleet: share_dir, world_path.

Errors are exceptions with the command line's messages: InputError (bad input; exit code 2
there) carries file, line, column and key; OutputError, RenderError and InternalError are the
rest (exit code 1). Expected outcomes are values: an infeasible plan has its status and
reason, a failed validation or check is a report, violations are events.

Planning, simulation, rendering and batches release the GIL: threads run them in parallel.
"""

from ._relayfleet import (
    __version__,
    BatchProgress,
    Bounds,
    CheckReport,
    Error,
    FolderBusyError,
    InputError,
    InternalError,
    OutputError,
    Plan,
    PlanProgress,
    RenderError,
    RenderProgress,
    Scenario,
    SimLog,
    Summary,
    Validation,
    World,
    bound,
    check,
    load_log,
    load_plan,
    load_scenario,
    load_summary,
    load_world,
    method_info,
    methods,
    plan,
    render,
    render_still,
    sample,
    simulate,
    validate,
    world_from_dict,
)
from .tables import read_results, result_columns, run_batch, share_dir, world_path

__all__ = [
    "__version__",
    "BatchProgress",
    "Bounds",
    "CheckReport",
    "Error",
    "FolderBusyError",
    "InputError",
    "InternalError",
    "OutputError",
    "Plan",
    "PlanProgress",
    "RenderError",
    "RenderProgress",
    "Scenario",
    "SimLog",
    "Summary",
    "Validation",
    "World",
    "bound",
    "check",
    "load_log",
    "load_plan",
    "load_scenario",
    "load_summary",
    "load_world",
    "method_info",
    "methods",
    "plan",
    "read_results",
    "render",
    "render_still",
    "result_columns",
    "run_batch",
    "sample",
    "share_dir",
    "simulate",
    "validate",
    "world_from_dict",
    "world_path",
]
