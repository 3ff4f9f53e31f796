"""Independent checks of every packaged FMU with fmpy (run by tests/run.sh).

For each target/fmu/*.fmu:
  1. fmpy's validator (schema + semantic checks) reports no problems;
  2. fmpy.simulate_fmu runs it alone from its default experiment, with finite results;
  3. through fmpy's FMU2Slave: get an FMU state, step on, restore it (also through
     serialize/deserialize) and step again: the outputs are bit-identical (5 steps, then 10
     from the state; 2 and 2 for an FMU whose first two steps take more than half a second,
     such as the resolved liquid of Asl.fmu).
Exits non-zero on the first failure, naming the FMU and the check.
"""

import glob
import math
import os
import sys
import time

import fmpy
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu


def fail(fmu, what):
    print(f"FAIL {os.path.basename(fmu)}: {what}", file=sys.stderr)
    sys.exit(1)


def md_unit(variable):
    return variable.unit or (variable.declaredType.unit if variable.declaredType else None)


def check_state_round_trip(fmu):
    md = fmpy.read_model_description(fmu)
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output"
               and v.type == "Real"]
    # Perturb each input about its start value on its physical scale (a piconewton is a
    # large force on a cilium, a resistance is left alone).
    scale = {"N": 1e-13, "N.s/m": 0.0, "m": 0.0, "m/s": 1e-6}
    # The base node of a cilium (`cilium[i].v[1,a]`) is clamped (docs/interface.md): its
    # velocity stays at its start value.
    inputs = [(v.valueReference, float(v.start),
               0.0 if ".v[1," in v.name else scale.get(md_unit(v), 0.1))
              for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
    unzipdir = fmpy.extract(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="check")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    h = float(md.defaultExperiment.stepSize)

    def run(t, n):
        rows = []
        for i in range(n):
            if inputs:
                slave.setReal([vr for vr, _, _ in inputs],
                              [s0 + k * math.sin(i) for _, s0, k in inputs])
            slave.doStep(t, h)
            t += h
            rows.append(tuple(slave.getReal(outputs)))
        return rows

    started = time.perf_counter()
    run(0.0, 2)
    slow = time.perf_counter() - started > 0.5
    warm, n = (0, 2) if slow else (3, 10)
    run(2 * h, warm)
    t0 = (2 + warm) * h
    state = slave.getFMUstate()
    first = run(t0, n)
    slave.setFMUstate(state)
    again = run(t0, n)
    if first != again:
        fail(fmu, "restoring an FMU state and stepping again does not repeat the outputs")
    blob = slave.serializeFMUstate(state)
    restored = slave.deSerializeFMUstate(blob)
    slave.setFMUstate(restored)
    if run(t0, n) != first:
        fail(fmu, "restoring a serialized FMU state does not repeat the outputs")
    slave.freeFMUstate(state)
    slave.freeFMUstate(restored)
    slave.terminate()
    slave.freeInstance()
    return len(blob)


def main():
    fmus = sorted(glob.glob(os.path.join(sys.argv[1] if len(sys.argv) > 1 else "target/fmu",
                                         "*.fmu")))
    if not fmus:
        print("no FMUs found: run `cargo xtask fmu` first", file=sys.stderr)
        sys.exit(1)
    for fmu in fmus:
        problems = validate_fmu(fmu)
        if problems:
            fail(fmu, "fmpy validate: " + "; ".join(problems))
        md = fmpy.read_model_description(fmu)
        # Record a handful of outputs: recording thousands of node variables in Python would
        # dominate the run time without checking more.
        outputs = [v.name for v in md.modelVariables if v.causality == "output"][:12]
        result = fmpy.simulate_fmu(fmu, output=outputs)
        for name in result.dtype.names:
            if not all(math.isfinite(x) for x in result[name]):
                fail(fmu, f"simulate_fmu gives non-finite values of {name}")
        size = check_state_round_trip(fmu)
        print(f"ok {os.path.basename(fmu)}: valid, simulated {len(result)} rows, "
              f"state round trip bit-identical ({size} bytes serialized)")


if __name__ == "__main__":
    main()
