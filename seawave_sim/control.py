"""End-effector delta control: a 7-d action -> joint position targets by damped least-squares IK.

Action (robot base frame): (dx, dy, dz) in metres, (droll, dpitch, dyaw) in radians as a rotation
about the base x, y, z axes applied to the current TCP orientation, and a gripper command in
[0, 1] (target opening as a fraction of the 8 cm stroke: 1 = open, 0 = closed).

The commanded target pose is integrated from the previous target (so holding still with a
zero action does not sag under a payload), but kept within a short leash of the measured pose
so that a blocked arm never winds up a large error.

State: (x, y, z, roll, pitch, yaw, gripper opening in m) of the TCP. The orientation is given
relative to the top-down grasp orientation (fingers pointing down, closing along the base y
axis), as extrinsic x-y-z Euler angles of R_tcp @ R_down^T: zero in the canonical pose, so the
angles never wrap around +-pi in normal tabletop use.
"""

from __future__ import annotations

import mujoco
import numpy as np

from seawave_sim import robot

MAX_DPOS = 0.05  # m per control step (0.5 m/s at 10 Hz)
MAX_DROT = 0.25  # rad per control step
ACTION_LOW = np.array([-MAX_DPOS] * 3 + [-MAX_DROT] * 3 + [0.0], dtype=np.float32)
ACTION_HIGH = np.array([MAX_DPOS] * 3 + [MAX_DROT] * 3 + [1.0], dtype=np.float32)
R_DOWN = np.diag([1.0, -1.0, -1.0])  # TCP orientation of robot.Q_HOME
LEASH_POS, LEASH_ROT = 0.06, 0.4
# What an expert's rotation command is the step from: the measured TCP orientation, or the
# controller's commanded target orientation (which the actions integrate).
ORIENTATION_REFERENCES = ("measured", "commanded")
# Where the TCP may be commanded (m, base frame); the floor is raised to the table top + 4 mm
# (the fingertips reach 2 mm below the TCP) by the simulation, which knows the table.
TCP_BOUNDS_LOW = np.array([0.15, -0.55, -0.1])
TCP_BOUNDS_HIGH = np.array([0.85, 0.55, 0.65])


def rot_x(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def euler_to_matrix(rpy) -> np.ndarray:
    """Extrinsic x-y-z (roll about x, then pitch about y, then yaw about z, all fixed axes)."""
    return rot_z(rpy[2]) @ rot_y(rpy[1]) @ rot_x(rpy[0])


def matrix_to_euler(R) -> np.ndarray:
    pitch = np.arcsin(np.clip(-R[2, 0], -1.0, 1.0))
    if abs(R[2, 0]) < 1 - 1e-9:
        roll = np.arctan2(R[2, 1], R[2, 2])
        yaw = np.arctan2(R[1, 0], R[0, 0])
    else:  # gimbal lock: put everything in yaw
        roll = 0.0
        yaw = np.arctan2(-R[0, 1], R[1, 1])
    return np.array([roll, pitch, yaw])


def rotvec_error(R_target, R) -> np.ndarray:
    """Axis-angle vector (world frame) that rotates R onto R_target."""
    E = R_target @ R.T
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, E.flatten())
    vel = np.empty(3)
    mujoco.mju_quat2Vel(vel, quat, 1.0)
    return vel


class EndEffectorController:
    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, z_floor: float = -0.1):
        self.model, self.data = model, data
        self.low = TCP_BOUNDS_LOW.copy()
        self.low[2] = z_floor
        self.scratch = mujoco.MjData(model)
        self.tcp = model.site("tcp").id
        self.qadr = np.array([model.joint(j).qposadr[0] for j in robot.ARM_JOINTS])
        self.dadr = np.array([model.joint(j).dofadr[0] for j in robot.ARM_JOINTS])
        self.finger_qadr = model.joint("finger_left").qposadr[0]
        self.arm_act = np.array([model.actuator(f"act{i}").id for i in range(1, 8)])
        self.grip_act = model.actuator("act_gripper").id
        self._jacp = np.zeros((3, model.nv))
        self._jacr = np.zeros((3, model.nv))
        self.reset()

    # -- measured state ------------------------------------------------------------------
    def tcp_pose(self, data: mujoco.MjData | None = None) -> tuple[np.ndarray, np.ndarray]:
        d = data or self.data
        return d.site_xpos[self.tcp].copy(), d.site_xmat[self.tcp].reshape(3, 3).copy()

    def opening(self) -> float:
        return float(2.0 * self.data.qpos[self.finger_qadr])

    def state(self) -> np.ndarray:
        pos, R = self.tcp_pose()
        rpy = matrix_to_euler(R @ R_DOWN.T)
        return np.concatenate([pos, rpy, [self.opening()]]).astype(np.float32)

    # -- commands ------------------------------------------------------------------------
    def reset(self) -> None:
        self.target_pos, self.target_R = self.tcp_pose()
        self.q_target = self.data.qpos[self.qadr].copy()

    def apply(self, action: np.ndarray) -> None:
        a = np.clip(np.asarray(action, dtype=np.float64), ACTION_LOW, ACTION_HIGH)
        pos, R = self.tcp_pose()
        tp = np.clip(self.target_pos + a[:3], self.low, TCP_BOUNDS_HIGH)
        off = tp - pos
        n = np.linalg.norm(off)
        if n > LEASH_POS:
            tp = pos + off * (LEASH_POS / n)
        tR = euler_to_matrix(a[3:6]) @ self.target_R
        err = rotvec_error(tR, R)
        ang = np.linalg.norm(err)
        if ang > LEASH_ROT:  # pull the target back toward the measured orientation
            q = np.empty(4)
            mujoco.mju_axisAngle2Quat(q, err / ang, LEASH_ROT)
            m = np.empty(9)
            mujoco.mju_quat2Mat(m, q)
            tR = m.reshape(3, 3) @ R
        self.target_pos, self.target_R = tp, tR
        self.q_target = self.solve_ik(tp, tR, self.data.qpos[self.qadr])
        self.data.ctrl[self.arm_act] = self.q_target
        self.data.ctrl[self.grip_act] = a[6] * robot.MAX_OPENING / 2

    def solve_ik(self, pos, R, q0, iters: int = 4, damping: float = 0.05) -> np.ndarray:
        """Damped least squares on a scratch copy, with a null-space pull toward the ready pose."""
        m, d = self.model, self.scratch
        q = q0.copy()
        for _ in range(iters):
            d.qpos[self.qadr] = q
            mujoco.mj_kinematics(m, d)
            mujoco.mj_comPos(m, d)
            mujoco.mj_jacSite(m, d, self._jacp, self._jacr, self.tcp)
            J = np.vstack([self._jacp[:, self.dadr], self._jacr[:, self.dadr]])
            e = np.concatenate([pos - d.site_xpos[self.tcp], rotvec_error(R, d.site_xmat[self.tcp].reshape(3, 3))])
            JJt = J @ J.T + damping**2 * np.eye(6)
            Jpinv = J.T @ np.linalg.solve(JJt, np.eye(6))
            null = (np.eye(7) - Jpinv @ J) @ (0.1 * (robot.Q_HOME - q))
            q = np.clip(q + Jpinv @ e + null, robot.Q_MIN, robot.Q_MAX)
        return q
