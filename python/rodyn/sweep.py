"""Parameter sweeps and Monte-Carlo runs of scenarios on a Dask cluster.

    from dask.distributed import Client
    import rodyn.sweep
    client = Client("tcp://scheduler:8786")          # a multi-machine cluster, or
    client = Client(LocalCluster(n_workers=2, processes=True, threads_per_worker=1))
    rows = rodyn.sweep.sweep(client, "examples/sim/anymal_wbc.yaml",
                             [{"pushes.0.impulse": [0, y, 0]} for y in (5, 10, 15)],
                             duration=5.0)

Each variation is the scenario's YAML with some fields replaced (dotted paths, list indices as
numbers: "controller.gains.com", "pushes.0.impulse"); it runs in a worker process, which loads
its own Model from the URDF (no Model crosses the network: only YAML text goes out and the
summaries come back). No scheduler is written here: Dask distributes the tasks.
"""
import copy
import os

import yaml

from . import _rodyn


def set_path(tree, path, value):
    """tree with the field at the dotted path replaced by value (a copy; missing maps made)."""
    tree = copy.deepcopy(tree)
    node = tree
    keys = path.split(".")
    for k in keys[:-1]:
        if isinstance(node, list):
            node = node[int(k)]
        else:
            node = node.setdefault(k, {})
    last = keys[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return tree


def variation_text(text, overrides):
    """The scenario YAML text with the overrides ({dotted path: value}) applied."""
    tree = yaml.safe_load(text)
    for path, value in overrides.items():
        tree = set_path(tree, path, value)
    return yaml.safe_dump(tree, sort_keys=False)


def summarize(summary):
    """The figures a sweep table keeps: status, steps, max |tau|, each tracking statistic's RMS
    and max, and the energy gain."""
    row = {"status": summary.get("status"), "steps": summary.get("steps"),
           "max_abs_tau": summary.get("max_abs_tau")}
    for t in summary.get("tracking", []):
        row[t["name"] + "_rms"] = t["rms"]
        row[t["name"] + "_max"] = t["max_abs"]
    energy = summary.get("energy") or {}
    if "max_gain" in energy:
        row["energy_gain"] = energy["max_gain"]
    return row


def run_variation(text, base_dir, overrides, duration=0.0):
    """Runs one variation (in whatever process calls it) and returns its table row."""
    summary, _ = _rodyn.simulate_text(variation_text(text, overrides), base_dir, duration)
    row = dict(overrides)
    row.update(summarize(summary))
    return row


def sweep(client, scenario, variations, duration=0.0):
    """Maps the variations of a scenario file over a dask.distributed Client; returns the rows
    (one dict per variation, in order: the overrides and the summary figures)."""
    with open(scenario) as f:
        text = f.read()
    base_dir = os.path.dirname(os.path.abspath(scenario))
    futures = [client.submit(run_variation, text, base_dir, v, duration, pure=False)
               for v in variations]
    return client.gather(futures)
