"""Time fmpy's Python loop over the FMUs of a metachron scenario: FMU2Slave's doStep, getReal
and setReal in the Gauss-Seidel exchange of `metachron run` (that of examples/fmpy/couple.py,
with the value references of every call worked out once before the loop), recording nothing.
Prints one JSON object: steps, loop_seconds (best of --repeat runs, each on fresh instances)
and the Real values set and read per step.

    python examples/fmpy/overhead.py SCENARIO.toml [--repeat 3]

scripts/master-overhead.sh runs it beside `metachron run` on the same FMUs and steps
(docs/coupling.md "Benchmarks through the master"). Real variables and
`algorithm = "gauss-seidel"` only.
"""

import argparse
import json
import os
import sys
import time
import tomllib

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def build(scenario, base):
    """The instances and, per instance, the calls of a step and of the exchange."""
    instances = []
    for e in scenario["fmu"]:
        path = os.path.join(base, e["path"])
        md = read_model_description(path)
        fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=extract(path),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=e["name"],
        )
        variables = {v.name: v for v in md.modelVariables}
        outputs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        depends = set()
        for unknown in md.outputs:
            deps = unknown.dependencies
            if deps is None:
                deps = [v for v in md.modelVariables if v.causality == "input"]
            depends |= {d.name for d in deps}
        instances.append({
            "name": e["name"], "fmu": fmu, "variables": variables, "outputs": outputs,
            "output_vrs": [variables[n].valueReference for n in outputs], "depends": depends,
            "parameters": e.get("parameters", {}), "values": {},
        })
    by_name = {i["name"]: i for i in instances}
    connections = []
    for c in scenario.get("connection", []):
        fi, fv = c["from"].split(".", 1)
        ti, tv = c["to"].split(".", 1)
        connections.append((by_name[fi], fv, by_name[ti], tv))
    if scenario.get("auto_connect", True):
        for dst in instances:
            for name, v in dst["variables"].items():
                if v.causality != "input" or v.type != "Real":
                    continue
                if any(c[2] is dst and c[3] == name for c in connections):
                    continue
                sources = [s for s in instances if s is not dst and name in s["outputs"]]
                if len(sources) == 1:
                    connections.append((sources[0], name, dst, name))
                elif len(sources) > 1:
                    sys.exit("ambiguous automatic connection to %s.%s" % (dst["name"], name))
    for i in instances:
        i["inputs"] = [c for c in connections if c[2] is i]
    return instances, by_name


def run(scenario, base):
    instances, by_name = build(scenario, base)
    coupling = scenario.get("coupling", {})
    if coupling.get("algorithm", "gauss-seidel") != "gauss-seidel":
        sys.exit("overhead.py implements algorithm = \"gauss-seidel\" only")
    order = [by_name[n] for n in coupling.get("order", [i["name"] for i in instances])]
    start = float(scenario.get("start_time", 0.0))
    stop = float(scenario["stop_time"])
    step = float(scenario["step"])

    def feeds(i, c):
        return c[3] in i["depends"]

    exchange_order, placed = [], set()
    while len(exchange_order) < len(instances):
        for i in instances:
            if i["name"] in placed:
                continue
            if all(c[0]["name"] in placed or c[0] is i for c in i["inputs"] if feeds(i, c)):
                break
        else:
            i = next(i for i in instances if i["name"] not in placed)
        exchange_order.append(i)
        placed.add(i["name"])
    position = {i["name"]: k for k, i in enumerate(exchange_order)}
    for i in instances:
        i["feedthrough"] = any(feeds(i, c) for c in i["inputs"])
        i["early"] = [c for c in i["inputs"] if position[c[0]["name"]] < position[i["name"]]]
        i["late"] = [c for c in i["inputs"] if position[c[0]["name"]] >= position[i["name"]]]
        for key in ("inputs", "early", "late"):
            i[key + "_vrs"] = [i["variables"][c[3]].valueReference for c in i[key]]
            i[key + "_src"] = [(c[0]["values"], c[1]) for c in i[key]]

    counts = {"set": 0, "get": 0}

    def set_inputs(i, key):
        vrs = i[key + "_vrs"]
        if vrs:
            i["fmu"].setReal(vrs, [values[name] for values, name in i[key + "_src"]])
            counts["set"] += len(vrs)

    def read(i):
        if i["output_vrs"]:
            i["values"].update(zip(i["outputs"], i["fmu"].getReal(i["output_vrs"])))
            counts["get"] += len(i["output_vrs"])

    def exchange(fresh):
        for i in exchange_order:
            set_inputs(i, "early")
            if i["feedthrough"] or not fresh.get(i["name"], False):
                read(i)
        for i in exchange_order:
            set_inputs(i, "late")

    for i in instances:
        fmu = i["fmu"]
        fmu.instantiate()
        fmu.setupExperiment(startTime=start, stopTime=stop)
        for name, value in i["parameters"].items():
            fmu.setReal([i["variables"][name].valueReference], [float(value)])
        fmu.enterInitializationMode()
    for i in instances:
        i["fmu"].exitInitializationMode()
    exchange({})

    n = (stop - start) / step
    points = round(n) if abs(n - round(n)) <= 1e-9 * max(round(n), 1) else int(n) + 1
    counts["set"] = counts["get"] = 0
    t_start = time.perf_counter()
    for k in range(points):
        t0 = start + k * step
        t1 = stop if k + 1 >= points else start + (k + 1) * step
        fresh = {}
        for j, i in enumerate(order):
            if j > 0:
                set_inputs(i, "inputs")
            i["fmu"].doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
            read(i)
            fresh[i["name"]] = True
        exchange(fresh)
    seconds = time.perf_counter() - t_start
    for i in instances:
        i["fmu"].terminate()
        i["fmu"].freeInstance()
    return points, seconds, counts["set"] / points, counts["get"] / points


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    with open(args.scenario, "rb") as f:
        scenario = tomllib.load(f)
    base = os.path.dirname(os.path.abspath(args.scenario))
    best = None
    for _ in range(args.repeat):
        steps, seconds, sets, gets = run(scenario, base)
        best = seconds if best is None else min(best, seconds)
    print(json.dumps({"steps": steps, "loop_seconds": best, "set_per_step": sets, "get_per_step": gets}))


if __name__ == "__main__":
    main()
