//! The interface state of a fluid FMU.

use crate::{CiliaLayout, Field, Geometry, Mat3, Role, Slot, Vec3, fields};
use metachron_fmi::{Causality, Variable};
use serde::{Deserialize, Serialize};

/// Every variable of a fluid FMU: the inputs `r` and `v`, the outputs `F`, `Frest`, `R` of
/// every node and `flux_y`, the parameter `implicit_interface`, and whether the outputs are
/// current with the inputs.
///
/// Its [`CiliaLayout`] is that of [`FluidInterface::FIELDS`]; after it come
/// `implicit_interface` (value reference `len`) and `flux_y` (`len + 1`). The model computes
/// the outputs from [`positions`](Self::positions) and [`velocities`](Self::velocities) and
/// hands them over with [`publish`](Self::publish). An FMU state holds the inputs and the
/// switch; the outputs are computed again after a restore.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(from = "FluidInputs", into = "FluidInputs")]
pub struct FluidInterface {
    layout: CiliaLayout,
    /// Output `R` and `Frest = F + R v` (true), or `R = 0` and `Frest = F` (false).
    implicit: bool,
    /// `r` of each node of each cilium \[m\].
    positions: Vec<Vec<Vec3>>,
    /// `v` of each node of each cilium \[m/s\].
    velocities: Vec<Vec<Vec3>>,
    /// `F` of each node of each cilium \[N\].
    force: Vec<Vec<Vec3>>,
    /// `Frest` of each node of each cilium \[N\].
    force_at_rest: Vec<Vec<Vec3>>,
    /// `R` of each node of each cilium \[N s/m\].
    resistance: Vec<Vec<Mat3>>,
    /// Volume flux along +y \[m³/s\].
    flux_y: f64,
    /// An input changed since the outputs were published.
    stale: bool,
}

/// The outputs of a [`FluidInterface`] as published (`F`, `Frest`, `R`, `flux_y`), for a
/// model whose FMU state must carry them because computing them again costs too much or
/// would not repeat them bit for bit ([`FluidInterface::outputs`],
/// [`FluidInterface::restore_outputs`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FluidOutputs {
    force: Vec<Vec<Vec3>>,
    force_at_rest: Vec<Vec<Vec3>>,
    resistance: Vec<Vec<Mat3>>,
    flux_y: f64,
}

/// What an FMU state holds of a [`FluidInterface`].
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FluidInputs {
    implicit: bool,
    positions: Vec<Vec<Vec3>>,
    velocities: Vec<Vec<Vec3>>,
}

impl From<FluidInterface> for FluidInputs {
    fn from(f: FluidInterface) -> Self {
        Self {
            implicit: f.implicit,
            positions: f.positions,
            velocities: f.velocities,
        }
    }
}

impl From<FluidInputs> for FluidInterface {
    fn from(s: FluidInputs) -> Self {
        let (cilia, nodes) = (s.positions.len(), s.positions.first().map_or(0, Vec::len));
        Self {
            layout: CiliaLayout::new(cilia, nodes, &Self::FIELDS),
            implicit: s.implicit,
            positions: s.positions,
            velocities: s.velocities,
            force: vec![vec![[0.0; 3]; nodes]; cilia],
            force_at_rest: vec![vec![[0.0; 3]; nodes]; cilia],
            resistance: vec![vec![[[0.0; 3]; 3]; nodes]; cilia],
            flux_y: 0.0,
            stale: true,
        }
    }
}

impl FluidInterface {
    /// The per-cilium variables of a fluid FMU, in value-reference order.
    pub const FIELDS: [Field; 5] = [
        fields::POSITION.with_role(Role::Input),
        fields::VELOCITY.with_role(Role::Input),
        fields::FORCE_AT_REST.with_role(Role::Output),
        fields::RESISTANCE.with_role(Role::Output),
        fields::FORCE,
    ];
    /// Position of `r` in [`FIELDS`](Self::FIELDS).
    pub const POSITION: usize = 0;
    /// Position of `v` in [`FIELDS`](Self::FIELDS).
    pub const VELOCITY: usize = 1;
    /// Position of `Frest` in [`FIELDS`](Self::FIELDS).
    pub const FORCE_AT_REST: usize = 2;
    /// Position of `R` in [`FIELDS`](Self::FIELDS).
    pub const RESISTANCE: usize = 3;
    /// Position of `F` in [`FIELDS`](Self::FIELDS).
    pub const FORCE: usize = 4;

    /// The start values for `geometry`: straight cilia at rest ([`Geometry::straight`]),
    /// outputs zero and stale, `implicit_interface` true.
    pub fn new(geometry: &Geometry) -> Self {
        let (cilia, nodes) = (geometry.count, geometry.nodes());
        FluidInputs {
            implicit: true,
            positions: (0..cilia)
                .map(|i| (0..nodes).map(|j| geometry.straight(i, j)).collect())
                .collect(),
            velocities: vec![vec![[0.0; 3]; nodes]; cilia],
        }
        .into()
    }

    /// The per-cilium variables.
    pub fn layout(&self) -> &CiliaLayout {
        &self.layout
    }

    /// The variable table: the layout's variables (start values those of `self`, the inputs
    /// each output depends on from `depends_on`), then `implicit_interface` and `flux_y`
    /// (described by `flux_description`, depending on every input).
    pub fn variables(
        &self,
        depends_on: impl Fn(Slot) -> Vec<String>,
        flux_description: &str,
    ) -> Vec<Variable> {
        let mut variables = self.layout.variables(
            |slot| match slot.field {
                Self::POSITION => self.positions[slot.cilium][slot.index / 3][slot.index % 3],
                Self::VELOCITY => self.velocities[slot.cilium][slot.index / 3][slot.index % 3],
                _ => 0.0,
            },
            depends_on,
        );
        variables.push(Variable::boolean_parameter(
            "implicit_interface",
            "Output the resistance R and Frest = F + R v (true), or R = 0 and Frest = F for the \
             explicit splitting of the paper (false)",
            self.implicit,
        ));
        let all_inputs: Vec<String> = variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name.clone())
            .collect();
        variables.push(
            Variable::real_output("flux_y", flux_description, Some("m3/s")).depends_on(all_inputs),
        );
        variables
    }

    /// The names of the inputs `r` and `v` of the node that the per-node output `slot` belongs
    /// to: the declared dependencies of a fluid whose node outputs are declared as depending
    /// on their own node (the Stokeslet and ASL FMUs; their crate docs say why).
    pub fn own_node_inputs(&self, slot: Slot) -> Vec<String> {
        let node = slot.index / if slot.field == Self::RESISTANCE { 9 } else { 3 };
        [Self::POSITION, Self::VELOCITY]
            .iter()
            .flat_map(|&field| {
                (0..3).map(move |a| Slot {
                    cilium: slot.cilium,
                    field,
                    index: 3 * node + a,
                })
            })
            .map(|s| self.layout.name(s))
            .collect()
    }

    /// `r` of each node of each cilium \[m\].
    pub fn positions(&self) -> &[Vec<Vec3>] {
        &self.positions
    }

    /// `v` of each node of each cilium \[m/s\].
    pub fn velocities(&self) -> &[Vec<Vec3>] {
        &self.velocities
    }

    /// Whether the outputs must be computed again before they are read.
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// The outputs must be computed again (the time or the model's own state changed).
    pub fn mark_stale(&mut self) {
        self.stale = true;
    }

    /// The outputs `F`, `Frest`, `R` of cilium `cilium` (0-based), computed at the current
    /// inputs. Without `implicit_interface` they become `R = 0` and `Frest = F`.
    pub fn publish(
        &mut self,
        cilium: usize,
        force: &[Vec3],
        force_at_rest: &[Vec3],
        resistance: &[Mat3],
    ) {
        self.force[cilium].clone_from_slice(force);
        if self.implicit {
            self.force_at_rest[cilium].clone_from_slice(force_at_rest);
            self.resistance[cilium].clone_from_slice(resistance);
        } else {
            self.force_at_rest[cilium].clone_from_slice(force);
            self.resistance[cilium].fill([[0.0; 3]; 3]);
        }
    }

    /// The output `flux_y` \[m³/s\], computed with the outputs published: they are current.
    pub fn publish_flux_y(&mut self, flux_y: f64) {
        self.flux_y = flux_y;
        self.stale = false;
    }

    /// The outputs, when they are current with the inputs (`None` when stale).
    pub fn outputs(&self) -> Option<FluidOutputs> {
        (!self.stale).then(|| FluidOutputs {
            force: self.force.clone(),
            force_at_rest: self.force_at_rest.clone(),
            resistance: self.resistance.clone(),
            flux_y: self.flux_y,
        })
    }

    /// Puts back outputs that [`outputs`](Self::outputs) returned for the same inputs; they
    /// are then current.
    pub fn restore_outputs(&mut self, outputs: FluidOutputs) {
        self.force = outputs.force;
        self.force_at_rest = outputs.force_at_rest;
        self.resistance = outputs.resistance;
        self.flux_y = outputs.flux_y;
        self.stale = false;
    }

    /// `fmi2GetReal`: a variable of [`variables`](Self::variables), NaN for any other.
    pub fn get_real(&self, vr: u32) -> f64 {
        let Some(Slot {
            cilium: i,
            field,
            index,
        }) = self.layout.locate(vr)
        else {
            return if vr as usize == self.layout.len() + 1 {
                self.flux_y
            } else {
                f64::NAN
            };
        };
        let (node, a) = (index / 3, index % 3);
        match field {
            Self::POSITION => self.positions[i][node][a],
            Self::VELOCITY => self.velocities[i][node][a],
            Self::FORCE_AT_REST => self.force_at_rest[i][node][a],
            Self::RESISTANCE => self.resistance[i][index / 9][index / 3 % 3][index % 3],
            Self::FORCE => self.force[i][node][a],
            _ => f64::NAN,
        }
    }

    /// `fmi2SetReal`: sets an input `r` or `v`; any per-cilium variable marks the outputs
    /// stale, others are ignored.
    pub fn set_real(&mut self, vr: u32, value: f64) {
        if let Some(Slot {
            cilium: i,
            field,
            index,
        }) = self.layout.locate(vr)
        {
            match field {
                Self::POSITION => self.positions[i][index / 3][index % 3] = value,
                Self::VELOCITY => self.velocities[i][index / 3][index % 3] = value,
                _ => {}
            }
            self.stale = true;
        }
    }

    /// The parameter `implicit_interface`.
    pub fn implicit(&self) -> bool {
        self.implicit
    }

    /// Sets `implicit_interface`; the outputs are stale.
    pub fn set_implicit(&mut self, implicit: bool) {
        self.implicit = implicit;
        self.stale = true;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geometry() -> Geometry {
        Geometry::along_y(2, 2e-6, 7e-6, 4)
    }

    /// Value reference of `cilium[i].field[j,a]` (0-based) in the layout of 5 nodes.
    fn vr(f: &FluidInterface, i: usize, field: usize, j: usize, a: usize) -> u32 {
        let per_node = if field == FluidInterface::RESISTANCE {
            9
        } else {
            3
        };
        f.layout().vr(i, field, per_node * j + a)
    }

    #[test]
    fn inputs_in_outputs_out_and_the_explicit_splitting() {
        let mut f = FluidInterface::new(&geometry());
        let variables = f.variables(|_| Vec::new(), "flux");
        let len = f.layout().len();
        assert_eq!(variables.len(), len + 2);
        assert_eq!(variables[len].name, "implicit_interface");
        assert_eq!(variables[len + 1].name, "flux_y");
        // straight cilia at rest
        assert_eq!(f.get_real(vr(&f, 1, FluidInterface::POSITION, 4, 0)), 7e-6);
        assert_eq!(f.get_real(vr(&f, 1, FluidInterface::POSITION, 4, 1)), 2e-6);
        assert_eq!(f.get_real(vr(&f, 1, FluidInterface::VELOCITY, 4, 1)), 0.0);
        assert!(f.get_real(len as u32).is_nan() && f.get_real(len as u32 + 2).is_nan());
        f.set_real(vr(&f, 0, FluidInterface::VELOCITY, 2, 1), 3.0);
        assert_eq!(f.velocities()[0][2], [0.0, 3.0, 0.0]);
        assert!(f.is_stale());
        let force = vec![[1.0, 2.0, 3.0]; 5];
        let at_rest = vec![[4.0, 5.0, 6.0]; 5];
        let resistance = vec![[[7.0, 8.0, 9.0], [1.5; 3], [2.5; 3]]; 5];
        for implicit in [true, false] {
            f.set_implicit(implicit);
            f.publish(1, &force, &at_rest, &resistance);
            f.publish_flux_y(0.25);
            assert!(!f.is_stale());
            let get = |field, j, a| f.get_real(vr(&f, 1, field, j, a));
            assert_eq!(get(FluidInterface::FORCE, 3, 1), 2.0);
            let (frest, r) = if implicit { (5.0, 8.0) } else { (2.0, 0.0) };
            assert_eq!(get(FluidInterface::FORCE_AT_REST, 3, 1), frest);
            assert_eq!(get(FluidInterface::RESISTANCE, 3, 1), r, "R[4,1,2]");
            assert_eq!(f.get_real(len as u32 + 1), 0.25);
        }
    }

    #[test]
    fn a_state_holds_the_inputs_and_the_switch() {
        let mut f = FluidInterface::new(&geometry());
        f.set_real(vr(&f, 1, FluidInterface::POSITION, 3, 2), 1e-7);
        f.set_real(vr(&f, 0, FluidInterface::VELOCITY, 1, 0), -2e-4);
        f.set_implicit(false);
        f.publish(0, &[[1.0; 3]; 5], &[[1.0; 3]; 5], &[[[1.0; 3]; 3]; 5]);
        f.publish_flux_y(1.0);
        let bytes = postcard::to_allocvec(&f).unwrap();
        let restored: FluidInterface = postcard::from_bytes(&bytes).unwrap();
        assert_eq!(restored.layout(), f.layout());
        assert_eq!(restored.positions(), f.positions());
        assert_eq!(restored.velocities(), f.velocities());
        assert!(!restored.implicit());
        assert!(restored.is_stale(), "outputs are computed again");
        assert_eq!(
            restored.get_real(vr(&f, 0, FluidInterface::FORCE, 0, 0)),
            0.0
        );
    }
}
