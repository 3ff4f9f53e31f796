"""Independent checks of every packaged FMU with fmpy (run by tests/run.sh).

For each target/fmu/*.fmu:
  1. fmpy's validator (schema + semantic checks) reports no problems; for an FMU of more
     than 8 cilia (the large packagings of fmu/*/Cargo.toml, whose model descriptions are
     not checked in), the same checks but the grammar of the structured names is parsed for
     the names of the first and the last cilium and the variables of no cilium only, and the
     names of every other cilium must be the first cilium's with its index: fmpy parses each
     name with an Earley parser (about 4 ms a name, 8 minutes for the 1e5 names of 256
     cilia);
  2. fmpy.simulate_fmu runs it alone from its default experiment (10 steps of it for an FMU
     of more than 8 cilia), with finite results;
  3. through fmpy's FMU2Slave: get an FMU state, step on, restore it (also through
     serialize/deserialize) and step again: the outputs are bit-identical (5 steps, then 10
     from the state; 2 and 2 for an FMU whose first two steps take more than half a second,
     such as the resolved liquid of Asl.fmu).
Exits non-zero on the first failure, naming the FMU and the check.
"""

import copy
import glob
import math
import os
import re
import sys
import time

import fmpy
from fmpy.fmi2 import FMU2Slave
from fmpy.model_description import ValidationError
from fmpy.validation import _validate_variable_names, validate_fmu

# The largest packagings whose model descriptions are checked in hold 8 cilia.
LARGE = 8

CILIUM = re.compile(r"cilium\[(\d+)\]\.(.*)")


def fail(fmu, what):
    print(f"FAIL {os.path.basename(fmu)}: {what}", file=sys.stderr)
    sys.exit(1)


def md_unit(variable):
    return variable.unit or (variable.declaredType.unit if variable.declaredType else None)


def check_state_round_trip(fmu, md):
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


def cilia(md):
    """The names after `cilium[i].` of each cilium i, in the order of the variables."""
    per = {}
    for v in md.modelVariables:
        m = CILIUM.fullmatch(v.name)
        if m:
            per.setdefault(int(m.group(1)), []).append(m.group(2))
    return per


def validate_large(md, per):
    """fmpy's checks of validate_fmu on the description `md` read without its names' grammar
    (`read_large`), the grammar on a sample that stands for all."""
    first, last = min(per), max(per)
    problems = []
    if sorted(per) != list(range(1, last + 1)):
        problems.append(f"cilia {sorted(set(range(1, last + 1)) - set(per))} are missing")
    for i, names in per.items():
        if names != per[first]:
            problems.append(f"the variables of cilium {i} are not those of cilium {first}")
            break
    sample = copy.copy(md)
    sample.modelVariables = [v for v in md.modelVariables
                             if not CILIUM.fullmatch(v.name)
                             or CILIUM.fullmatch(v.name).group(1) in (str(first), str(last))]
    return problems + _validate_variable_names(sample)


def main():
    fmus = sorted(glob.glob(os.path.join(sys.argv[1] if len(sys.argv) > 1 else "target/fmu",
                                         "*.fmu")))
    if not fmus:
        print("no FMUs found: run `cargo xtask fmu` first", file=sys.stderr)
        sys.exit(1)
    for fmu in fmus:
        started = time.perf_counter()
        # One reading of the description serves every check (a large one takes seconds):
        # fmpy's schema and semantic checks but the names' grammar, then the grammar on all
        # names (validate_fmu) or, for a large FMU, on a sample.
        try:
            md = fmpy.read_model_description(fmu, validate=True, validate_variable_names=False,
                                             validate_model_structure=True)
        except ValidationError as e:
            fail(fmu, "fmpy validate: " + "; ".join(e.problems))
        per = cilia(md)
        large = len(per) > LARGE
        problems = validate_large(md, per) if large else validate_fmu(fmu)
        if problems:
            fail(fmu, "fmpy validate: " + "; ".join(problems))
        # Record a handful of outputs: recording thousands of node variables in Python would
        # dominate the run time without checking more.
        outputs = [v.name for v in md.modelVariables if v.causality == "output"][:12]
        experiment = md.defaultExperiment
        stop = (float(experiment.startTime or 0.0) + 10 * float(experiment.stepSize)
                if large else None)
        result = fmpy.simulate_fmu(fmu, output=outputs, stop_time=stop, validate=False,
                                   model_description=md)
        for name in result.dtype.names:
            if not all(math.isfinite(x) for x in result[name]):
                fail(fmu, f"simulate_fmu gives non-finite values of {name}")
        size = check_state_round_trip(fmu, md)
        print(f"ok {os.path.basename(fmu)}: valid{' (large: names sampled)' if large else ''}, "
              f"simulated {len(result)} rows, state round trip bit-identical ({size} bytes "
              f"serialized), {time.perf_counter() - started:.1f} s")


if __name__ == "__main__":
    main()
