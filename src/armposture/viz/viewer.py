"""A meshcat viewer of arm postures: measured against predicted.

The arm is drawn from its Pinocchio model alone (no meshes): a sphere at every joint
origin, a cylinder from each joint origin to the next, and a marked sphere at each
named frame (``shoulder``, ``elbow``, ``wrist``, ``hand`` for the EXO-UL7). Each
posture is a separate arm under its own name, coloured by :data:`POSTURE_STYLES`
(measured in dark grey, Criterion I blue, Criterion II orange, combined green) and
labelled in the scene; the offline page adds an HTML legend.

Scene layout (meshcat paths, under ``/meshcat/armposture``)::

    postures/<name>/joints/<joint>            transform: the joint's placement oMi
    postures/<name>/joints/<joint>/sphere     the joint
    postures/<name>/joints/<joint>/link_<k>   cylinder to the next joint or frame
    postures/<name>/joints/<joint>/frame_<f>  a named frame (its placement in the joint)
    postures/<name>/label                     text label, in a column beside the arms
    postures/<name>/label_value               its swivel angle (still postures)
    postures/<name>/leader                    line from the label to the posture's elbow
    annotations/<name>/elbow_circle           circle of the possible elbow positions
    annotations/<name>/swivel                 the swivel angle: sector from phi = 0
    annotations/<name>/manipulability         ellipsoid of the wrist's position Jacobian
    targets/<target>                          a point target (the mouth, say)
    axes                                      base-frame directions, 10 cm each, labelled

All positions are in the arm's base frame (for the EXO-UL7: origin at the shoulder
centre, x right, y forward, z up) in metres; meshcat draws z up.

The live viewer runs a meshcat server bound to 127.0.0.1 only (see
:mod:`armposture.viz._server`); the scene is also recorded in this process, so
:meth:`ArmViewer.static_html` works with or without the server.
"""

from __future__ import annotations

import contextlib
import io
import itertools
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._validation import as_array, as_flag, as_float, as_int, as_text
from ..exceptions import InputError, ModelError, ShapeError, SingularConfigurationError
from .export import LegendEntry, SceneRecorder, render_static_html, require_meshcat, save_html

if TYPE_CHECKING:
    from ..kinematics import Arm

__all__ = ["ArmViewer", "PostureStyle", "POSTURE_STYLES", "DEFAULT_FRAMES"]

#: Frames of the EXO-UL7 model drawn and checked by name.
DEFAULT_FRAMES: tuple[str, ...] = ("shoulder", "elbow", "wrist", "hand")

_ROOT = "armposture"

#: Length of the drawn base-frame axes [m] (their labels say so).
AXIS_LENGTH = 0.1
#: Labels at the ends of the base-frame axes (x, y, z), and under them.
AXIS_LABELS = ("x right", "y forward", "z up")
AXIS_UNITS_LABEL = "axes: 10 cm"


def join_sentences(*parts: str) -> str:
    """Join caption parts into sentences.

    Every part but the last that does not end in ``.``, ``!`` or ``?`` gets a full stop;
    empty parts are dropped (``"the elbow follows Criterion I"`` and ``"Axes: ..."``
    read ``"the elbow follows Criterion I. Axes: ..."``).
    """
    kept = [p.strip() for p in parts if p and p.strip()]
    return " ".join(p if k == len(kept) - 1 or p.endswith((".", "!", "?")) else p + "."
                    for k, p in enumerate(kept))


#: What the scene's axes are (added to the caption of the offline page).
AXES_NOTE = ("Axes: the base-frame directions, 10 cm each, drawn beside the arms; the "
             "origin is the shoulder centre.")
#: Side of the square plane a label's text is drawn on [m] (meshcat draws the text on a
#: 256-px canvas, shrinking the font until it fits).
LABEL_SIZE = 0.18
#: Vertical field of view of meshcat's default camera [deg].
CAMERA_FOV_DEG = 75.0

#: Default camera position in the base frame [m]: in front of the subject (+y),
#: to the right (+x) and a little above the shoulder, looking at the upper arm.
DEFAULT_CAMERA: tuple[float, float, float] = (0.5, 0.8, 0.1)

#: Display scale of the manipulability ellipsoid: semi-axes ``scale * sigma`` [rad].
ELLIPSOID_SCALE = 0.15


@dataclass(frozen=True)
class PostureStyle:
    """How one posture is drawn.

    Attributes:
        label: the name shown in the legend and in the scene.
        colour: ``0xRRGGBB``, an integer in ``[0, 0xFFFFFF]``.
        opacity: in ``(0, 1]``; 1 is opaque.

    Raises:
        InputError, NonFiniteError: a field of the wrong type or out of range.
    """

    label: str
    colour: int
    opacity: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "label", as_text(self.label, "PostureStyle.label"))
        object.__setattr__(self, "colour", as_int(self.colour, "PostureStyle.colour", low=0,
                                                  high=0xFFFFFF))
        object.__setattr__(self, "opacity", as_float(
            self.opacity, "PostureStyle.opacity", low=0.0, low_open=True, high=1.0))


#: Styles of the standard postures, by posture name.
POSTURE_STYLES: dict[str, PostureStyle] = {
    "measured": PostureStyle("Measured", 0x3C3C3C),
    "criterion_1": PostureStyle("Criterion I", 0x1F77B4),
    "criterion_2": PostureStyle("Criterion II", 0xFF7F0E),
    "combined": PostureStyle("Combined", 0x2CA02C),
}

_EXTRA_COLOURS = (0x9467BD, 0x8C564B, 0xE377C2, 0x17BECF, 0xBCBD22, 0xD62728)


def _rotation_y_to(direction: np.ndarray) -> np.ndarray:
    """A rotation matrix taking the y axis to the unit vector ``direction``."""
    y = np.array([0.0, 1.0, 0.0])
    d = direction / np.linalg.norm(direction)
    axis = np.cross(y, d)
    s = np.linalg.norm(axis)
    c = float(np.dot(y, d))
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    k = axis / s
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * kx + (1 - c) * kx @ kx


def _homogeneous(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = translation
    return t


class ArmViewer:
    """Meshcat view of one arm model in several postures at once.

    Args:
        arm: an :class:`armposture.Arm` (anything with a ``model`` attribute holding
            a ``pinocchio.Model``), a ``pinocchio.Model`` itself, or None for
            ``armposture.load_exo_ul7("right")``.
        frames: names of the model's frames to draw and to use for the elbow circle
            and the swivel angle (the first three must be shoulder, elbow and wrist
            centres). None takes :data:`DEFAULT_FRAMES` when the model has them all,
            otherwise none (joint origins only).
        serve: start the loopback meshcat server (``url`` is then the page). With
            False the scene is only recorded, for :meth:`static_html`.
        reference: swivel reference vector ``a`` in the base frame, shape ``(3,)``;
            None takes ``arm.reference`` or ``(0, 0, -1)``.
        link_radius: radius of the link cylinders [m].

    Example:
        >>> viewer = ArmViewer(serve=False)                     # doctest: +SKIP
        >>> viewer.add_posture("measured", q_measured)          # doctest: +SKIP
        >>> viewer.add_posture("criterion_1", q_predicted)      # doctest: +SKIP
        >>> viewer.save_html("postures.html")                   # doctest: +SKIP
    """

    def __init__(
        self,
        arm: Arm | None = None,
        *,
        frames: Sequence[str] | None = None,
        serve: bool = True,
        reference: Any = None,
        link_radius: float = 0.02,
    ) -> None:
        require_meshcat()
        import meshcat
        import pinocchio as pin

        if arm is None:
            from .. import load_exo_ul7

            arm = load_exo_ul7("right")
        model = arm if isinstance(arm, pin.Model) else getattr(arm, "model", None)
        if not isinstance(model, pin.Model):
            raise ModelError(
                f"ArmViewer needs an Arm or a pinocchio.Model, got {type(arm).__name__}"
            )
        self.arm = arm
        self.model = model
        self._data = model.createData()
        self._frames = self._resolve_frames(model, frames)
        ref = reference if reference is not None else getattr(arm, "reference", (0, 0, -1))
        ref = as_array(ref, "reference")
        if ref.size != 3:
            raise ShapeError(f"reference must be a direction of 3 numbers, got shape "
                             f"{ref.shape}.", argument="reference")
        self.reference = ref.reshape(3)
        self.link_radius = as_float(link_radius, "link_radius", low=0.0, low_open=True,
                                    unit="m")
        self._postures: dict[str, np.ndarray] = {}
        self._styles: dict[str, PostureStyle] = {}
        self._targets: dict[str, tuple[np.ndarray, str]] = {}
        self._colour_cycle = itertools.cycle(_EXTRA_COLOURS)
        self.recorder = SceneRecorder()
        self._server = None
        self._live = None
        if as_flag(serve, "serve"):
            from ._server import LoopbackServer

            self._server = LoopbackServer()
            try:
                with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints the URL
                    self._live = meshcat.visualizer.ViewerWindow(
                        zmq_url=self._server.zmq_url, start_server=False, server_args=[]
                    )
            except BaseException:
                self._server.close()
                raise
        self._vis = meshcat.Visualizer(window=_TeeWindow(self.recorder, self._live))
        self._root = self._vis[_ROOT]
        self._draw_base()

    # ------------------------------------------------------------------ set-up
    @staticmethod
    def _resolve_frames(model, frames: Sequence[str] | None) -> tuple[str, ...]:
        names = {f.name for f in model.frames}
        if frames is None:
            return DEFAULT_FRAMES if all(f in names for f in DEFAULT_FRAMES) else ()
        if isinstance(frames, str | bytes) or not (
                isinstance(frames, Sequence)
                or (isinstance(frames, np.ndarray) and frames.ndim == 1)):
            raise InputError(f"frames must be a list of frame names, got "
                             f"{type(frames).__name__}.", argument="frames")
        frames = [as_text(f, f"frames[{i}]") for i, f in enumerate(frames)]
        missing = [f for f in frames if f not in names]
        if missing:
            raise ModelError(
                f"frames {missing} are not in the model (it has {sorted(names)})"
            )
        return tuple(frames)

    def _draw_base(self) -> None:
        import meshcat.geometry as g

        axes = self._root["axes"]
        axes["triad"].set_object(g.triad(AXIS_LENGTH))
        # the axes say which way they point and how long they are (units on the axes)
        for k, text in enumerate(AXIS_LABELS):
            axes[f"label_{'xyz'[k]}"].set_object(
                g.Mesh(_PlaneGeometry(0.6 * LABEL_SIZE, 0.6 * LABEL_SIZE), _text_material(text)))
        axes["units"].set_object(g.Mesh(_PlaneGeometry(0.6 * LABEL_SIZE, 0.6 * LABEL_SIZE),
                                        _text_material(AXIS_UNITS_LABEL)))
        self._camera_chosen = False
        self._camera = (np.asarray(DEFAULT_CAMERA, float), np.array([0.0, 0.0, -0.2]))
        self._moving: set[str] = set()
        self._motion_points = np.zeros((0, 3))  # frames of the animations (camera, layout)
        self._vis["/Grid"].set_property("visible", False)
        self._vis["/Axes"].set_property("visible", False)  # meshcat's unlabelled 0.5 m axes
        self._vis["/Background"].set_property("top_color", [1.0, 1.0, 1.0])
        self._vis["/Background"].set_property("bottom_color", [0.82, 0.85, 0.9])
        self._place_camera(DEFAULT_CAMERA, (0.0, 0.0, -0.2))

    @property
    def url(self) -> str | None:
        """Address of the viewer page (``http://127.0.0.1:<port>/static/``), or None."""
        return self._server.web_url if self._server is not None else None

    @property
    def server_port(self) -> int | None:
        """TCP port of the viewer's web server, or None without a server."""
        return self._server.web_port if self._server is not None else None

    @property
    def frames(self) -> tuple[str, ...]:
        """Names of the frames drawn (and checked) for every posture."""
        return self._frames

    @property
    def postures(self) -> dict[str, np.ndarray]:
        """Joint angles of every posture shown, by name (copies), [rad]."""
        return {k: v.copy() for k, v in self._postures.items()}

    def style(self, name: str) -> PostureStyle:
        """The style of a posture (standard ones from :data:`POSTURE_STYLES`)."""
        if name not in self._styles:
            self._styles[name] = POSTURE_STYLES.get(
                name, PostureStyle(name.replace("_", " "), next(self._colour_cycle))
            )
        return self._styles[name]

    def legend(self) -> list[LegendEntry]:
        """``(label, colour)`` of every posture and target shown."""
        entries = [(self._styles[n].label, self._styles[n].colour) for n in self._postures]
        entries += [(label, 0xD62728) for _, label in self._targets.values()]
        return entries

    # ------------------------------------------------------------------ kinematics
    def _check_q(self, q: Any, name: str = "q") -> np.ndarray:
        q = as_array(q, name, finite=False)  # refuses text, complex, None
        if q.shape[-1:] != (self.model.nq,):
            raise ShapeError(f"{name} must have shape (..., {self.model.nq}), got {q.shape}")
        if not np.all(np.isfinite(q)):
            raise InputError(f"{name} holds NaN or infinity")
        return q

    def _placements(self, q: np.ndarray) -> list[np.ndarray]:
        """World placements (4x4) of every joint at ``q``."""
        import pinocchio as pin

        pin.forwardKinematics(self.model, self._data, q)
        return [self._data.oMi[j].homogeneous.copy() for j in range(self.model.njoints)]

    def frame_positions(self, q: Any) -> dict[str, np.ndarray]:
        """Positions of the drawn frames at ``q`` (as the scene places them).

        Args:
            q: joint angles, shape ``(nq,)`` [rad].

        Returns:
            Frame name to position, shape ``(3,)`` [m], in the base frame.
        """
        q = self._check_q(q)
        oMi = self._placements(q)
        out = {}
        for fname in self._frames:
            frame = self.model.frames[self.model.getFrameId(fname)]
            out[fname] = (oMi[frame.parentJoint] @ frame.placement.homogeneous)[:3, 3]
        return out

    def _sew(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if len(self._frames) < 3:
            raise ModelError(
                "the elbow circle and swivel angle need shoulder, elbow and wrist frames; "
                "pass frames=(shoulder, elbow, wrist, ...)"
            )
        pos = self.frame_positions(q)
        s, e, w = (pos[f] for f in self._frames[:3])
        return s, e, w

    # ------------------------------------------------------------------ postures
    def add_posture(
        self,
        name: str,
        q: Any,
        *,
        style: PostureStyle | None = None,
        elbow_circle: bool = False,
        swivel: bool = False,
        manipulability: bool = False,
    ) -> None:
        """Draw (or move) the arm called ``name`` at joint angles ``q``.

        Args:
            name: posture name; ``"measured"``, ``"criterion_1"``, ``"criterion_2"``
                and ``"combined"`` get their standard colours and labels.
            q: joint angles, shape ``(nq,)`` [rad].
            style: overrides the colour and label.
            elbow_circle: also draw the circle of possible elbow positions.
            swivel: also draw the swivel angle as a sector from ``phi = 0``.
            manipulability: also draw the manipulability ellipsoid at the wrist.
        """
        import meshcat.geometry as g

        name = as_text(name, "name")
        q = self._check_q(q)
        if q.ndim != 1:
            raise ShapeError(f"q must have shape ({self.model.nq},), got {q.shape}")
        if style is not None and not isinstance(style, PostureStyle):
            raise InputError(f"style must be a PostureStyle or None, got "
                             f"{type(style).__name__}.", argument="style")
        elbow_circle = as_flag(elbow_circle, "elbow_circle")
        swivel = as_flag(swivel, "swivel")
        manipulability = as_flag(manipulability, "manipulability")
        if style is not None:
            self._styles[name] = style
        st = self.style(name)
        first = name not in self._postures
        self._postures[name] = q.copy()
        node = self._root["postures"][name]
        if first:
            self._draw_arm_geometry(node, st)
        for j, placement in enumerate(self._placements(q)[1:], start=1):
            node["joints"][self.model.names[j]].set_transform(placement)
        if first:
            node["label"].set_object(g.Mesh(_PlaneGeometry(LABEL_SIZE, LABEL_SIZE),
                                            _text_material(st.label)))
            node["leader"].set_object(g.Line(
                g.PointsGeometry(np.array([[0.0, 1.0], [0.0, 0.0], [0.0, 0.0]], np.float32)),
                g.LineBasicMaterial(color=st.colour, linewidth=2)))
        value = self._value_text(name, q)
        if value:
            node["label_value"].set_object(g.Mesh(
                _PlaneGeometry(0.8 * LABEL_SIZE, 0.8 * LABEL_SIZE), _text_material(value)))
        else:
            node["label_value"].delete()
        if swivel:
            try:
                self._circle_geometry(q)
            except SingularConfigurationError:
                # a stretched (or fully folded) arm: the elbow lies on the shoulder-wrist
                # line, its circle is a point and the swivel angle is undefined
                swivel = False
        if elbow_circle:
            self.show_elbow_circle(name)
        if swivel:
            self.show_swivel(name)
        if manipulability:
            self.show_manipulability(name)
        self._layout()

    def _value_text(self, name: str, q: np.ndarray) -> str:
        """The swivel angle shown under a still posture's label (``"φ = -65°"``), or ``""``."""
        if name in self._moving or len(self._frames) < 3 or "deg" in self.style(name).label:
            return ""  # an animation (its angle changes), or the label says it already
        try:
            degrees = round(math.degrees(self._circle_geometry(q)[5]))
        except SingularConfigurationError:
            return "φ undefined"  # stretched or folded arm: the elbow is on the S-W line
        return f"φ = {degrees:+d}°" if degrees else "φ = 0°"

    def _anchor(self, q: np.ndarray) -> np.ndarray:
        """The point of a posture its label's leader line ends at: the elbow [m]."""
        if len(self._frames) >= 3:
            return self._sew(q)[1]
        return self._tip_position(q)

    def _scene_radius(self) -> float:
        """Radius of the drawn scene about the camera's target [m] (at least 0.15)."""
        _, target = self._camera
        return max(float(np.max(np.linalg.norm(self._scene_points() - target, axis=1))), 0.15)

    def _label_anchor(self, name: str, radius: float) -> np.ndarray:
        """Centre of posture ``name``'s label in the column right of the scene [m]."""
        names = list(self._postures)
        right, up, _ = self._view_axes()
        _, target = self._camera
        row = 0.5 * (len(names) - 1) - names.index(name)
        return target + (0.85 * radius + 0.55 * LABEL_SIZE) * right + row * 0.55 * LABEL_SIZE * up

    def _leader(self, name: str, q: np.ndarray, radius: float) -> np.ndarray:
        """The transform of the line from posture ``name``'s label to its elbow at ``q``.

        ``radius`` is :meth:`_scene_radius`, computed once by the caller.
        """
        right, _, _ = self._view_axes()
        anchor = self._label_anchor(name, radius)
        return _segment(anchor - 0.5 * LABEL_SIZE * right, self._anchor(q))

    def _view_axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit vectors of the camera: ``(right, up, forward)`` in the base frame."""
        position, target = self._camera
        forward = target - position
        forward = forward / max(float(np.linalg.norm(forward)), 1e-9)
        right = np.cross(forward, [0.0, 0.0, 1.0])
        if np.linalg.norm(right) < 1e-6:  # looking straight down or up
            right = np.array([1.0, 0.0, 0.0])
        right = right / np.linalg.norm(right)
        return right, np.cross(right, forward), forward

    def _scene_points(self) -> np.ndarray:
        """Every drawn frame position and target, shape ``(n, 3)`` [m]."""
        points = [p for q in self._postures.values() for p in self._frame_points(q)]
        points += [p for p, _ in self._targets.values()]
        return np.vstack([np.asarray(points, float).reshape(-1, 3), self._motion_points])

    def _frame_points(self, q: np.ndarray) -> list[np.ndarray]:
        if self._frames:
            return list(self.frame_positions(q).values())
        return [placement[:3, 3] for placement in self._placements(q)]

    def _layout(self) -> None:
        """Choose the camera (unless set), then place the labels and the axes for it.

        The labels stand in one column to the right of the arms, as seen from the
        camera, one row per posture in the order they were added (the legend's order),
        each facing the camera, drawn over the arms, with a line in the posture's colour
        to its elbow; so no label hides another or is hidden. The axes stand at the
        lower left.
        """
        if not self._camera_chosen:
            self._auto_camera()
        if not self._postures:
            return
        right, up, forward = self._view_axes()
        facing = np.column_stack([right, up, -forward])
        _, target = self._camera
        radius = self._scene_radius()
        for name, q in self._postures.items():
            node = self._root["postures"][name]
            anchor = self._label_anchor(name, radius)
            node["label"].set_transform(_homogeneous(facing, anchor))
            node["label_value"].set_transform(
                _homogeneous(facing, anchor - 0.2 * LABEL_SIZE * up))
            node["leader"].set_transform(self._leader(name, q, radius))
        for name in self._targets:
            self._root["targets"][name]["label"].set_transform(
                _homogeneous(facing, 0.25 * LABEL_SIZE * up))
        corner = target - 0.9 * radius * right - 0.45 * radius * up
        axes = self._root["axes"]
        axes.set_transform(_homogeneous(np.eye(3), corner))
        placed = []
        for k in range(3):
            end = np.zeros(3)
            end[k] = AXIS_LENGTH
            # beyond the axis' end along its direction on the screen, at least a label's
            # half-width from the origin (an axis toward the camera is short on screen)
            on_screen = end - np.dot(end, forward) * forward
            norm = float(np.linalg.norm(on_screen))
            out = on_screen / norm if norm > 1e-6 else up
            at = (norm + 0.3 * LABEL_SIZE) * out
            placed.append(at)
            axes[f"label_{'xyz'[k]}"].set_transform(_homogeneous(facing, end - on_screen + at))
        # the units beside the origin where no axis label is (farthest on the screen)
        candidates = [0.35 * LABEL_SIZE * c for c in (
            -up, right, -right, (right - up) / math.sqrt(2), (-right - up) / math.sqrt(2))]
        free = max(candidates, key=lambda c: min(float(np.linalg.norm(c - a)) for a in placed))
        axes["units"].set_transform(_homogeneous(facing, free))

    def _tip_position(self, q: np.ndarray) -> np.ndarray:
        if self._frames:
            return self.frame_positions(q)[self._frames[-1]]
        return self._placements(q)[-1][:3, 3]

    def _draw_arm_geometry(self, node, st: PostureStyle) -> None:
        import meshcat.geometry as g

        material = g.MeshPhongMaterial(color=st.colour, opacity=st.opacity)
        joint_material = g.MeshPhongMaterial(color=0xDDDDDD, opacity=st.opacity)
        # each posture's spheres a little larger than the previous one's: where the
        # postures share a joint (the wrist) the surfaces never coincide (no z-fighting)
        r = self.link_radius * (1.0 + 0.07 * len(self._postures))
        model = self.model
        for j in range(1, model.njoints):
            jn = node["joints"][model.names[j]]
            jn["sphere"].set_object(g.Sphere(1.2 * r), joint_material)
            # links to child joints (in this joint's frame)
            targets = [model.jointPlacements[c].translation for c in range(1, model.njoints)
                       if model.parents[c] == j]
            targets += [model.frames[model.getFrameId(f)].placement.translation
                        for f in self._frames
                        if model.frames[model.getFrameId(f)].parentJoint == j]
            for k, p in enumerate(targets):
                length = float(np.linalg.norm(p))
                if length < 1e-6:
                    continue
                link = jn[f"link_{k}"]
                link.set_object(g.Cylinder(length, r), material)
                link.set_transform(_homogeneous(_rotation_y_to(np.asarray(p)), np.asarray(p) / 2))
        for fname in self._frames:
            frame = model.frames[model.getFrameId(fname)]
            fnode = node["joints"][model.names[frame.parentJoint]][f"frame_{fname}"]
            fnode.set_object(g.Sphere(1.6 * r), material)
            fnode.set_transform(frame.placement.homogeneous)

    def remove_posture(self, name: str) -> None:
        """Remove a posture and its annotations from the scene."""
        self._postures.pop(name, None)
        self._root["postures"][name].delete()
        self._root["annotations"][name].delete()

    def add_prediction(self, name: str, wrist: Any, swivel: float, **kwargs) -> np.ndarray:
        """Draw the posture of the arm's inverse kinematics for a wrist and swivel angle.

        Needs an :class:`armposture.Arm` (``arm.inverse``).

        Args:
            name: posture name (see :meth:`add_posture`).
            wrist: wrist centre in the base frame, shape ``(3,)`` [m].
            swivel: swivel angle [rad].
            **kwargs: passed to :meth:`add_posture`.

        Returns:
            The joint angles drawn, shape ``(nq,)`` [rad].
        """
        inverse = getattr(self.arm, "inverse", None)
        if inverse is None:
            raise ModelError("add_prediction needs an armposture Arm (with .inverse)")
        q = np.asarray(inverse(np.asarray(wrist, dtype=float), float(swivel)), dtype=float)
        self.add_posture(name, q, **kwargs)
        return q

    # ------------------------------------------------------------------ annotations
    def _circle_frame(self, q: np.ndarray):
        """Centre, unit axes (u, v, n) of the elbow circle and its radius [m].

        Defined for a stretched arm too (radius 0: the circle is a point); raises
        :class:`SingularConfigurationError` only for a wrist at the shoulder.
        """
        from ..swivel import swivel_frame

        s, e, w = self._sew(q)
        n, u, v = swivel_frame(s, w, self.reference)
        centre = s + np.dot(e - s, n) * n
        radius = float(np.linalg.norm(e - centre))
        return centre, u, v, n, radius

    def _circle_geometry(self, q: np.ndarray):
        """:meth:`_circle_frame` and the swivel angle [rad] (raises where it is undefined)."""
        from ..swivel import swivel_angle

        s, e, w = self._sew(q)
        centre, u, v, n, radius = self._circle_frame(q)
        phi = float(swivel_angle(s, e, w, self.reference))
        return centre, u, v, n, radius, phi

    def show_elbow_circle(self, name: str) -> None:
        """Draw the circle of elbow positions of posture ``name`` (its wrist fixed).

        The circle is centred on the shoulder-wrist axis ``n`` through the elbow; a
        small marker shows the lowest elbow (``phi = 0``).
        """
        import meshcat.geometry as g

        centre, u, v, n, radius = self._circle_frame(self._postures[name])
        st = self.style(name)
        node = self._root["annotations"][name]["elbow_circle"]
        node["shape"].set_object(_unit_circle(st.colour))
        node.set_transform(_circle_transform(centre, u, v, n, radius))
        node["phi0"].set_object(g.Sphere(0.01), g.MeshPhongMaterial(color=st.colour))
        node["phi0"].set_transform(_homogeneous(np.eye(3), np.array([1.0, 0.0, 0.0])))

    def show_swivel(self, name: str) -> float:
        """Draw the swivel angle of posture ``name`` as a sector from ``phi = 0``.

        Returns:
            The swivel angle drawn [rad].
        """
        import meshcat.geometry as g

        centre, u, v, n, radius, phi = self._circle_geometry(self._postures[name])
        st = self.style(name)
        node = self._root["annotations"][name]["swivel"]
        steps = max(int(abs(phi) / math.radians(3)), 2)
        t = np.linspace(0.0, phi, steps + 1)
        rim = np.stack([np.cos(t), np.sin(t), np.zeros_like(t)], axis=1)
        vertices = np.vstack([np.zeros((1, 3)), rim]).astype(np.float32)
        faces = np.array([[0, i, i + 1] for i in range(1, steps + 1)], dtype=np.uint32)
        node["sector"].set_object(
            g.TriangularMeshGeometry(vertices, faces),
            g.MeshPhongMaterial(color=st.colour, opacity=0.35, side=2),
        )
        node["rim"].set_object(g.Line(g.PointsGeometry(rim.T.astype(np.float32)),
                                      g.LineBasicMaterial(color=st.colour)))
        node.set_transform(_circle_transform(centre, u, v, n, radius))
        return phi

    def show_manipulability(self, name: str, *, scale: float = ELLIPSOID_SCALE,
                            frame: str | None = None):
        """Draw the manipulability ellipsoid of the wrist's position Jacobian.

        The ellipsoid ``{J qdot : |qdot| <= 1}`` of the frame's linear velocity, from
        the singular value decomposition ``J = U diag(sigma) V^T`` of the 3 x nq
        position Jacobian in the base frame (all joints): axes ``U``, semi-axes
        ``scale * sigma`` (``sigma`` in m/rad; ``scale`` in rad, a display factor).

        Args:
            name: posture name.
            scale: display scale of the semi-axes [rad].
            frame: frame whose velocity is taken; None takes the wrist (the third of
                :attr:`frames`).

        Returns:
            ``(U, sigma)``: axes, shape ``(3, 3)``, and singular values, shape ``(3,)``.
        """
        import meshcat.geometry as g

        u_axes, sigma, centre = self.manipulability(self._postures[name], frame=frame)
        st = self.style(name)
        node = self._root["annotations"][name]["manipulability"]
        node["shape"].set_object(
            g.Sphere(1.0), g.MeshPhongMaterial(color=st.colour, opacity=0.3)
        )
        node.set_transform(_homogeneous(u_axes @ np.diag(scale * sigma + 1e-6), centre))
        return u_axes, sigma

    def manipulability(self, q: Any, *, frame: str | None = None):
        """SVD of the position Jacobian of ``frame`` at ``q``.

        Returns:
            ``(U, sigma, position)``: ``U`` shape ``(3, 3)`` with ``det U = +1``,
            ``sigma`` shape ``(3,)`` [m/rad], in decreasing order, and the frame's
            position, shape ``(3,)`` [m].
        """
        from ..kinematics.manipulability import frame_jacobian_and_position, manipulability

        q = self._check_q(q)
        if frame is None:
            if len(self._frames) < 3:
                raise ModelError("pass frame=...: the model has no wrist frame drawn")
            frame = self._frames[2]
        jac, position = frame_jacobian_and_position(self.model, self._data, q,
                                                    self.model.getFrameId(frame))
        u_axes, sigma = manipulability(jac)
        return u_axes, sigma, position

    def add_target(self, position: Any, *, name: str = "mouth", label: str = "virtual target "
                   "(mouth)", radius: float = 0.025) -> None:
        """Draw a point target, for example the virtual target at the mouth.

        Args:
            position: the target in the base frame, shape ``(3,)`` [m].
            name: scene name.
            label: legend text.
            radius: sphere radius [m].
        """
        import meshcat.geometry as g

        p = as_array(position, "position", finite=False)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise ShapeError(f"target position must be 3 finite numbers, got {position!r}")
        self._targets[name] = (p, label)
        node = self._root["targets"][name]
        node["sphere"].set_object(g.Sphere(radius), g.MeshPhongMaterial(color=0xD62728))
        node["label"].set_object(g.Mesh(_PlaneGeometry(0.16, 0.16),
                                        _text_material(name)))
        node.set_transform(_homogeneous(np.eye(3), p))
        self._layout()

    # ------------------------------------------------------------------ animation
    def animate(
        self,
        trajectories: Mapping[str, Any],
        *,
        fps: float = 30.0,
        repetitions: int = 1,
        play: bool = True,
        elbow_circle: bool = True,
        manipulability: bool = False,
    ) -> None:
        """Play joint trajectories as a meshcat animation.

        Every posture in ``trajectories`` is drawn at its first frame, then animated;
        the elbow circle (and the manipulability ellipsoid, if asked) follow.

        Args:
            trajectories: posture name to joint angles, shape ``(frames, nq)`` [rad];
                all with the same number of frames.
            fps: frames per second of the animation [1/s].
            repetitions: how many times the animation plays.
            play: start playing at once.
            elbow_circle: animate the elbow circle of each posture.
            manipulability: animate the manipulability ellipsoid of each posture.

        Raises:
            ShapeError: a trajectory not of shape ``(frames, nq)`` with ``frames >= 1``,
                or trajectories with different numbers of frames.
        """
        from meshcat.animation import Animation

        if not isinstance(trajectories, Mapping):
            raise InputError("trajectories must be a mapping posture name -> (frames, nq) "
                             f"joint angles, got {type(trajectories).__name__}")
        fps = as_float(fps, "fps", low=0.0, low_open=True, unit="1/s")
        repetitions = as_int(repetitions, "repetitions", low=1)
        play = as_flag(play, "play")
        elbow_circle = as_flag(elbow_circle, "elbow_circle")
        manipulability = as_flag(manipulability, "manipulability")
        trajs = {k: self._check_q(v, f"trajectories[{k!r}]") for k, v in trajectories.items()}
        lengths = {v.shape[0] for v in trajs.values() if v.ndim == 2}
        if not trajs or any(v.ndim != 2 for v in trajs.values()) or len(lengths) != 1:
            raise ShapeError("trajectories must be (frames, nq) arrays with equal frames")
        if 0 in lengths:
            raise ShapeError("trajectories must hold at least one frame each, got (0, nq) "
                             "arrays; draw a single posture with add_posture.",
                             argument="trajectories")
        if not fps > 0:
            raise InputError(f"fps must be positive, got {fps}")
        self._moving.update(trajs)  # their labels show no swivel value (it changes)
        # the camera and the labels are placed for the whole motion, not its first frame
        n_frames = next(iter(trajs.values())).shape[0]
        sampled = range(0, n_frames, max(n_frames // 12, 1))
        self._motion_points = np.vstack([self._motion_points, *(
            np.asarray(self._frame_points(traj[i])) for traj in trajs.values()
            for i in sampled)])
        for name, traj in trajs.items():
            self.add_posture(name, traj[0], elbow_circle=elbow_circle and len(self._frames) >= 3,
                             manipulability=manipulability)
        anim = Animation(default_framerate=fps)
        scene_radius = self._scene_radius()  # the scene is complete: once, not per frame
        for i in range(lengths.pop()):
            for name, traj in trajs.items():
                with anim.at_frame(self._root["postures"][name]["joints"], i) as frame:
                    for j, placement in enumerate(self._placements(traj[i])[1:], start=1):
                        frame[self.model.names[j]].set_transform(placement)
                with anim.at_frame(self._root["postures"][name], i) as frame:
                    _animate_transform(frame["leader"], self._leader(name, traj[i], scene_radius))
                ann = self._root["annotations"][name]
                if elbow_circle and len(self._frames) >= 3:
                    centre, u, v, n, radius = self._circle_frame(traj[i])
                    with anim.at_frame(ann, i) as frame:
                        _animate_transform(frame["elbow_circle"],
                                           _circle_transform(centre, u, v, n, radius))
                if manipulability:
                    u_axes, sigma, centre = self.manipulability(traj[i])
                    with anim.at_frame(ann, i) as frame:
                        shape = u_axes @ np.diag(ELLIPSOID_SCALE * sigma + 1e-6)
                        _animate_transform(frame["manipulability"], _homogeneous(shape, centre))
        self._vis.set_animation(anim, play=play, repetitions=int(repetitions))

    # ------------------------------------------------------------------ output
    def static_html(self, *, title: str = "armposture: arm postures", caption: str = "") -> str:
        """The scene as one self-contained HTML page (works offline).

        Args:
            title: heading of the legend overlay.
            caption: a short line under the heading.

        Returns:
            The page (the three.js bundle inline, no network access).
        """
        note = AXES_NOTE + (" φ: the swivel angle of each still posture." if any(
            n not in self._moving for n in self._postures) and len(self._frames) >= 3 else "")
        return render_static_html(self.recorder.packed_commands(), title=title,
                                  legend=self.legend(), caption=join_sentences(caption, note))

    def save_html(self, path, **kwargs):
        """Write :meth:`static_html` to ``path`` atomically; returns the path."""
        return save_html(path, self.static_html(**kwargs))

    def camera_for_postures(self) -> tuple[np.ndarray, np.ndarray] | None:
        """A camera chosen for the postures shown: ``(position, target)`` [m], or None.

        The camera looks at the middle of the shoulder-wrist segments from a direction
        between the front of the subject and the shoulder-to-wrist axis, so that the
        elbow circle is seen nearly face-on: two postures whose swivel angles differ
        by 30 deg are 30 deg apart around the circle on the screen, not one behind the
        other.
        """
        if not self._postures or len(self._frames) < 3:
            return None
        sew = [self._sew(q) for q in self._postures.values()]
        s = np.mean([p[0] for p in sew], axis=0)
        w = np.mean([p[2] for p in sew], axis=0)
        axis = (w - s) / max(float(np.linalg.norm(w - s)), 1e-9)
        front = np.array([0.3, 1.0, 0.35]) / np.linalg.norm([0.3, 1.0, 0.35])
        if float(np.dot(axis, front)) < -0.2:  # reaching backwards: keep the front view
            axis = -axis
        direction = 0.6 * axis + front
        direction /= max(float(np.linalg.norm(direction)), 1e-9)
        # look at the middle of everything drawn, from a distance at which it and the
        # label column beside it fill the view (meshcat's 75-degree vertical field)
        points = self._scene_points()
        target = 0.5 * (points.min(axis=0) + points.max(axis=0))
        radius = max(float(np.max(np.linalg.norm(points - target, axis=1))), 0.15)
        half = math.tan(math.radians(CAMERA_FOV_DEG / 2.0))
        distance = 1.45 * max(1.1 * radius, (radius + 1.1 * LABEL_SIZE) / 1.5) / half
        return target + distance * direction, target

    def _auto_camera(self) -> None:
        chosen = self.camera_for_postures()
        if chosen is not None:
            self._place_camera(*chosen)

    def set_camera(self, position: Any, target: Any = (0.0, 0.0, -0.2)) -> None:
        """Place the default camera (base-frame coordinates, z up) [m].

        Without a call, the camera follows :meth:`camera_for_postures`. The labels and
        the axes are placed again to face it.

        Args:
            position: camera position, shape ``(3,)``.
            target: point looked at, shape ``(3,)``.
        """
        self._camera_chosen = True
        self._place_camera(position, target)
        self._layout()

    def _place_camera(self, position: Any, target: Any) -> None:
        self._camera = (np.asarray(position, dtype=float).reshape(3),
                        np.asarray(target, dtype=float).reshape(3))
        p = np.asarray(position, dtype=float) - np.asarray(target, dtype=float)
        # meshcat's camera lives in a y-up frame under /Cameras/default/rotated.
        self._vis["/Cameras/default"].set_transform(
            _homogeneous(np.eye(3), np.asarray(target, dtype=float)))
        self._vis["/Cameras/default/rotated/<object>"].set_property(
            "position", [float(p[0]), float(p[2]), float(-p[1])])

    def close(self) -> None:
        """Stop the viewer's server (idempotent)."""
        if self._live is not None:
            with contextlib.suppress(Exception):
                self._live.zmq_socket.close(linger=0)
            self._live = None
        if self._server is not None:
            self._server.close()

    def __enter__(self) -> ArmViewer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        with contextlib.suppress(Exception):
            self.close()


class _TeeWindow:
    """Sends every command to the recorder and, when there is one, to the server."""

    def __init__(self, recorder: SceneRecorder, live) -> None:
        self.recorder = recorder
        self.live = live

    @property
    def web_url(self) -> str | None:
        return self.live.web_url if self.live is not None else None

    def send(self, command) -> None:
        self.recorder.send(command)
        if self.live is not None:
            self.live.send(command)




def _segment(start: np.ndarray, end: np.ndarray) -> np.ndarray:
    """Maps the unit segment from the origin along local x onto ``start`` -> ``end``."""
    d = np.asarray(end, float) - np.asarray(start, float)
    length = max(float(np.linalg.norm(d)), 1e-6)
    x = d / length if length > 1e-6 else np.array([1.0, 0.0, 0.0])
    helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    y = np.cross(helper, x)
    y /= np.linalg.norm(y)
    t = np.eye(4)
    t[:3, 0] = length * x
    t[:3, 1] = y
    t[:3, 2] = np.cross(x, y)
    t[:3, 3] = start
    return t


def _circle_transform(centre, u, v, n, radius) -> np.ndarray:
    """Maps the unit circle of the local x-y plane onto the elbow circle."""
    t = np.eye(4)
    t[:3, 0] = radius * u
    t[:3, 1] = radius * v
    t[:3, 2] = n
    t[:3, 3] = centre
    return t


def _animate_transform(frame, matrix: np.ndarray) -> None:
    """Animate position, rotation and scale (meshcat's set_transform drops the scale)."""
    scale = np.linalg.norm(matrix[:3, :3], axis=0)
    rotation = matrix[:3, :3] / scale
    frame.set_transform(_homogeneous(rotation, matrix[:3, 3]))
    frame.set_property("scale", "vector3", [float(x) for x in scale])


def _unit_circle(colour: int):
    import meshcat.geometry as g

    t = np.linspace(0.0, 2 * math.pi, 97)[:-1]
    pts = np.stack([np.cos(t), np.sin(t), np.zeros_like(t)]).astype(np.float32)
    return g.LineLoop(g.PointsGeometry(pts), g.LineBasicMaterial(color=colour))


def _text_material(text: str):
    """A transparent material with ``text`` drawn in black (meshcat's ``_text`` texture)."""
    import meshcat.geometry as g

    texture = g.GenericTexture({"type": "_text", "text": text, "font_size": 56,
                                "font_face": "sans-serif"})
    # alphaTest drops the transparent pixels, so the blank part of the plane hides nothing;
    # without the depth test the text is drawn over the arms (never hidden by a sphere)
    return g.MeshPhongMaterial(map=texture, transparent=True, color=0xFFFFFF,
                               needsUpdate=True, alphaTest=0.3, depthTest=False)


def _plane_geometry_cls():
    import meshcat.geometry as g

    class PlaneGeometry(g.Geometry):
        def __init__(self, width: float, height: float) -> None:
            super().__init__()
            self.width = width
            self.height = height

        def lower(self, object_data):
            return {"uuid": self.uuid, "type": "PlaneGeometry", "width": self.width,
                    "height": self.height, "widthSegments": 1, "heightSegments": 1}

    return PlaneGeometry


def _PlaneGeometry(width: float, height: float):  # noqa: N802 (reads like a class)
    return _plane_geometry_cls()(width, height)
