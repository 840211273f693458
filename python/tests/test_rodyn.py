"""rodyn's Python module against the C++ library's own identities and Pinocchio's values.

Run with Debian's interpreter: PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests
(ctest runs it as python.pytest).
"""
import gc
import json
import os
import threading

import numpy as np
import pytest

import rodyn

MODELS = os.environ.get(
    "RODYN_SHARED_MODELS_DIR",
    os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "models"))


def model(stem, floating=False):
    return rodyn.load_urdf(os.path.join(MODELS, stem + ".urdf"), floating_base=floating)


def state(m, seed):
    rng = np.random.default_rng(seed)
    return (rodyn.random_configuration(m, seed), rng.uniform(-1, 1, m.nv),
            rng.uniform(-1, 1, m.nv))


def test_inverse_and_forward_dynamics_agree():
    for stem, floating in [("panda", False), ("anymal", True), ("talos_reduced", True)]:
        m = model(stem, floating)
        d = rodyn.Data(m)
        q, u, a = state(m, 1)
        tau = rodyn.rnea(m, d, q, u, a)
        M = rodyn.crba(m, d, q)
        nle = rodyn.nonlinear_effects(m, d, q, u)
        np.testing.assert_allclose(tau, M @ a + nle, rtol=0, atol=1e-10 * max(1, abs(tau).max()))
        np.testing.assert_allclose(rodyn.aba(m, d, q, u, tau), a, rtol=0, atol=1e-9)
        np.testing.assert_allclose(rodyn.compute_minverse(m, d, q) @ M, np.eye(m.nv), atol=1e-10)


def test_derivatives_match_pinocchio_on_panda():
    m = model("panda")
    d = rodyn.Data(m)
    with open(os.path.join(MODELS, "..", "refs", "panda.json")) as f:
        ref = json.load(f)
    with open(os.path.join(MODELS, "..", "refs-ext", "panda.json")) as f:
        ext = json.load(f)
    worst = 0.0
    for s, e in zip(ref["samples"][:5], ext["samples"][:5]):
        q, v, a, tau = (np.array(s[k]) for k in ("q", "v", "a", "tau"))
        dq, dv = rodyn.rnea_derivatives(m, d, q, v, a)
        aq, av, at = rodyn.aba_derivatives(m, d, q, v, tau)
        for ours, theirs in [(dq, e["rnea_derivatives"]["dtau_dq"]),
                             (dv, e["rnea_derivatives"]["dtau_dv"]),
                             (aq, e["aba_derivatives"]["ddq_dq"]),
                             (av, e["aba_derivatives"]["ddq_dv"]),
                             (at, e["aba_derivatives"]["ddq_dtau"])]:
            theirs = np.array(theirs)
            worst = max(worst, abs(ours - theirs).max() / max(1.0, abs(theirs).max()))
    assert worst < 1e-9


def test_any_float64_layout_is_accepted():
    m = model("anymal", True)
    d = rodyn.Data(m)
    q, u, a = state(m, 2)
    ref = rodyn.rnea(m, d, q, u, a)
    strided = np.zeros((m.nv, 2))
    strided[:, 0] = u
    as_list = list(a)
    np.testing.assert_array_equal(rodyn.rnea(m, d, q, strided[:, 0], as_list), ref)
    np.testing.assert_array_equal(rodyn.rnea(m, d, q.astype(np.float64), u, np.asarray(a, order="F")), ref)


def test_views_are_read_only_live_and_keep_their_owner_alive():
    m = model("anymal", True)
    d = rodyn.Data(m)
    q, u, a = state(m, 3)
    tau = rodyn.rnea(m, d, q, u, a)
    view = d.tau
    assert not view.flags.writeable
    with pytest.raises(ValueError):
        view[0] = 1.0
    np.testing.assert_array_equal(view, tau)
    rodyn.rnea(m, d, q, 2 * u, a)
    assert not np.array_equal(view, tau)  # live: the next call overwrote it ...
    tau_again = rodyn.rnea(m, d, q, u, a)
    np.testing.assert_array_equal(tau, tau_again)  # ... the returned copy is not
    M = d.M
    del m, d
    gc.collect()
    assert np.isfinite(view).all() and view.shape == (18,)  # the base kept Data alive
    assert M.shape == (18, 18)


def test_errors_are_typed_and_keep_the_message():
    m = model("anymal", True)
    d = rodyn.Data(m)
    q, u, a = state(m, 4)
    with pytest.raises(rodyn.SizeError, match="expected a 1-D array of 19"):
        rodyn.rnea(m, d, q[:5], u, a)
    bad = q.copy()
    bad[3] = 3.0
    with pytest.raises(rodyn.DomainError, match="quaternion"):
        rodyn.rnea(m, d, bad, u, a)
    with pytest.raises(rodyn.NameError):
        m.frame_id("no_such_frame")
    with pytest.raises(rodyn.ParseError):
        rodyn.load_urdf(os.path.join(MODELS, "does_not_exist.urdf"))
    assert issubclass(rodyn.SingularInertiaError, rodyn.DomainError)
    assert issubclass(rodyn.Error, RuntimeError)


def test_quaternion_helpers_name_their_order():
    xyzw = np.array([0.1, 0.2, 0.3, 0.9])
    xyzw /= np.linalg.norm(xyzw)
    wxyz = rodyn.wxyz_from_xyzw(xyzw)
    np.testing.assert_array_equal(wxyz, [xyzw[3], xyzw[0], xyzw[1], xyzw[2]])
    np.testing.assert_array_equal(rodyn.xyzw_from_wxyz(wxyz), xyzw)
    C = rodyn.rotation_from_wxyz(wxyz)
    np.testing.assert_allclose(C @ C.T, np.eye(3), atol=1e-15)
    back = rodyn.wxyz_from_rotation(C)
    np.testing.assert_allclose(back * np.sign(back[0]), wxyz * np.sign(wxyz[0]), atol=1e-15)


def test_kinematics_and_configuration_space():
    m = model("panda")
    d = rodyn.Data(m)
    q, u, _ = state(m, 5)
    frame = m.frame_names[-1]
    p, C = rodyn.frame_placement(m, d, q, frame)
    J = rodyn.frame_jacobian(m, d, q, frame)
    h = 1e-6  # the linear rows give the frame origin's velocity
    p2, _ = rodyn.frame_placement(m, d, rodyn.integrate(m, q, u, h), frame)
    p1, _ = rodyn.frame_placement(m, d, rodyn.integrate(m, q, u, -h), frame)
    np.testing.assert_allclose((p2 - p1) / (2 * h), J[:3] @ u, atol=1e-8)
    np.testing.assert_allclose(rodyn.difference(m, q, rodyn.integrate(m, q, u, 0.3)), 0.3 * u,
                               atol=1e-12)


def test_batch_is_bit_identical_to_the_serial_loop_and_releases_the_gil():
    m = model("anymal", True)
    d = rodyn.Data(m)
    N = 50
    states = [state(m, 100 + i) for i in range(N)]
    Q = np.stack([s[0] for s in states])
    U = np.stack([s[1] for s in states])
    A = np.stack([s[2] for s in states])
    b = rodyn.BatchEvaluator(m, threads=2)
    assert b.threads == 2
    tau = b.rnea(Q, U, A)
    M = b.crba(Q)
    dq, du = b.rnea_derivatives(Q, U, A)
    ddu = b.aba(Q, U, tau)
    for i in range(N):
        np.testing.assert_array_equal(tau[i], rodyn.rnea(m, d, Q[i], U[i], A[i]))
        np.testing.assert_array_equal(M[i], rodyn.crba(m, d, Q[i]))
        sdq, sdu = rodyn.rnea_derivatives(m, d, Q[i], U[i], A[i])
        np.testing.assert_array_equal(dq[i], sdq)
        np.testing.assert_array_equal(du[i], sdu)
        np.testing.assert_array_equal(ddu[i], rodyn.aba(m, d, Q[i], U[i], tau[i]))
    # another Python thread runs while a batch computes (the GIL is released): it stamps the
    # time, and stamps well inside the batch call are impossible while the call holds the GIL
    import time
    stamps = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            stamps.append(time.perf_counter())

    t = threading.Thread(target=tick)
    big = np.repeat(Q, 2000, axis=0)  # 100,000 states
    bigU, bigT = np.repeat(U, 2000, axis=0), np.repeat(tau, 2000, axis=0)
    t.start()
    t0 = time.perf_counter()
    b.aba(big, bigU, bigT)
    t1 = time.perf_counter()
    stop.set()
    t.join()
    margin = 0.2 * (t1 - t0)
    inside = [s for s in stamps if t0 + margin < s < t1 - margin]
    assert len(inside) > 100, (t1 - t0, len(stamps))
    with pytest.raises(rodyn.SizeError):
        b.rnea(Q[:, :5], U, A)
    with pytest.raises(rodyn.DomainError, match="sample 3"):
        bad = Q.copy()
        bad[3, 3] = 2.0
        b.aba(bad, U, tau)


EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "sim")


def test_simulate_runs_a_scenario_like_the_cli():
    summary, log = rodyn.simulate(os.path.join(EXAMPLES, "anymal_wbc.yaml"), duration=0.5)
    assert summary["status"] == "completed"
    assert summary["steps"] == 500
    t = log["t"]
    assert len(t) == 501 and abs(t[-1] - 0.5) < 1e-12
    assert "ctrl:qp_time" in log and np.all(log["ctrl:qp_failed"] == 0)
    flight, flog = rodyn.simulate(os.path.join(EXAMPLES, "quadrotor_figure8.yaml"), duration=1.0)
    assert flight["status"] == "completed" and len(next(iter(flog.values()))) > 10
    with pytest.raises(rodyn.ParseError, match="controller.type"):
        rodyn.simulate_text("model: ../../../shared/models/panda.urdf\nduration: 1\n"
                            "dt: 0.001\ncontroller: {type: pid9}\n", EXAMPLES)


def test_sweep_variations_match_direct_runs():
    import rodyn.sweep as sw
    path = os.path.join(EXAMPLES, "anymal_wbc.yaml")
    with open(path) as f:
        text = f.read()
    rows = [sw.run_variation(text, EXAMPLES, {"controller.gains.com": w}, 0.3) for w in (6.0, 8.0)]
    assert [r["controller.gains.com"] for r in rows] == [6.0, 8.0]
    assert all(r["status"] == "completed" for r in rows)
    assert rows[0]["com_error_max"] != rows[1]["com_error_max"]  # the override took effect
    summary, _ = rodyn.simulate_text(sw.variation_text(text, {"controller.gains.com": 8.0}),
                                     EXAMPLES, 0.3)
    assert sw.summarize(summary)["com_error_max"] == rows[1]["com_error_max"]


def test_sweep_on_a_local_dask_cluster_of_processes():
    import distributed
    import rodyn.sweep as sw
    path = os.path.join(EXAMPLES, "anymal_wbc.yaml")
    variations = [{"pushes.0.impulse": [0.0, y, 0.0]} for y in (5.0, 10.0, 15.0, 20.0)]
    with distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        rows = sw.sweep(client, path, variations, duration=4.5)
    with open(path) as f:
        text = f.read()
    assert len(rows) == 4
    for v, r in zip(variations, rows):
        assert r["status"] == "completed"
        assert r == sw.run_variation(text, EXAMPLES, v, 4.5)  # the same numbers, run here


def test_the_type_declarations_name_exactly_what_the_module_defines():
    import ast
    import rodyn._rodyn as ext
    path = os.path.join(os.path.dirname(__file__), "..", "rodyn", "_rodyn.pyi")
    with open(path) as f:
        tree = ast.parse(f.read())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    defined = {n for n in dir(ext) if not n.startswith("_")}
    assert declared == defined
    for cls in ("Model", "Data", "BatchEvaluator"):
        node = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == cls)
        names = {getattr(b, "name", None) for b in node.body} | {
            b.target.id for b in node.body if isinstance(b, ast.AnnAssign)}
        members = {n for n in dir(getattr(ext, cls)) if not n.startswith("_")}
        assert members <= names, (cls, members - names)
