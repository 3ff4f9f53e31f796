"""A resistive-force-theory fluid FMU for the cilia interface, written in Python and packaged
with pythonfmu: a second, independent implementation of `fmu/rft` (Rust) with exactly the
variable names of Rft.fmu, to show that any tool's fluid FMU can replace ours in a scenario
by changing one line (the FMU path).

Build (from the repository root, with pythonfmu 0.7.0 from tests/fmpy/requirements.txt):

    pythonfmu build -f examples/pythonfmu/rft_fluid.py fmu/rft/resources/single/config.toml \
        -d target/fmu-python

which writes target/fmu-python/RftPython.fmu. The physical configuration is the Rust FMU's own
resource file (`config.toml`, copied into the FMU's resources), so both FMUs compute the same
drag law: Lighthill, Gray-Hancock or given coefficients, viscosity, radius and background shear
u_y = shear_rate * x (docs/interface.md, "Resource files").

Per node j of cilium i (nodes from base to tip, SI units):
    t    = unit chord between the neighbours of j (one-sided at base and tip)
    l    = half the lengths of the segments adjacent to j
    R    = l (zeta_t t t^T + zeta_n (I - t t^T))   resistance tensor [N s/m]
    Frest = R u(r)                                  force at rest [N]
    F    = Frest - R v                              force the fluid exerts on the node [N]
and flux_y = -sum x F_y / (pi mu) (Blake's Stokeslet image flux above a no-slip wall). With
`implicit_interface = false` the outputs are R = 0 and Frest = F (the paper's explicit
splitting). Outputs follow the inputs at once: they are recomputed on the first read after
any input changed.
"""

import math
import os
import tomllib
from xml.etree.ElementTree import SubElement

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


def drag_coefficients(rft):
    """(zeta_t, zeta_n) [N s/m^2] of the drag law in the [rft] table of config.toml."""
    mu, a = rft["viscosity"], rft["radius"]
    c = rft["coefficients"]
    if c["model"] == "lighthill":
        l = math.log(2.0 * 0.09 * c["wavelength"] / a)
        return 2.0 * math.pi * mu / l, 4.0 * math.pi * mu / (l + 0.5)
    if c["model"] == "gray-hancock":
        l = math.log(2.0 * c["wavelength"] / a)
        return 2.0 * math.pi * mu / (l - 0.5), 4.0 * math.pi * mu / (l + 0.5)
    if c["model"] == "given":
        return c["tangential"], c["normal"]
    raise ValueError("config.toml: unknown rft.coefficients.model %r" % c["model"])


class RftPython(Fmi2Slave):
    author = "metachron"
    description = (
        "Resistive-force-theory drag on the nodes of a row of cilia (Python, pythonfmu); "
        "fluid side of the metachron cilia interface, same variables as Rft.fmu"
    )

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        with open(os.path.join(self.resources, "config.toml"), "rb") as f:
            config = tomllib.load(f)
        g, rft = config["geometry"], config["rft"]
        self.count, self.nodes = g["count"], g["segments"] + 1
        self.mu, self.shear_rate = rft["viscosity"], rft["shear_rate"]
        self.zeta_t, self.zeta_n = drag_coefficients(rft)
        h = g["length"] / g["segments"]
        # inputs: straight cilia standing on their bases, at rest (the start values of Rft.fmu)
        self.r = [[[j * h, i * g["spacing"], 0.0] for j in range(self.nodes)] for i in range(self.count)]
        self.v = [[[0.0] * 3 for _ in range(self.nodes)] for _ in range(self.count)]
        self.implicit_interface = True
        self.F = [[[0.0] * 3 for _ in range(self.nodes)] for _ in range(self.count)]
        self.Frest = [[[0.0] * 3 for _ in range(self.nodes)] for _ in range(self.count)]
        self.R = [[[[0.0] * 3 for _ in range(3)] for _ in range(self.nodes)] for _ in range(self.count)]
        self.flux_y = 0.0
        self.stale = True

        # the variable table of Rft.fmu, in its order: per cilium r, v, Frest, R, F; then
        # implicit_interface and flux_y
        for i in range(self.count):
            name = "cilium[%d]." % (i + 1)
            for field in ("r", "v"):
                for j in range(self.nodes):
                    for a in range(3):
                        self.register_variable(Real(
                            name + "%s[%d,%d]" % (field, j + 1, a + 1),
                            causality=Fmi2Causality.input,
                            variability=Fmi2Variability.continuous,
                            getter=self._getter(field, i, j, a),
                            setter=self._setter(field, i, j, a),
                        ))
            for field in ("Frest", "R", "F"):
                for j in range(self.nodes):
                    for a in range(3):
                        for b in (range(3) if field == "R" else (None,)):
                            index = "%d,%d" % (j + 1, a + 1) + ("" if b is None else ",%d" % (b + 1))
                            self.register_variable(Real(
                                name + "%s[%s]" % (field, index),
                                causality=Fmi2Causality.output,
                                variability=Fmi2Variability.continuous,
                                getter=self._output(field, i, j, a, b),
                            ))
        self.register_variable(Boolean(
            "implicit_interface",
            causality=Fmi2Causality.parameter,
            variability=Fmi2Variability.fixed,
            getter=lambda: self.implicit_interface,
            setter=self._set_implicit,
        ))
        self.register_variable(Real(
            "flux_y",
            causality=Fmi2Causality.output,
            variability=Fmi2Variability.continuous,
            getter=self._flux,
        ))

    def _getter(self, field, i, j, a):
        values = getattr(self, field)
        return lambda: values[i][j][a]

    def _setter(self, field, i, j, a):
        values = getattr(self, field)

        def set_value(x):
            values[i][j][a] = x
            self.stale = True

        return set_value

    def _set_implicit(self, value):
        self.implicit_interface = bool(value)
        self.stale = True

    def _output(self, field, i, j, a, b):
        def get_value():
            self._update()
            value = getattr(self, field)[i][j][a]
            return value if b is None else value[b]

        return get_value

    def _flux(self):
        self._update()
        return self.flux_y

    def _update(self):
        """Recomputes the outputs from the inputs if they changed (the same arithmetic, in the
        same order, as metachron_filament::ResistiveForceTheory::evaluate)."""
        if not self.stale:
            return
        flux = 0.0
        n = self.nodes
        for i in range(self.count):
            r, v = self.r[i], self.v[i]
            for j in range(n):
                lo, hi = max(j - 1, 0), min(j + 1, n - 1)
                chord = [r[hi][a] - r[lo][a] for a in range(3)]
                c = math.sqrt(chord[0] * chord[0] + chord[1] * chord[1] + chord[2] * chord[2])
                if not c > 0.0:
                    raise ValueError("cilium %d, node %d: tangent chord length %r" % (i + 1, j + 1, c))
                t = [x / c for x in chord]

                def length(p, q):
                    d = [r[q][a] - r[p][a] for a in range(3)]
                    return math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])

                share = 0.5 * ((length(j - 1, j) if j > 0 else 0.0) + (length(j, j + 1) if j + 1 < n else 0.0))
                R = [[share * (self.zeta_t * t[a] * t[b] + self.zeta_n * ((1.0 if a == b else 0.0) - t[a] * t[b]))
                      for b in range(3)] for a in range(3)]
                u = [0.0, self.shear_rate * r[j][0], 0.0]
                for a in range(3):
                    ru = 0.0
                    rv = 0.0
                    for b in range(3):
                        ru += R[a][b] * u[b]
                        rv += R[a][b] * v[j][b]
                    self.Frest[i][j][a] = ru
                    self.F[i][j][a] = ru - rv
                if self.implicit_interface:
                    self.R[i][j] = R
                else:
                    self.Frest[i][j] = list(self.F[i][j])
                    self.R[i][j] = [[0.0] * 3 for _ in range(3)]
                flux += -r[j][0] * self.F[i][j][1]
        self.flux_y = flux / (math.pi * self.mu)
        self.stale = False

    def to_xml(self, model_options=dict()):
        """pythonfmu 0.7.0's model description, plus the ModelStructure/InitialUnknowns that
        FMI 2.0 requires for calculated outputs (pythonfmu omits the element; `fmpy validate`
        rejects the FMU without it)."""
        root = super().to_xml(model_options)
        structure = root.find("ModelStructure")
        unknowns = SubElement(structure, "InitialUnknowns")
        for index, v in enumerate(self.vars.values()):
            if v.causality == Fmi2Causality.output:
                SubElement(unknowns, "Unknown", attrib=dict(index=str(index + 1)))
        return root

    def do_step(self, current_time, step_size):
        # RFT has no state: the outputs depend only on the inputs of the current instant.
        return True
