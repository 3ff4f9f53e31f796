"""Couple a structural and a fluid FMU of the cilia interface with fmpy's FMU2Slave, by
Gauss-Seidel in the paper's order, the way `metachron` does, and write the results as CSV
with the same columns as metachron's results.csv.

    python examples/fmpy/couple_cilia.py examples/scenarios/cilia-beat.toml --out fmpy.csv

The scenario (docs/scenario.md) must have the shape of examples/scenarios/cilia-beat.toml:
two instances, `coupling.algorithm = "gauss-seidel"` with `coupling.order` naming the
structure first, automatic wiring (no [[connection]] entries). FMU paths are relative to the
scenario file; parameters and input start values are set before initialization. Unlike the
generic examples/fmpy/couple.py this script knows the cilia interface (docs/interface.md):

- the structure outputs node positions `cilium[i].r[j,a]` and velocities `cilium[i].v[j,a]`,
  the fluid takes them and outputs `Frest`, `R` (and `F`), which the structure takes;
- the fluid's outputs follow its inputs at once (direct feedthrough), the structure's do not.

Calling sequence (the same as metachron's): instantiate, setupExperiment, parameters,
enter/exit initialization mode; the initial exchange at start_time, structure outputs to the
fluid, then fluid outputs to the structure. Each communication step t -> t + h:
structure.doStep(t, h), its new outputs to the fluid, fluid.doStep(t, h), its outputs (now at
the new positions and velocities) to the structure; a row is written every `output.every`
steps and at the end. The time grid is t_n = start_time + n * step, the last point at
stop_time.
"""

import argparse
import os
import sys
import tomllib

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


class Instance:
    """One FMU instance: its Real outputs and inputs by name, and the latest output values."""

    def __init__(self, entry, base):
        self.name = entry["name"]
        path = os.path.join(base, entry["path"])
        self.md = read_model_description(path)
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=extract(path),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.parameters = entry.get("parameters", {})
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.inputs = [v for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]
        self.output_vrs = [v.valueReference for v in self.outputs]
        self.values = {}

    def start(self, start_time, stop_time):
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        for name, value in self.parameters.items():
            v = self.variables[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [int(value)])
            else:
                self.fmu.setString([v.valueReference], [str(value)])
        self.fmu.enterInitializationMode()

    def read(self):
        for v, x in zip(self.outputs, self.fmu.getReal(self.output_vrs)):
            self.values[v.name] = x


class Wire:
    """The inputs of `dst` fed by same-name outputs of `src`."""

    def __init__(self, src, dst):
        produced = {v.name for v in src.outputs}
        self.src, self.dst = src, dst
        self.names = [v.name for v in dst.inputs if v.name in produced]
        self.vrs = [dst.variables[n].valueReference for n in self.names]

    def transfer(self):
        if self.vrs:
            self.dst.fmu.setReal(self.vrs, [self.src.values[n] for n in self.names])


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
        sys.exit("couple_cilia.py: only algorithm = \"gauss-seidel\" is implemented")
    if scenario.get("connection") or not scenario.get("auto_connect", True):
        sys.exit("couple_cilia.py: only automatic same-name wiring is implemented")
    entries = {e["name"]: e for e in scenario["fmu"]}
    order = coupling.get("order", [e["name"] for e in scenario["fmu"]])
    if len(entries) != 2 or len(order) != 2:
        sys.exit("couple_cilia.py: needs exactly two instances, a structure and a fluid")
    instances = [Instance(e, base) for e in scenario["fmu"]]
    by_name = {i.name: i for i in instances}
    structure, fluid = by_name[order[0]], by_name[order[1]]
    to_fluid, to_structure = Wire(structure, fluid), Wire(fluid, structure)
    if not to_fluid.names or not to_structure.names:
        sys.exit("couple_cilia.py: %s and %s share no interface variables" % (structure.name, fluid.name))

    start = float(scenario.get("start_time", 0.0))
    stop = float(scenario["stop_time"])
    step = float(scenario["step"])
    for i in instances:
        i.start(start, stop)
    for i in instances:
        i.fmu.exitInitializationMode()
    # initial exchange: the fluid's outputs depend on the structure's
    structure.read()
    to_fluid.transfer()
    fluid.read()
    to_structure.transfer()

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

    def quote(name):
        return '"%s"' % name.replace('"', '""') if any(c in name for c in ',"\n') else name

    with open(args.out, "w") as out:
        out.write(",".join(["time"] + [quote("%s.%s" % (a, b)) for a, b in columns]) + "\n")

        def row(t):
            out.write(",".join([repr(t)] + [repr(by_name[a].values[b]) for a, b in columns]) + "\n")

        row(start)
        for k in range(points):
            t0, t1 = time_at(k), time_at(k + 1)
            h = t1 - t0
            structure.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
            structure.read()
            to_fluid.transfer()
            fluid.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
            fluid.read()
            to_structure.transfer()
            if (k + 1) % every == 0 or k + 1 == points:
                row(t1)

    for i in instances:
        i.fmu.terminate()
        i.fmu.freeInstance()


if __name__ == "__main__":
    main()
