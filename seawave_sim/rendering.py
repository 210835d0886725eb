"""Offscreen RGB rendering that keeps its GL context for the life of the process.

`mujoco.Renderer` makes a GL context per instance, and in software rendering (llvmpipe) the first
MjrContext of a fresh GL context costs ~90 ms (shader compilation) plus ~30 ms for a 10 000-geom
MjvScene. SeaWave compiles a new model every episode, so a Renderer per episode spent ~0.15 s of
each reset (measured, BENCHMARKS.md). Here one GL context per (process, image size) serves every
scene; a scene only builds its own MjrContext (~8 ms: its textures) and a scene buffer sized to the
model. The pixels are mujoco.Renderer's (`tests/test_rendering.py` compares them).
"""

from __future__ import annotations

import os

import mujoco
import numpy as np
from mujoco.rendering.classic import gl_context

_CONTEXTS: dict[tuple[int, int], object] = {}
_OWNER_PID: int | None = None
# mjv_updateScene adds one visual geom per model geom (sites, lights, frames are off by default);
# the margin covers decor a future option might turn on. Too few drops geoms (warns); too many
# costs allocation time, paid per scene.
_SCENE_GEOM_MARGIN = 256


def _context(width: int, height: int):
    """This process's GL context for the size. A context made before a fork belongs to the parent
    (a child that used it could hang in Mesa's locks), so a new process starts afresh."""
    global _OWNER_PID
    if _OWNER_PID != os.getpid():
        _CONTEXTS.clear()  # the parent's: not ours to free
        _OWNER_PID = os.getpid()
    ctx = _CONTEXTS.get((width, height))
    if ctx is None:
        if gl_context.GLContext is None:
            raise RuntimeError("MuJoCo has no OpenGL backend here; set MUJOCO_GL=egl (headless) or osmesa")
        ctx = _CONTEXTS[(width, height)] = gl_context.GLContext(width, height)
    return ctx


class SceneRenderer:
    """RGB images of one model's fixed cameras at one size."""

    def __init__(self, model: mujoco.MjModel, width: int, height: int):
        off = model.vis.global_
        if width > off.offwidth or height > off.offheight:
            raise ValueError(f"image {width}x{height} exceeds the model's offscreen buffer "
                             f"{off.offwidth}x{off.offheight} (<visual><global offwidth/offheight>)")
        self.model, self.width, self.height = model, width, height
        self._gl = _context(width, height)
        self._gl.make_current()
        self._scene = mujoco.MjvScene(model=model, maxgeom=model.ngeom + _SCENE_GEOM_MARGIN)
        self._option = mujoco.MjvOption()
        self._mjr = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150.value)
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._cameras: dict[str, mujoco.MjvCamera] = {}

    def _camera(self, name: str) -> mujoco.MjvCamera:
        cam = self._cameras.get(name)
        if cam is None:
            cid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, name)
            if cid < 0:
                names = [self.model.camera(i).name for i in range(self.model.ncam)]
                raise ValueError(f"unknown camera {name!r}; this scene has {names}")
            cam = self._cameras[name] = mujoco.MjvCamera()
            cam.type, cam.fixedcamid = mujoco.mjtCamera.mjCAMERA_FIXED, cid
        return cam

    def render(self, data: mujoco.MjData, camera: str) -> np.ndarray:
        if self._mjr is None:
            raise RuntimeError("render called after close")
        mujoco.mjv_updateScene(self.model, data, self._option, None, self._camera(camera),
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        self._gl.make_current()
        # several scenes share the GL context: bind this scene's offscreen framebuffer each time
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._mjr)
        mujoco.mjr_render(self._rect, self._scene, self._mjr)
        rgb = np.empty((self.height, self.width, 3), dtype=np.uint8)
        mujoco.mjr_readPixels(rgb, None, self._rect, self._mjr)
        return np.ascontiguousarray(rgb[::-1])  # OpenGL's rows run bottom-up

    def close(self) -> None:
        if self._mjr is not None:
            self._gl.make_current()
            self._mjr.free()
            self._mjr = None
