"""Couple the FMUs of a metachron scenario with fmpy's FMU2Slave, Gauss-Seidel, the same
way `metachron` does, and write the results as CSV (same columns as metachron's results.csv).

    python examples/fmpy/couple.py SCENARIO.toml --out fmpy.csv

The scenario is read with the same meaning as in `metachron` (docs/scenario.md): FMU paths
relative to the scenario file, parameters, explicit connections plus automatic wiring of
same-name outputs to inputs, the time grid t_n = start_time + n * step (last point at
stop_time), `coupling.order`. Only `algorithm = "gauss-seidel"` is supported here.

The calling sequence mirrors metachron's: setupExperiment, parameters, enter/exit
initialization mode, then the initial exchange at start_time in an order where the sources of
direct-feedthrough inputs come first; each step: the instances in `order` each take the new
outputs of those stepped before them, step, and are read; then the exchange at t + h.
"""

import argparse
import csv
import os
import sys
import tomllib

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class Instance:
    def __init__(self, name, path, parameters):
        self.name = name
        self.md = read_model_description(path)
        self.unzipdir = extract(path)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.parameters = parameters
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.output_vrs = [v.valueReference for v in self.outputs]
        # outputs with direct feedthrough from an input (ModelStructure/Outputs dependencies)
        indices = {id(v): i + 1 for i, v in enumerate(self.md.modelVariables)}
        self.depends = {}
        for unknown in self.md.outputs:
            deps = unknown.dependencies
            if deps is None:
                deps = [v for v in self.md.modelVariables if v.causality == "input"]
            self.depends[unknown.variable.name] = {d.name for d in deps}
        self.values = {}

    def read(self):
        if self.output_vrs:
            for v, x in zip(self.outputs, self.fmu.getReal(self.output_vrs)):
                self.values[v.name] = x


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()

    with open(args.scenario, "rb") as f:
        scenario = tomllib.load(f)
    base = os.path.dirname(os.path.abspath(args.scenario))
    coupling = scenario.get("coupling", {})
    if coupling.get("algorithm", "gauss-seidel") != "gauss-seidel":
        sys.exit("couple.py implements algorithm = \"gauss-seidel\" only")
    start = float(scenario.get("start_time", 0.0))
    stop = float(scenario["stop_time"])
    step = float(scenario["step"])

    instances = [
        Instance(e["name"], os.path.join(base, e["path"]), e.get("parameters", {}))
        for e in scenario["fmu"]
    ]
    by_name = {i.name: i for i in instances}
    order = [by_name[n] for n in coupling.get("order", [i.name for i in instances])]

    # connections: (source instance, output name, destination instance, input name)
    connections = []
    for c in scenario.get("connection", []):
        fi, fv = c["from"].split(".", 1)
        ti, tv = c["to"].split(".", 1)
        connections.append((by_name[fi], fv, by_name[ti], tv))
    if scenario.get("auto_connect", True):
        for dst in instances:
            for v in dst.md.modelVariables:
                if v.causality != "input" or v.type != "Real":
                    continue
                if any(c[2] is dst and c[3] == v.name for c in connections):
                    continue
                sources = [s for s in instances if s is not dst and any(o.name == v.name for o in s.outputs)]
                if len(sources) == 1:
                    connections.append((sources[0], v.name, dst, v.name))
                elif len(sources) > 1:
                    sys.exit("ambiguous automatic connection to %s.%s" % (dst.name, v.name))
    inputs_of = {i.name: [c for c in connections if c[2] is i] for i in instances}

    def feedthrough(dst, name):
        return any(name in deps for deps in dst.depends.values())

    # exchange order: sources of feedthrough inputs first (ties by file order)
    exchange_order, placed = [], set()
    while len(exchange_order) < len(instances):
        for i in instances:
            if i.name in placed:
                continue
            if all(c[0].name in placed or c[0] is i for c in inputs_of[i.name] if feedthrough(i, c[3])):
                break
        else:
            i = next(i for i in instances if i.name not in placed)
        exchange_order.append(i)
        placed.add(i.name)
    position = {i.name: k for k, i in enumerate(exchange_order)}
    has_feedthrough = {
        i.name: any(feedthrough(i, c[3]) for c in inputs_of[i.name]) for i in instances
    }

    def set_inputs(dst, conns):
        if conns:
            vrs = [dst.variables[c[3]].valueReference for c in conns]
            dst.fmu.setReal(vrs, [c[0].values[c[1]] for c in conns])

    def exchange(fresh):
        for i in exchange_order:
            early = [c for c in inputs_of[i.name] if position[c[0].name] < position[i.name]]
            set_inputs(i, early)
            if has_feedthrough[i.name] or not fresh.get(i.name, False):
                i.read()
        for i in exchange_order:
            late = [c for c in inputs_of[i.name] if position[c[0].name] >= position[i.name]]
            set_inputs(i, late)

    for i in instances:
        i.fmu.instantiate()
        i.fmu.setupExperiment(startTime=start, stopTime=stop)
        for name, value in i.parameters.items():
            v = i.variables[name]
            if v.type == "Real":
                i.fmu.setReal([v.valueReference], [float(value)])
            elif v.type in ("Integer", "Enumeration"):
                i.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                i.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                # As in metachron run: {out} stands for the output folder (here the folder
                # of the --out file).
                folder = os.path.dirname(os.path.abspath(args.out))
                i.fmu.setString([v.valueReference], [str(value).replace("{out}", folder)])
        i.fmu.enterInitializationMode()
    for i in instances:
        i.fmu.exitInitializationMode()
    exchange({})

    output = scenario.get("output", {})
    columns = output.get("variables")
    if columns is None:
        columns = ["%s.%s" % (i.name, v.name) for i in instances for v in i.outputs]
    columns = [c.split(".", 1) for c in columns]
    every = int(output.get("every", 1))

    n = (stop - start) / step
    points = round(n) if abs(n - round(n)) <= 1e-9 * max(round(n), 1) else int(n) + 1

    def time_at(k):
        return stop if k >= points else start + k * step

    with open(args.out, "w", newline="") as out:
        # csv quotes names with commas such as `cilium[1].r[2,1]`, like metachron's results.csv
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["time"] + ["%s.%s" % (a, b) for a, b in columns])

        def row(t):
            writer.writerow([repr(t)] + [repr(by_name[a].values[b]) for a, b in columns])

        row(start)
        for k in range(points):
            t0, t1 = time_at(k), time_at(k + 1)
            h = t1 - t0
            fresh = {}
            for j, i in enumerate(order):
                if j > 0:
                    set_inputs(i, inputs_of[i.name])
                i.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
                i.read()
                fresh[i.name] = True
            exchange(fresh)
            if (k + 1) % every == 0 or k + 1 == points:
                row(t1)

    for i in instances:
        i.fmu.terminate()
        i.fmu.freeInstance()


if __name__ == "__main__":
    main()
