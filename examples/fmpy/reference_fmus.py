"""Run scenarios under `metachron run` and under fmpy's FMU2Slave with the same calls, and
compare every recorded output (Real, Integer, Enumeration, Boolean) at every communication
point, exactly. Made for the Modelica Reference FMUs (docs/fmus.md "The Modelica Reference
FMUs"), whose scenarios are in examples/fmpy/reference-fmus/:

    python examples/fmpy/reference_fmus.py [--metachron target/release/metachron]
        [--out target/reference-fmus-out] [SCENARIO.toml ...]

Without scenarios it runs every examples/fmpy/reference-fmus/*.toml. For each scenario it
writes OUT/NAME/metachron/ (metachron's results.csv and summary.json) and OUT/NAME/fmpy.csv,
and prints the rows and columns compared per type and every difference: a column that one
side records and the other does not, a row that one side has and the other not, a value that
differs. Exit status 1 when anything differs.

The fmpy side reads the scenario with the meaning of docs/scenario.md (paths relative to the
scenario file, parameters as start values, explicit connections plus automatic same-name
wiring, the time grid t_n = start_time + n * step with the last point at stop_time,
Gauss-Seidel in `coupling.order`, `output.variables` or every output but Strings, every
`output.every`-th point) and calls the FMUs as metachron does: setupExperiment, the
parameters, enter and exit initialization mode, the exchange at start_time in an order where
the sources of direct-feedthrough inputs come first; each step, the instances in order each
take the new outputs of those stepped before them, step and are read; then the exchange at
t + h. A step that returns fmi2Discard with fmi2Terminated true ends the run where fmpy's
simulate_fmu ends it: a last row at the instance's fmi2LastSuccessfulTime.
"""

import argparse
import csv
import glob
import os
import subprocess
import sys
import tomllib

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2Discard, fmi2LastSuccessfulTime, fmi2Terminated

RECORDED = ("Real", "Integer", "Enumeration", "Boolean")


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
        self.outputs = [
            v for v in self.md.modelVariables if v.causality == "output" and v.type in RECORDED
        ]
        self.depends = {}
        for unknown in self.md.outputs:
            deps = unknown.dependencies
            if deps is None:
                deps = [v for v in self.md.modelVariables if v.causality == "input"]
            self.depends[unknown.variable.name] = {d.name for d in deps}
        self.values = {}

    def get(self, variables):
        """Reads `variables` (one call per type, as metachron does) into self.values."""
        for kind in RECORDED:
            vs = [v for v in variables if v.type == kind]
            if not vs:
                continue
            vrs = [v.valueReference for v in vs]
            if kind == "Real":
                got = self.fmu.getReal(vrs)
            elif kind == "Boolean":
                got = [bool(b) for b in self.fmu.getBoolean(vrs)]
            else:
                got = self.fmu.getInteger(vrs)
            for v, x in zip(vs, got):
                self.values[v.name] = x

    def read(self):
        self.get(self.outputs)

    def set(self, names, values):
        for kind in RECORDED:
            pairs = [(self.variables[n], x) for n, x in zip(names, values) if self.variables[n].type == kind]
            if not pairs:
                continue
            vrs = [v.valueReference for v, _ in pairs]
            xs = [x for _, x in pairs]
            if kind == "Real":
                self.fmu.setReal(vrs, [float(x) for x in xs])
            elif kind == "Boolean":
                self.fmu.setBoolean(vrs, [bool(x) for x in xs])
            else:
                self.fmu.setInteger(vrs, [int(x) for x in xs])


def format_value(x):
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, int):
        return str(x)
    return repr(float(x))


def run_fmpy(scenario_path, out_csv):
    """Couples the scenario's FMUs with fmpy; writes out_csv; returns the column types."""
    with open(scenario_path, "rb") as f:
        scenario = tomllib.load(f)
    base = os.path.dirname(os.path.abspath(scenario_path))
    coupling = scenario.get("coupling", {})
    if coupling.get("algorithm", "gauss-seidel") != "gauss-seidel":
        sys.exit("reference_fmus.py implements algorithm = \"gauss-seidel\" only")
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
                if v.causality != "input" or v.type not in RECORDED:
                    continue
                if any(c[2] is dst and c[3] == v.name for c in connections):
                    continue
                sources = [
                    s for s in instances
                    if s is not dst and any(o.name == v.name and o.type == v.type for o in s.outputs)
                ]
                if len(sources) == 1:
                    connections.append((sources[0], v.name, dst, v.name))
                elif len(sources) > 1:
                    sys.exit("ambiguous automatic connection to %s.%s" % (dst.name, v.name))
    inputs_of = {i.name: [c for c in connections if c[2] is i] for i in instances}

    def feedthrough(dst, name):
        return any(name in deps for deps in dst.depends.values())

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
    has_feedthrough = {i.name: any(feedthrough(i, c[3]) for c in inputs_of[i.name]) for i in instances}

    def set_inputs(dst, conns):
        if conns:
            dst.set([c[3] for c in conns], [c[0].values[c[1]] for c in conns])

    def exchange(fresh):
        for i in exchange_order:
            set_inputs(i, [c for c in inputs_of[i.name] if position[c[0].name] < position[i.name]])
            if has_feedthrough[i.name] or not fresh.get(i.name, False):
                i.read()
        for i in exchange_order:
            set_inputs(i, [c for c in inputs_of[i.name] if position[c[0].name] >= position[i.name]])

    for i in instances:
        i.fmu.instantiate()
        i.fmu.setupExperiment(startTime=start, stopTime=stop)
        i.set(list(i.parameters), list(i.parameters.values()))
        i.fmu.enterInitializationMode()
    for i in instances:
        i.fmu.exitInitializationMode()
    exchange({})

    output = scenario.get("output", {})
    columns = output.get("variables")
    if columns is None:
        columns = ["%s.%s" % (i.name, v.name) for i in instances for v in i.outputs]
    columns = [c.split(".", 1) for c in columns]
    types = {"%s.%s" % (a, b): by_name[a].variables[b].type for a, b in columns}
    for a, b in columns:
        v = by_name[a].variables[b]
        if v.causality != "output":
            by_name[a].get([v])
    every = int(output.get("every", 1))

    n = (stop - start) / step
    points = round(n) if abs(n - round(n)) <= 1e-9 * max(round(n), 1) else int(n) + 1

    def time_at(k):
        return stop if k >= points else start + k * step

    with open(out_csv, "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["time"] + ["%s.%s" % (a, b) for a, b in columns])

        def row(t):
            for a, b in columns:
                v = by_name[a].variables[b]
                if v.causality != "output":
                    by_name[a].get([v])
            writer.writerow([repr(t)] + [format_value(by_name[a].values[b]) for a, b in columns])

        row(start)
        for k in range(points):
            t0, t1 = time_at(k), time_at(k + 1)
            h = t1 - t0
            fresh = {}
            terminated = None
            for j, i in enumerate(order):
                if j > 0:
                    set_inputs(i, inputs_of[i.name])
                try:
                    i.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=h)
                except FMICallException as e:
                    if e.status == fmi2Discard and i.fmu.getBooleanStatus(fmi2Terminated):
                        terminated = (i.name, i.fmu.getRealStatus(fmi2LastSuccessfulTime))
                    else:
                        raise
                i.read()
                fresh[i.name] = True
            exchange(fresh)
            if terminated is not None:
                print("  fmpy: %s asked to terminate (fmi2Discard, fmi2Terminated) in the step from "
                      "%r s; last successful time %r s: last row there" % (terminated[0], t0, terminated[1]))
                row(terminated[1])
                break
            if (k + 1) % every == 0 or k + 1 == points:
                row(t1)

    for i in instances:
        i.fmu.terminate()
        i.fmu.freeInstance()
    return types


def run_simulate_fmu(scenario_path, out_csv):
    """For a scenario of one FMU: fmpy.simulate_fmu over the same grid (output_interval = step,
    the scenario's parameters as start values), written like results.csv; None otherwise."""
    with open(scenario_path, "rb") as f:
        scenario = tomllib.load(f)
    if len(scenario["fmu"]) != 1 or "output" in scenario:
        return None
    e = scenario["fmu"][0]
    path = os.path.join(os.path.dirname(os.path.abspath(scenario_path)), e["path"])
    result = simulate_fmu(path, start_time=float(scenario.get("start_time", 0.0)),
                          stop_time=float(scenario["stop_time"]), output_interval=float(scenario["step"]),
                          start_values=e.get("parameters", {}), fmi_type="CoSimulation")
    names = [n for n in result.dtype.names if n != "time"]
    with open(out_csv, "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["time"] + ["%s.%s" % (e["name"], n) for n in names])
        for r in result:
            writer.writerow([repr(float(r["time"]))] + [format_value(r[n].item()) for n in names])
    return out_csv


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def parse(kind, text):
    if kind == "Real":
        return float(text)
    return int(text)


def compare(name, types, metachron_csv, fmpy_csv):
    """Prints the comparison of metachron's results with those of fmpy_csv; returns the
    number of differences."""
    mh, mrows = read_csv(metachron_csv)
    fh, frows = read_csv(fmpy_csv)
    differences = 0
    for c in fh[1:]:
        if c not in mh:
            print("  DIFFERENCE: column %s (%s) is recorded by fmpy, not by metachron" % (c, types[c]))
            differences += 1
    for c in mh[1:]:
        if c not in fh:
            print("  DIFFERENCE: column %s is recorded by metachron, not by fmpy" % c)
            differences += 1
    common = [c for c in fh[1:] if c in mh]
    for k in range(max(len(mrows), len(frows))):
        if k >= len(mrows):
            print("  DIFFERENCE: row %d (t = %s) is in fmpy's results only: %s" % (k, frows[k][0], ",".join(frows[k])))
            differences += 1
            continue
        if k >= len(frows):
            print("  DIFFERENCE: row %d (t = %s) is in metachron's results only" % (k, mrows[k][0]))
            differences += 1
            continue
        if float(mrows[k][0]) != float(frows[k][0]):
            print("  DIFFERENCE: row %d: time %s (metachron), %s (fmpy)" % (k, mrows[k][0], frows[k][0]))
            differences += 1
        for c in common:
            m, f = mrows[k][mh.index(c)], frows[k][fh.index(c)]
            if parse(types[c], m) != parse(types[c], f):
                print("  DIFFERENCE: t = %s, %s: %s (metachron), %s (fmpy)" % (frows[k][0], c, m, f))
                differences += 1
    counts = {}
    for c in common:
        counts[types[c]] = counts.get(types[c], 0) + 1
    per_type = ", ".join("%d %s" % (counts[t], t) for t in RECORDED if t in counts)
    rows = min(len(mrows), len(frows))
    print("  %s: %d rows x %d columns (%s) compared: %s" % (
        name, rows, len(common), per_type or "none",
        "identical" if differences == 0 else "%d differences" % differences))
    return differences


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*")
    parser.add_argument("--metachron", default=os.path.join(root, "target", "release", "metachron"))
    parser.add_argument("--out", default=os.path.join(root, "target", "reference-fmus-out"))
    args = parser.parse_args()
    scenarios = args.scenarios or sorted(
        os.path.relpath(p) for p in glob.glob(os.path.join(root, "examples", "fmpy", "reference-fmus", "*.toml")))
    total = 0
    for scenario in scenarios:
        name = os.path.splitext(os.path.basename(scenario))[0]
        out = os.path.join(args.out, name)
        os.makedirs(out, exist_ok=True)
        print("%s:" % os.path.relpath(scenario))
        run = subprocess.run([args.metachron, "run", scenario, "--out", os.path.join(out, "metachron"), "--quiet"],
                             capture_output=True, text=True)
        if run.returncode != 0:
            print("  metachron run failed (exit %d): %s" % (run.returncode, run.stderr.strip().splitlines()[-1]))
        types = run_fmpy(scenario, os.path.join(out, "fmpy.csv"))
        results = os.path.join(out, "metachron", "results.csv")
        print("  metachron and fmpy's FMU2Slave, same calls:")
        total += compare(name, types, results, os.path.join(out, "fmpy.csv"))
        alone = run_simulate_fmu(scenario, os.path.join(out, "simulate_fmu.csv"))
        if alone is not None:
            print("  metachron and fmpy.simulate_fmu:")
            total += compare(name, types, results, alone)
        total += run.returncode != 0
    print("all identical" if total == 0 else "%d differences" % total)
    sys.exit(0 if total == 0 else 1)


if __name__ == "__main__":
    main()
