import os

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
# One OpenMP thread per test process (read when torch is first imported), as `make test` and our
# CLIs choose (seawave_sim/threads.py), also when pytest is run by hand: two xdist workers with
# torch's default pool thrash on 2 cores (75 policy tests: over 12 minutes against 30 s).
os.environ.setdefault("OMP_NUM_THREADS", "1")
