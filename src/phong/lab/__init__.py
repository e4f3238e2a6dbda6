"""The lighting lab: every quantity of the lecture as a live control (``phong lab``, a widget).

``phong.lab.state`` holds the lab's state (plain JSON), ``session`` renders it through the
core renderer as ``phong render`` does, ``codegen`` writes it as a PyOpenGL program and a
phong snippet, ``server`` serves the page (Starlette on uvicorn) and ``widget`` is the
Jupyter widget (anywidget) on the same front-end code in ``static/``.
"""

from __future__ import annotations

from phong.lab.state import LabState, StateError

__all__ = ["LabState", "StateError", "widget"]


def widget(mesh=None, lights=None, material=None, **state):
    """A Jupyter widget of the lab on ``mesh`` (a primitive name, a path or a phong Mesh);
    ``lights``, ``material`` and other fields as in :class:`LabState` (dicts or objects)."""
    from phong.lab.widget import LabWidget

    return LabWidget.create(mesh, lights=lights, material=material, **state)
