//! The cilia interface (`docs/interface.md`) as FMI 2.0 variables.
//!
//! Every structural and fluid FMU of metachron lists its per-cilium variables through a
//! [`CiliaLayout`]: the same names (`cilium[2].r[5,1]`, 1-based), the same units and the same
//! order (cilium, then field, then node, then component, then column), so that an output of one
//! FMU and the input of another bear the same name and are wired automatically. The layout
//! also maps a value reference back to (cilium, field, flat index) without any lookup table.
//!
//! Beside the names live the values every adapter would otherwise store again: the packaging
//! sections of `config.toml` ([`Identity`], [`Row`], [`Geometry`]), and the interface state of
//! each side, [`StructureInterface`] (bases, phases, the inputs `Frest` and `R`, whether the
//! cilia must be rebuilt) and [`FluidInterface`] (the inputs `r` and `v`, the outputs `F`,
//! `Frest`, `R` and `flux_y`, the `implicit_interface` switch, whether the outputs are
//! current). Both are serde values, so they travel in an FMU state bit for bit.
//!
//! [`phase`] holds the phase adaptation both structures apply (paper Section 5).
#![forbid(unsafe_code)]

mod fluid;
mod packaging;
pub mod phase;
mod structure;

pub use fluid::{FluidInterface, FluidOutputs};
pub use packaging::{Geometry, Identity, Row};
pub use structure::StructureInterface;

use metachron_fmi::Variable;

/// A 3-vector of the interface: x (wall-normal), y (stroke), z, components 1, 2, 3 of a name.
pub type Vec3 = [f64; 3];

/// A 3x3 tensor of the interface, row first: `m[a][b]` is row a, column b, as in the name
/// `R[j,a,b]`.
pub type Mat3 = [[f64; 3]; 3];

/// The shape of a per-cilium field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// One value per cilium, e.g. `cilium[1].phase`.
    Scalar,
    /// A 3-vector per cilium, e.g. `cilium[1].base[2]`.
    Vector,
    /// A 3-vector per node, e.g. `cilium[1].r[5,1]`; flat index `3 node + a`.
    NodeVector,
    /// A 3x3 tensor per node, e.g. `cilium[1].R[5,1,2]`; flat index `9 node + 3 a + b`.
    NodeTensor,
}

/// How a field crosses the FMU boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A fixed parameter with a start value.
    Parameter,
    /// A continuous input with a start value.
    Input,
    /// A continuous output computed by the model.
    Output,
}

/// One per-cilium field of an FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Field {
    /// Name after `cilium[i].`, e.g. `"r"`.
    pub name: &'static str,
    /// Shape.
    pub shape: Shape,
    /// SI unit symbol (see `metachron_fmi::units`), `None` for dimensionless.
    pub unit: Option<&'static str>,
    /// What it is.
    pub description: &'static str,
    /// Causality.
    pub role: Role,
}

/// The interface fields, as `docs/interface.md` defines them (roles as seen by a structural
/// FMU; [`Field::with_role`] gives the fluid side).
pub mod fields {
    use super::{Field, Role, Shape};

    /// Node position \[m\] (structure output, fluid input).
    pub const POSITION: Field = Field {
        name: "r",
        shape: Shape::NodeVector,
        unit: Some("m"),
        description: "Node position",
        role: Role::Output,
    };
    /// Node velocity \[m/s\] (structure output, fluid input).
    pub const VELOCITY: Field = Field {
        name: "v",
        shape: Shape::NodeVector,
        unit: Some("m/s"),
        description: "Node velocity",
        role: Role::Output,
    };
    /// Hydrodynamic force on the node at rest, F + R v \[N\] (fluid output, structure input).
    pub const FORCE_AT_REST: Field = Field {
        name: "Frest",
        shape: Shape::NodeVector,
        unit: Some("N"),
        description: "Hydrodynamic force the node would feel at rest, F + R v",
        role: Role::Input,
    };
    /// Resistance tensor R = -dF/dv of the node \[N s/m\] (fluid output, structure input).
    pub const RESISTANCE: Field = Field {
        name: "R",
        shape: Shape::NodeTensor,
        unit: Some("N.s/m"),
        description: "Resistance tensor of the node, R = -dF/dv",
        role: Role::Input,
    };
    /// Hydrodynamic force on the node at the velocities received \[N\] (fluid output).
    pub const FORCE: Field = Field {
        name: "F",
        shape: Shape::NodeVector,
        unit: Some("N"),
        description: "Hydrodynamic force the fluid exerts on the node",
        role: Role::Output,
    };
    /// Beat phase, unwrapped \[rad\] (structure output).
    pub const PHASE: Field = Field {
        name: "phase",
        shape: Shape::Scalar,
        unit: Some("rad"),
        description: "Beat phase omega t - phi, unwrapped",
        role: Role::Output,
    };
    /// Mechanical power of the active forcing \[W\] (structure output).
    pub const POWER: Field = Field {
        name: "power",
        shape: Shape::Scalar,
        unit: Some("W"),
        description: "Mechanical power of the active forcing",
        role: Role::Output,
    };
    /// Base position on the epithelium \[m\] (structure parameter).
    pub const BASE: Field = Field {
        name: "base",
        shape: Shape::Vector,
        unit: Some("m"),
        description: "Base position on the epithelium (x = 0)",
        role: Role::Parameter,
    };
    /// Phase of the active forcing, eq. (12) \[rad\] (structure parameter).
    pub const PHASE_OFFSET: Field = Field {
        name: "phi",
        shape: Shape::Scalar,
        unit: Some("rad"),
        description: "Phase phi of the active forcing, eq. (12)",
        role: Role::Parameter,
    };
}

impl Field {
    /// The same field with another causality (e.g. `r` as a fluid input).
    pub const fn with_role(self, role: Role) -> Self {
        Self { role, ..self }
    }

    /// Whether this is the interface field `other` (the same name; roles may differ).
    fn is(&self, other: &Field) -> bool {
        self.name == other.name
    }

    /// Number of scalars per cilium.
    pub fn size(&self, nodes: usize) -> usize {
        match self.shape {
            Shape::Scalar => 1,
            Shape::Vector => 3,
            Shape::NodeVector => 3 * nodes,
            Shape::NodeTensor => 9 * nodes,
        }
    }
}

/// Where a value reference points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Slot {
    /// Cilium, 0-based.
    pub cilium: usize,
    /// Position of the field in the layout's field list.
    pub field: usize,
    /// Flat index within the field (see [`Shape`]), 0-based.
    pub index: usize,
}

/// The per-cilium variables of an FMU, for `cilia` cilia of `nodes` nodes each. Value
/// references start at 0 with cilium 1; an FMU may append its own variables after
/// [`CiliaLayout::len`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CiliaLayout {
    cilia: usize,
    nodes: usize,
    fields: Vec<Field>,
    offsets: Vec<usize>,
    block: usize,
}

impl CiliaLayout {
    /// A layout of `fields` for each of `cilia` cilia with `nodes` nodes.
    pub fn new(cilia: usize, nodes: usize, fields: &[Field]) -> Self {
        let mut offsets = Vec::with_capacity(fields.len());
        let mut block = 0;
        for f in fields {
            offsets.push(block);
            block += f.size(nodes);
        }
        Self {
            cilia,
            nodes,
            fields: fields.to_vec(),
            offsets,
            block,
        }
    }

    /// Number of cilia.
    pub fn cilia(&self) -> usize {
        self.cilia
    }

    /// Nodes per cilium.
    pub fn nodes(&self) -> usize {
        self.nodes
    }

    /// Number of value references the layout uses.
    pub fn len(&self) -> usize {
        self.cilia * self.block
    }

    /// Whether the layout has no variables.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The field at a position.
    pub fn field(&self, field: usize) -> &Field {
        &self.fields[field]
    }

    /// The value reference of a slot.
    pub fn vr(&self, cilium: usize, field: usize, index: usize) -> u32 {
        (cilium * self.block + self.offsets[field] + index) as u32
    }

    /// The slot of a value reference, `None` past the layout.
    pub fn locate(&self, vr: u32) -> Option<Slot> {
        let vr = vr as usize;
        if vr >= self.len() {
            return None;
        }
        let (cilium, within) = (vr / self.block, vr % self.block);
        let field = self.offsets.partition_point(|&o| o <= within) - 1;
        Some(Slot {
            cilium,
            field,
            index: within - self.offsets[field],
        })
    }

    /// The structured name of a slot, 1-based: `cilium[2].r[5,1]`.
    pub fn name(&self, slot: Slot) -> String {
        let f = &self.fields[slot.field];
        let i = slot.cilium + 1;
        match f.shape {
            Shape::Scalar => format!("cilium[{i}].{}", f.name),
            Shape::Vector => format!("cilium[{i}].{}[{}]", f.name, slot.index + 1),
            Shape::NodeVector => format!(
                "cilium[{i}].{}[{},{}]",
                f.name,
                slot.index / 3 + 1,
                slot.index % 3 + 1
            ),
            Shape::NodeTensor => format!(
                "cilium[{i}].{}[{},{},{}]",
                f.name,
                slot.index / 9 + 1,
                slot.index / 3 % 3 + 1,
                slot.index % 3 + 1
            ),
        }
    }

    /// Every slot, in value-reference order.
    pub fn slots(&self) -> impl Iterator<Item = Slot> + '_ {
        (0..self.len() as u32).filter_map(|vr| self.locate(vr))
    }

    /// The variable table: `start` gives parameter and input start values, `depends_on` the
    /// inputs each output depends on directly (names).
    pub fn variables(
        &self,
        start: impl Fn(Slot) -> f64,
        depends_on: impl Fn(Slot) -> Vec<String>,
    ) -> Vec<Variable> {
        self.slots()
            .map(|slot| {
                let f = &self.fields[slot.field];
                let name = self.name(slot);
                let description = format!("{} of cilium {}", f.description, slot.cilium + 1);
                match f.role {
                    Role::Parameter => {
                        Variable::real_parameter(name, description, f.unit, start(slot))
                    }
                    Role::Input => Variable::real_input(name, description, f.unit, start(slot)),
                    Role::Output => Variable::real_output(name, description, f.unit)
                        .depends_on(depends_on(slot)),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_round_trip_through_slots_and_names() {
        let layout = CiliaLayout::new(
            2,
            21,
            &[
                fields::BASE,
                fields::POSITION,
                fields::RESISTANCE,
                fields::PHASE,
            ],
        );
        assert_eq!(layout.len(), 2 * (3 + 63 + 189 + 1));
        for vr in 0..layout.len() as u32 {
            let slot = layout.locate(vr).unwrap();
            assert_eq!(layout.vr(slot.cilium, slot.field, slot.index), vr);
        }
        assert!(layout.locate(layout.len() as u32).is_none());
        let names: Vec<String> = layout.slots().map(|s| layout.name(s)).collect();
        assert_eq!(names[0], "cilium[1].base[1]");
        assert_eq!(names[3], "cilium[1].r[1,1]");
        assert_eq!(names[3 + 13], "cilium[1].r[5,2]");
        assert_eq!(names[66 + 9 * 4 + 3 + 2], "cilium[1].R[5,2,3]");
        assert_eq!(names[255], "cilium[1].phase");
        assert_eq!(names[256], "cilium[2].base[1]");
        let unique: std::collections::HashSet<_> = names.iter().collect();
        assert_eq!(unique.len(), names.len());
    }
}
