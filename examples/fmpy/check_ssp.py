"""Run a system.ssp written by `metachron run` with fmpy.ssp.simulate_ssp and compare it with
metachron's results.csv of the same run.

    python examples/fmpy/check_ssp.py OUT_DIR --stop 10 --step 1e-3 [--tolerance 0.05]

fmpy reads SystemStructure.ssd (validating it against the SSP 1.0 schema) and runs the FMUs
in resources/. `simulate_ssp` applies only the parameter set it is given, so the inline
parameter bindings of the SSD are collected into one (names `component.variable`).
Its loop is a Jacobi scheme without an initial exchange (connector values start at 0, so the
first two steps see zero inputs) that records the values after the step from t under time t.
It is compared with metachron's row at t + step, from its third row on, and agrees to the
first-order coupling error only (the tolerance, absolute, on every recorded output that both
have). Exits non-zero on any failure.
"""

import argparse
import csv
import os
import sys

from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from fmpy.ssp.simulation import simulate_ssp


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir")
    parser.add_argument("--stop", type=float, required=True)
    parser.add_argument("--step", type=float, required=True)
    parser.add_argument("--tolerance", type=float, default=0.05)
    args = parser.parse_args()

    ssp = os.path.join(args.out_dir, "system.ssp")
    ssd = read_ssd(ssp)  # schema validation happens here
    parameters = ParameterSet(name="bindings")
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    parameters.parameters.append(
                        Parameter(name="%s.%s" % (component.name, p.name), type=p.type, value=p.value)
                    )
    print("ssp: %d components, %d connections, %d parameter values"
          % (len(ssd.system.elements), len(ssd.system.connections), len(parameters.parameters)))

    result = simulate_ssp(ssp, stop_time=args.stop, step_size=args.step, parameter_set=parameters)

    with open(os.path.join(args.out_dir, "results.csv")) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    common = [name for name in header[1:] if name in result.dtype.names]
    if not common:
        sys.exit("no common columns between results.csv %s and simulate_ssp %s" % (header, result.dtype.names))

    worst = (0.0, None, None)
    compared = 0
    for k, record in enumerate(result):
        if k + 1 >= len(data):
            break
        compared += 1
        if k < 2:
            continue  # start-up with zero-initialised connectors
        row = data[k + 1]
        if abs(row[0] - (record["time"] + args.step)) > 1e-9 * max(1.0, abs(row[0])):
            sys.exit("time grids differ: %r vs %r" % (row[0], record["time"] + args.step))
        for name in common:
            d = abs(float(record[name]) - row[header.index(name)])
            if d > worst[0]:
                worst = (d, name, row[0])
    if compared < len(data) - 2:
        sys.exit("simulate_ssp gave %d rows, metachron %d" % (len(result), len(data)))
    print("simulate_ssp: %d rows, columns %s; largest difference %.3e (%s at t = %s)"
          % (len(result), common, worst[0], worst[1], worst[2]))
    if worst[0] > args.tolerance:
        sys.exit("difference %.3e above tolerance %.3e" % (worst[0], args.tolerance))


if __name__ == "__main__":
    main()
