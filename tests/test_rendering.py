"""SceneRenderer (one GL context per process, seawave_sim/rendering.py) draws what mujoco.Renderer
draws, pixel for pixel, for scenes alive at the same time and for scenes built after others closed."""

import mujoco
import numpy as np
import pytest

from seawave_sim.benchmark.protocol import protocol_episodes
from seawave_sim.rendering import SceneRenderer
from seawave_sim.scene_gen import complete_episode
from seawave_sim.scene import Camera
from seawave_sim.sim import Simulation

SIZE = 96


def _reference(sim: Simulation, camera: str) -> np.ndarray:
    r = mujoco.Renderer(sim.model, height=SIZE, width=SIZE)
    try:
        r.update_scene(sim.data, camera=camera)
        return r.render().copy()
    finally:
        r.close()


def _sims(n: int) -> list[Simulation]:
    specs = protocol_episodes("level_2", n)
    return [Simulation(complete_episode(s, k, camera=Camera(SIZE, SIZE, True)).scene) for k, s in enumerate(specs)]


def test_shared_context_renders_mujoco_renderers_pixels_for_interleaved_scenes():
    sims = _sims(3)
    rng = np.random.default_rng(0)
    try:
        for _ in range(3):
            for sim in sims:  # three live scenes, each with its own MjrContext in one GL context
                sim.control_step(rng.uniform(-0.5, 0.5, 7).astype(np.float32))
                for cam in ("front", "wrist"):
                    img = sim.render(cam, SIZE, SIZE)
                    assert img.shape == (SIZE, SIZE, 3) and img.dtype == np.uint8
                    np.testing.assert_array_equal(img, _reference(sim, cam))
        a, b = sims[0].render("front", SIZE, SIZE), sims[1].render("front", SIZE, SIZE)
        assert (a != b).any(), "different scenes must not share a framebuffer's picture"
    finally:
        for sim in sims:
            sim.close()
    late = _sims(1)[0]  # a scene built after the others freed their contexts
    try:
        np.testing.assert_array_equal(late.render("front", SIZE, SIZE), _reference(late, "front"))
    finally:
        late.close()


def test_unknown_camera_and_oversized_image_name_the_limits():
    sim = _sims(1)[0]
    try:
        with pytest.raises(ValueError, match="unknown camera 'side'.*front"):
            sim.render("side", SIZE, SIZE)
        with pytest.raises(ValueError, match="offscreen buffer"):
            SceneRenderer(sim.model, 5000, 64)
        r = SceneRenderer(sim.model, SIZE, SIZE)
        r.close()
        with pytest.raises(RuntimeError, match="after close"):
            r.render(sim.data, "front")
    finally:
        sim.close()
