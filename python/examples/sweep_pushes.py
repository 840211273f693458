"""Push-recovery sweep of the ANYmal whole-body controller on a Dask cluster, timed on 1 and 2
worker processes (the scaling figure of docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 python/examples/sweep_pushes.py [SCHEDULER_ADDRESS]

With a scheduler address (tcp://host:8786) the same sweep runs on that cluster instead.
"""
import os
import sys
import time

import distributed

import rodyn.sweep

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "examples", "sim", "anymal_wbc.yaml")
VARIATIONS = [{"pushes.0.impulse": [0.0, y, 0.0]} for y in (4, 6, 8, 10, 12, 14, 16, 18)]


def run(client):
    t0 = time.perf_counter()
    rows = rodyn.sweep.sweep(client, SCENARIO, VARIATIONS, duration=5.5)
    return rows, time.perf_counter() - t0


def main():
    if len(sys.argv) > 1:
        with distributed.Client(sys.argv[1]) as client:
            rows, seconds = run(client)
        print(f"{len(rows)} runs in {seconds:.2f} s on {sys.argv[1]}")
        return
    times = {}
    for workers in (1, 2):
        with distributed.LocalCluster(n_workers=workers, processes=True, threads_per_worker=1,
                                      dashboard_address=None) as cluster, \
                distributed.Client(cluster) as client:
            client.submit(lambda: 0).result()  # workers up before the clock starts
            rows, times[workers] = run(client)
    for r in rows:
        print(f"push {r['pushes.0.impulse'][1]:5.1f} N·s: {r['status']}, "
              f"CoM error max {r['com_error_max']:.4f} m")
    print(f"1 worker {times[1]:.2f} s, 2 workers {times[2]:.2f} s: "
          f"speed-up {times[1] / times[2]:.2f}x")


if __name__ == "__main__":
    main()
