"""A built scene plus its MjData: stepping, rendering, and the physics quantities skills read."""

from __future__ import annotations

import mujoco
import numpy as np

from seawave_sim import robot
from seawave_sim.builder import BuiltScene, build_scene
from seawave_sim.catalog import load_catalog
from seawave_sim.control import EndEffectorController
from seawave_sim.rendering import SceneRenderer
from seawave_sim.scene import SceneSpec
from seawave_sim.shapes import template_dims

CONTROL_HZ = 10
_INSTABILITY_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQACC,
)
MONITOR_EVERY = 5  # substeps (10 ms) between calls of a skill's physics monitor
UPRIGHT_DEG = 25.0  # an object that stood as placed and tilts more than this has been knocked
ON_TABLE_TOL = 0.015  # m: an object's lowest point this close to the table top rests on it


class PhysicsError(RuntimeError):
    """The simulation diverged (NaN state or a MuJoCo instability warning)."""


class Simulation:
    def __init__(self, spec: SceneSpec, control_hz: int = CONTROL_HZ):
        self.built: BuiltScene = build_scene(spec)
        self.spec = spec
        self.model = self.built.model
        self.data = mujoco.MjData(self.model)
        self.n_substeps = max(1, round(1.0 / (control_hz * self.model.opt.timestep)))
        self.table_z = self.built.table.top_z
        m = self.model
        self.body_ids = [m.body(b).id for b in self.built.object_bodies]
        self.qadr = [m.joint(f"{b}_joint").qposadr[0] for b in self.built.object_bodies]
        self.catalog = [load_catalog().get(o.name) for o in spec.objects]
        # (length along body x, width along body y, standing height) of each object, m
        self.dims = [template_dims(c.shape.template, c.shape.params) for c in self.catalog]
        self.has_door = spec.door is not None
        self.door_qadr = m.joint("door_hinge").qposadr[0] if self.has_door else None
        self.fingers = (m.body("panda_leftfinger").id, m.body("panda_rightfinger").id)
        self.gripper_bodies = {m.body("panda_hand").id, *self.fingers}
        self.table_body = m.body("table").id
        self._geoms = [np.arange(m.body_geomadr[b], m.body_geomadr[b] + m.body_geomnum[b]) for b in self.body_ids]
        self._renderers: dict[tuple[int, int], SceneRenderer] = {}
        self.skill_state: dict = {}  # per-episode memory of skills whose success depends on history
        # called every MONITOR_EVERY substeps while set (a skill that must see what happens between
        # control steps, e.g. a drop, installs one); None keeps stepping in one call
        self.monitor = None
        self.reset_state()
        self.controller = EndEffectorController(self.model, self.data, z_floor=self.table_z + 0.004)

    # -- state -------------------------------------------------------------------------------
    def reset_state(self) -> None:
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        qadr = [m.joint(j).qposadr[0] for j in robot.ARM_JOINTS]
        d.qpos[qadr] = robot.Q_HOME
        d.qpos[[m.joint(j).qposadr[0] for j in robot.FINGER_JOINTS]] = robot.MAX_OPENING / 2
        d.ctrl[: len(qadr)] = robot.Q_HOME
        d.ctrl[m.actuator("act_gripper").id] = robot.MAX_OPENING / 2
        if self.has_door:
            d.qpos[self.door_qadr] = self.spec.door.angle
        mujoco.mj_forward(m, d)
        self.settle(0.3)
        self.record_initial_state()

    def record_initial_state(self) -> None:
        """What 'undisturbed' is measured against: poses once the scene (and the skill's setup) settled."""
        n = len(self.body_ids)
        self.initial_object_pos = [self.object_pos(i) for i in range(n)]
        self.initial_upright = [self.object_tilt(i) < UPRIGHT_DEG for i in range(n)]
        self.initial_door_angle = self.door_angle() if self.has_door else None

    def settle(self, seconds: float) -> None:
        """Let objects come to rest on the table under physics (used at reset only)."""
        self.step_physics(max(1, round(seconds / self.model.opt.timestep)))

    def _instability_count(self) -> int:
        w = self.data.warning
        return sum(int(w[k].number) for k in _INSTABILITY_WARNINGS)

    def warning_counts(self) -> dict[str, int]:
        """MuJoCo's warning counters that are non-zero (instabilities, full contact buffers, ...)."""
        counts = self.data.warning.number  # one array read: this runs every control step
        return {mujoco.mjtWarning(k).name: int(counts[k]) for k in np.flatnonzero(counts)}

    def step_physics(self, n: int) -> None:
        # MuJoCo resets the state itself when it meets a bad qpos/qvel/qacc; a warning counter
        # that moved means this episode's physics can no longer be trusted.
        before = self._instability_count()
        if self.monitor is None:
            mujoco.mj_step(self.model, self.data, nstep=n)
        else:
            done = 0
            while done < n:
                k = min(MONITOR_EVERY, n - done)
                mujoco.mj_step(self.model, self.data, nstep=k)
                done += k
                self.monitor(self)
        if self._instability_count() != before or not np.isfinite(self.data.qpos).all():
            raise PhysicsError("simulation became unstable (bad positions, velocities or accelerations)")

    def control_step(self, action: np.ndarray) -> None:
        self.controller.apply(action)
        self.step_physics(self.n_substeps)

    # -- quantities skills use ---------------------------------------------------------------
    def object_pos(self, i: int) -> np.ndarray:
        return self.data.xpos[self.body_ids[i]].copy()

    def object_com(self, i: int) -> np.ndarray:
        return self.data.xipos[self.body_ids[i]].copy()

    def object_up(self, i: int) -> np.ndarray:
        """The object's body z axis in the world: (0, 0, 1) when it stands as placed."""
        return self.data.xmat[self.body_ids[i]].reshape(3, 3)[:, 2].copy()

    def object_tilt(self, i: int) -> float:
        return float(np.degrees(np.arccos(np.clip(self.object_up(i)[2], -1.0, 1.0))))

    def object_velocity(self, i: int) -> np.ndarray:
        """(angular, linear) velocity of object i in the world frame."""
        vel = np.zeros(6)
        mujoco.mj_objectVelocity(self.model, self.data, mujoco.mjtObj.mjOBJ_BODY, self.body_ids[i], vel, 0)
        return vel

    def object_speed(self, i: int) -> float:
        return float(np.linalg.norm(self.object_velocity(i)[3:]))

    def door_angle(self) -> float:
        return float(np.degrees(self.data.qpos[self.door_qadr]))

    def contact_bodies(self, i: int) -> set[int]:
        """Ids of the bodies object i touches now."""
        d = self.data
        if d.ncon == 0:
            return set()
        bodies = self.model.geom_bodyid[d.contact.geom[: d.ncon]]  # (ncon, 2)
        b = self.body_ids[i]
        return set(bodies[bodies[:, 0] == b, 1].tolist()) | set(bodies[bodies[:, 1] == b, 0].tolist())

    def touching(self, i: int, other: str) -> bool:
        """Whether object i is in contact with the gripper ('gripper') or the table ('table')."""
        others = self.gripper_bodies if other == "gripper" else {self.table_body}
        return bool(self.contact_bodies(i) & others)

    def grasped(self, i: int) -> bool:
        """Object i is between the fingers: both touch it and the gripper is not shut (a closed
        gripper pushing with the backs of both fingers does not count)."""
        return set(self.fingers) <= self.contact_bodies(i) and self.controller.opening() > 0.006

    def object_bottom_z(self, i: int) -> float:
        """Lowest point of the object's geoms (world z), exact for every primitive (a rolled ball's
        bounding box would reach below the table)."""
        m, d = self.model, self.data
        g = self._geoms[i]
        rz = d.geom_xmat[g][:, 6:9]  # world z component of each geom's local axes
        size, kind = m.geom_size[g], m.geom_type[g]
        reach = np.select(
            [kind == mujoco.mjtGeom.mjGEOM_BOX, kind == mujoco.mjtGeom.mjGEOM_SPHERE,
             kind == mujoco.mjtGeom.mjGEOM_CAPSULE, kind == mujoco.mjtGeom.mjGEOM_CYLINDER,
             kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID],
            [np.sum(np.abs(rz) * size, axis=1), size[:, 0],
             np.abs(rz[:, 2]) * size[:, 1] + size[:, 0],
             np.abs(rz[:, 2]) * size[:, 1] + size[:, 0] * np.sqrt(np.clip(1.0 - rz[:, 2] ** 2, 0.0, 1.0)),
             np.linalg.norm(rz * size, axis=1)],
            default=np.inf)
        return float(np.min(d.geom_xpos[g][:, 2] - reach))

    def on_table(self, i: int) -> bool:
        """Object i rests on the table top (not on the floor, not held up or stacked)."""
        t = self.built.table
        x, y, _ = self.object_pos(i)
        inside = t.near_edge < x < t.near_edge + t.depth and abs(y) < t.width / 2
        return bool(inside and abs(self.object_bottom_z(i) - self.table_z) < ON_TABLE_TOL)


    # -- rendering ---------------------------------------------------------------------------
    def render(self, camera: str = "front", width: int | None = None, height: int | None = None) -> np.ndarray:
        w = width or self.spec.camera.width
        h = height or self.spec.camera.height
        r = self._renderers.get((w, h))
        if r is None:
            r = self._renderers[(w, h)] = SceneRenderer(self.model, w, h)
        return r.render(self.data, camera)

    def close(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
