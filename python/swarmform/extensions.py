"""Planners and controllers written in Python.

A planner subclasses :class:`Planner` and is registered under an id with :func:`register_planner`;
a controller is a function of a :class:`SwarmSnapshot` registered with :func:`register_controller`.
Both are then used by name, like the C++ ones: in a scenario, by ``run``, ``plan`` and ``bench``.
"""
from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np

from . import _core


@dataclass(frozen=True)
class PlanRequest:
    """One planning problem: from ``start`` to ``goal`` (metres), keeping ``clearance`` to obstacles."""
    start: Tuple[float, float]
    goal: Tuple[float, float]
    clearance: float
    time_budget_s: float
    seed: int


class Planner:
    """Base class of a planner written in Python.

    Set ``id`` (the name scenarios and ``run(planner=...)`` use) and override :meth:`plan`.
    One instance is made per planning space (``space``: bounds, ``disc_free``, ``segment_free``,
    ``distance``, or ``grid`` for a MovingAI map); ``plan(request)`` returns the path as N x 2
    points from start to goal, or None when there is no path. It must be deterministic for a given
    request (its ``seed`` is the run's planner stream) so that runs repeat.
    """
    id: str = ""
    description: str = ""

    def __init__(self, space: "_core.PlanningSpace"):
        self.space = space

    def plan(self, request: PlanRequest) -> Optional[Any]:
        raise NotImplementedError("a swarmform.Planner subclass must define plan(request)")

    def clear(self) -> None:
        """Forget what earlier plan() calls learned (nothing by default)."""


def register_planner(cls, id: Optional[str] = None, description: Optional[str] = None) -> type:
    """Registers a :class:`Planner` subclass under ``id`` (default ``cls.id``); usable as a decorator.

    Registering an id again replaces the class; a C++ planner's id is refused.
    """
    if not (isinstance(cls, type) and issubclass(cls, Planner)):
        raise TypeError("register_planner expects a subclass of swarmform.Planner")
    pid = id or cls.id
    if not pid:
        raise ValueError("a Python planner needs an id (class attribute `id` or id=...)")
    cls.id = pid
    _core.register_planner(pid, cls, description or cls.description or (cls.__doc__ or "").strip().split("\n")[0])
    return cls


@dataclass(frozen=True)
class SwarmSnapshot:
    """What a Python controller sees each step (arrays of one row per agent, SI units).

    ``position``, ``velocity``: N x 2; ``target``: each agent's carrot on the path (eq. 14's
    predicted formation centre); ``reference_velocity``: N x 2; ``layer_pose``: N x 3 (x, y,
    heading) of the shape layer as each agent estimates it; ``obstacle_point`` / ``obstacle_distance``:
    each agent's nearest obstacle point and signed distance (inf without obstacles); ``cells``: the
    shape's black cell centres in the layer frame (M x 2); and the agents' constants.
    """
    position: np.ndarray
    velocity: np.ndarray
    target: np.ndarray
    reference_velocity: np.ndarray
    layer_pose: np.ndarray
    obstacle_point: np.ndarray
    obstacle_distance: np.ndarray
    cells: np.ndarray
    cell_side: float
    body_radius: float
    r_avoid: float
    r_sense: float
    v_max: float
    dt: float


def register_controller(name: str, fn=None, description: str = "", placement: str = "goal"):
    """Registers ``fn(snapshot) -> N x 2 velocity commands`` as controller ``name``.

    ``placement``: where ``shape.placement: auto`` puts the layer for it, ``goal`` (waits at the
    goal) or ``travel`` (rides on the reference). Commands are saturated at v_max. Usable as a
    decorator: ``@register_controller("my_law")``.
    """
    if placement not in ("goal", "travel"):
        raise ValueError(f"placement must be 'goal' or 'travel', not {placement!r}")

    def add(f):
        if not callable(f):
            raise TypeError("register_controller expects a function of a SwarmSnapshot")
        _core.register_controller(name, f, description or (f.__doc__ or "").strip().split("\n")[0], placement)
        return f

    return add if fn is None else add(fn)
