"""The controller spec: which controller, with which parameters, under which label.

One type for every layer that names a controller: :mod:`fuzzyarm.control` (``to_spec`` /
``from_spec``), :mod:`fuzzyarm.tuning` (the gains files it writes), :mod:`fuzzyarm.experiments.gains` and
:mod:`fuzzyarm.experiments.steps` / ``fuzzyarm reproduce`` (the rows of the comparison).

* ``controller``: the controller's name (``pid``, ``pd-gravity``, ``computed-torque``,
  ``modified-pd-gravity``, ``fuzzy-pd-gravity``), the bound class's ``name`` attribute;
* ``params``: the parameters that differ from the documented defaults for the arm (any subset
  of the controller's ``Params.fields``; a full dict is fine too);
* ``label``: what a table calls this row (e.g. ``"Fuzzy MPD+G (7), untuned defaults"``). A
  label is never a parameter; gains files carry none;
* ``extra``: the rest of a gains document (``cost``, ``budget``, ``problem``, ``command``...),
  kept in order so that ``ControllerSpec.from_dict(doc).to_dict() == doc`` key for key and a
  gains file written back is byte-identical.
"""

from __future__ import annotations

import dataclasses
from typing import Any

__all__ = ["ControllerSpec"]


@dataclasses.dataclass(frozen=True)
class ControllerSpec:
    """Which controller, with which parameters, under which label (immutable).

    Two specs are equal when their controller, parameters and label are; ``extra`` is not
    compared.

    Parameters
    ----------
    controller : str
        The controller's name (``pid``, ``pd-gravity``, ``computed-torque``,
        ``modified-pd-gravity``, ``fuzzy-pd-gravity``).
    params : dict, optional
        The parameters that differ from the documented defaults for the arm, by name (a full
        dict is fine too); copied. Default: ``{}``.
    label : str or None, optional
        What a table calls this row; never a parameter. Default: ``None``.
    extra : dict, optional
        The rest of a gains document (``cost``, ``budget``...), kept in order; copied.
        Default: ``{}``.

    Raises
    ------
    TypeError
        ``controller`` that is not a string, ``params`` that is not a dict with string keys, or
        ``label`` that is neither a string nor ``None``.
    """

    controller: str
    params: dict = dataclasses.field(default_factory=dict)
    label: str | None = None
    extra: dict = dataclasses.field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        if not isinstance(self.controller, str):
            raise TypeError(f"controller spec 'controller' must be a name, got {self.controller!r}")
        if not isinstance(self.params, dict) or not all(isinstance(k, str) for k in self.params):
            raise TypeError(
                f"controller spec 'params' must be a dict of named values, got {type(self.params).__name__}"
            )
        if self.label is not None and not isinstance(self.label, str):
            raise TypeError(f"controller spec 'label' must be a string, got {self.label!r}")
        object.__setattr__(self, "params", dict(self.params))  # the caller's dict stays the caller's
        object.__setattr__(self, "extra", dict(self.extra))

    @staticmethod
    def from_dict(doc: Any, label: str | None = None) -> ControllerSpec:
        """From ``{"controller": name, "params": {...}, ...}`` (a gains file's JSON form).

        Parameters
        ----------
        doc : dict
            The JSON form: ``controller``, optionally ``params`` and ``label``; any other key goes
            to ``extra``, in order.
        label : str or None, optional
            The label when ``doc`` has none. Default: ``None``.

        Returns
        -------
        fuzzyarm.spec.ControllerSpec
            The spec; ``ControllerSpec.from_dict(doc).to_dict() == doc`` key for key.

        Raises
        ------
        TypeError
            A doc that is not a dict, or has ``params`` that are not a dict of named values.
        ValueError
            A doc that lacks ``controller`` (never a KeyError).
        """
        if not isinstance(doc, dict):
            raise TypeError(
                "a controller spec is a dict {'controller': name, 'params': {...}}, "
                f"got {type(doc).__name__}"
            )
        if "controller" not in doc:
            raise ValueError(
                f"controller spec has no 'controller' key (the controller's name); keys: {sorted(doc)}"
            )
        extra = {k: v for k, v in doc.items() if k not in ("controller", "params", "label")}
        return ControllerSpec(doc["controller"], doc.get("params", {}), doc.get("label", label), extra)

    def to_dict(self) -> dict:
        """The JSON form of the spec.

        Returns
        -------
        dict
            ``controller``, ``params`` (a copy), then ``extra`` in its order; ``label`` last, only
            when there is one (gains files have none).
        """
        out = {"controller": self.controller, "params": dict(self.params), **self.extra}
        if self.label is not None:
            out["label"] = self.label
        return out

    def with_params(self, **changes) -> ControllerSpec:
        """The same spec with some parameters replaced (an ablation of a tuned controller).

        Parameters
        ----------
        **changes : dict
            Parameters by name, over (or added to) ``params``.

        Returns
        -------
        fuzzyarm.spec.ControllerSpec
            A new spec; this one is unchanged.
        """
        return dataclasses.replace(self, params={**self.params, **changes})

    def with_label(self, label: str | None) -> ControllerSpec:
        """The same spec under another label.

        Parameters
        ----------
        label : str or None
            The new label (``None``: none).

        Returns
        -------
        fuzzyarm.spec.ControllerSpec
            A new spec; this one is unchanged.
        """
        return dataclasses.replace(self, label=label)

    def parameters(self, arm):
        """The controller's Params object for ``arm``: its documented defaults, ``params`` over them.

        Parameters
        ----------
        arm : fuzzyarm.models.Arm
            The controller's arm model.

        Returns
        -------
        fuzzyarm._core.control.PID2.Params
            An instance of :func:`fuzzyarm.control.params_class` for the controller and the arm's
            joint count (``PID2.Params``, ``FuzzyPDGravity6.Params``...); its values are not
            validated.

        Raises
        ------
        ValueError
            An unknown controller or parameter name, or a value of the wrong type.
        """
        from . import control

        return control.params_class(self.controller, arm).for_arm(arm, **self.params)

    def build(self, arm, fuzzy_system=None):
        """The controller for the arm model ``arm``.

        Parameters
        ----------
        arm : fuzzyarm.models.Arm
            The controller's own arm model.
        fuzzy_system : fuzzyarm.fuzzy.System or None, optional
            The fuzzy system of a ``fuzzy-pd-gravity`` controller. Default: ``None``, the built-in
            rule base.

        Returns
        -------
        fuzzyarm.control.Controller
            The controller, as :func:`fuzzyarm.control.make` builds it.

        Raises
        ------
        ValueError
            An unknown controller, or a parameter the controller rejects.
        """
        from . import control

        if fuzzy_system is not None:
            return control.make(self.controller, arm, fuzzy_system=fuzzy_system, **self.params)
        return control.make(self.controller, arm, **self.params)

    @staticmethod
    def of(controller, label: str | None = None) -> ControllerSpec:
        """The spec of a built controller: its class's ``name`` and all its parameters.

        Parameters
        ----------
        controller : fuzzyarm.control.Controller
            A built controller.
        label : str or None, optional
            The spec's label. Default: ``None``.

        Returns
        -------
        fuzzyarm.spec.ControllerSpec
            The spec.

        Raises
        ------
        TypeError
            ``controller`` is not a fuzzyarm controller.
        """
        name = getattr(type(controller), "name", None)
        if not isinstance(name, str):
            raise TypeError(f"not a fuzzyarm controller: {type(controller).__name__}")
        return ControllerSpec(name, controller.params, label)
