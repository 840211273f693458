"""Run under valgrind by ctest (python.lifetime_valgrind): views and arrays used after their
Model and Data were deleted must read valid memory (valgrind reports any invalid read, from
rodyn's code or NumPy's)."""
import gc
import os
import sys

import numpy as np

import rodyn

models = os.environ["RODYN_SHARED_MODELS_DIR"]
m = rodyn.load_urdf(os.path.join(models, "anymal.urdf"), floating_base=True)
d = rodyn.Data(m)
q = rodyn.random_configuration(m, 1)
rodyn.rnea(m, d, q, np.ones(m.nv), np.zeros(m.nv))
rodyn.crba(m, d, q)
tau, M = d.tau, d.M
expected = float(tau.sum()), float(M.sum())
del m, d
gc.collect()
for _ in range(3):  # churn the allocator: freed memory would be reused now
    junk = [rodyn.Data(rodyn.load_urdf(os.path.join(models, "panda.urdf"))) for _ in range(5)]
    del junk
    gc.collect()
assert (float(tau.sum()), float(M.sum())) == expected
b = rodyn.BatchEvaluator(rodyn.load_urdf(os.path.join(models, "panda.urdf")), threads=2)
out = b.crba(np.stack([np.zeros(9)] * 4))
del b
gc.collect()
assert out.shape == (4, 9, 9) and np.isfinite(out).all()
print("lifetime ok")
sys.exit(0)
