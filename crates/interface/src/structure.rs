//! The interface state of a structural FMU.

use crate::{CiliaLayout, Mat3, Row, Slot, Vec3, fields};
use serde::{Deserialize, Serialize};

/// What a structural FMU holds of the interface rather than computes, for each cilium: the
/// parameters `base` and `phi`, the inputs `Frest` and `R` (held over a communication step),
/// and whether a parameter changed since the model built its cilia from them.
///
/// It reads and writes its variables in the model's [`CiliaLayout`], whatever other fields
/// the model lists between them ([`get`](Self::get), [`set`](Self::set)); the model computes
/// the outputs (`r`, `v`, `phase`, `power`) itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StructureInterface {
    /// Base of each cilium on the epithelium \[m\].
    bases: Vec<Vec3>,
    /// Phase `phi` of each cilium, eq. (12) \[rad\].
    phis: Vec<f64>,
    /// `Frest` of each node of each cilium \[N\].
    force_at_rest: Vec<Vec<Vec3>>,
    /// `R` of each node of each cilium \[N s/m\].
    resistance: Vec<Vec<Mat3>>,
    /// A parameter changed since the cilia were built.
    stale: bool,
}

impl StructureInterface {
    /// The start values for `row`, each cilium with `nodes` nodes: bases and phases from the
    /// row, `Frest` and `R` zero; stale (no cilium is built yet).
    pub fn new(row: &Row, nodes: usize) -> Self {
        Self {
            bases: (0..row.count).map(|i| row.base(i)).collect(),
            phis: (0..row.count).map(|i| row.phi(i)).collect(),
            force_at_rest: vec![vec![[0.0; 3]; nodes]; row.count],
            resistance: vec![vec![[[0.0; 3]; 3]; nodes]; row.count],
            stale: true,
        }
    }

    /// The same with the start value `resistance` of `R` (one tensor per node) on every cilium.
    pub fn with_resistance(mut self, resistance: &[Mat3]) -> Self {
        for r in &mut self.resistance {
            r.clone_from_slice(resistance);
        }
        self
    }

    /// Base of each cilium \[m\].
    pub fn bases(&self) -> &[Vec3] {
        &self.bases
    }

    /// Phase `phi` of each cilium \[rad\].
    pub fn phis(&self) -> &[f64] {
        &self.phis
    }

    /// `Frest` of each node of each cilium \[N\].
    pub fn force_at_rest(&self) -> &[Vec<Vec3>] {
        &self.force_at_rest
    }

    /// `R` of each node of each cilium \[N s/m\].
    pub fn resistance(&self) -> &[Vec<Mat3>] {
        &self.resistance
    }

    /// Whether a parameter changed since the cilia were built ([`mark_built`](Self::mark_built)).
    pub fn is_stale(&self) -> bool {
        self.stale
    }

    /// The cilia must be built again before outputs are read (a parameter of the model's own,
    /// or the start time, changed).
    pub fn mark_stale(&mut self) {
        self.stale = true;
    }

    /// The cilia are built from the current parameters.
    pub fn mark_built(&mut self) {
        self.stale = false;
    }

    /// The value of `slot` of `layout` if it is one of `base`, `phi`, `Frest`, `R`.
    pub fn get(&self, layout: &CiliaLayout, slot: Slot) -> Option<f64> {
        let (i, k) = (slot.cilium, slot.index);
        let field = layout.field(slot.field);
        Some(if field.is(&fields::BASE) {
            self.bases[i][k]
        } else if field.is(&fields::PHASE_OFFSET) {
            self.phis[i]
        } else if field.is(&fields::FORCE_AT_REST) {
            self.force_at_rest[i][k / 3][k % 3]
        } else if field.is(&fields::RESISTANCE) {
            self.resistance[i][k / 9][k / 3 % 3][k % 3]
        } else {
            return None;
        })
    }

    /// Sets `slot` of `layout` if it is one of `base`, `phi` (both mark the cilia stale),
    /// `Frest`, `R`; whether it was.
    pub fn set(&mut self, layout: &CiliaLayout, slot: Slot, value: f64) -> bool {
        let (i, k) = (slot.cilium, slot.index);
        let field = layout.field(slot.field);
        if field.is(&fields::BASE) {
            self.bases[i][k] = value;
            self.stale = true;
        } else if field.is(&fields::PHASE_OFFSET) {
            self.phis[i] = value;
            self.stale = true;
        } else if field.is(&fields::FORCE_AT_REST) {
            self.force_at_rest[i][k / 3][k % 3] = value;
        } else if field.is(&fields::RESISTANCE) {
            self.resistance[i][k / 9][k / 3 % 3][k % 3] = value;
        } else {
            return false;
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Field, Role, Shape};

    /// A model parameter between the interface's, as the filament's `theta0`.
    const OWN: Field = Field {
        name: "own",
        shape: Shape::Scalar,
        unit: None,
        description: "A parameter of the model's own",
        role: Role::Parameter,
    };

    #[test]
    fn reads_and_writes_its_fields_in_any_layout() {
        let row = Row::along_y(2, 2e-6, 0.5);
        let layout = CiliaLayout::new(
            2,
            3,
            &[
                fields::BASE,
                fields::PHASE_OFFSET,
                OWN,
                fields::FORCE_AT_REST,
                fields::RESISTANCE,
                fields::POSITION,
            ],
        );
        let mut interface = StructureInterface::new(&row, 3);
        assert!(interface.is_stale());
        let value = |i: &StructureInterface, name: &str| {
            let vr = (0..layout.len() as u32)
                .find(|&vr| layout.name(layout.locate(vr).unwrap()) == name)
                .unwrap();
            i.get(&layout, layout.locate(vr).unwrap())
        };
        assert_eq!(value(&interface, "cilium[2].base[2]"), Some(2e-6));
        assert_eq!(value(&interface, "cilium[2].phi"), Some(0.5));
        assert_eq!(value(&interface, "cilium[1].own"), None);
        assert_eq!(value(&interface, "cilium[1].r[1,1]"), None);
        interface.mark_built();
        // every stored slot takes its own value, the model's are left to it
        for slot in layout.slots() {
            let vr = layout.vr(slot.cilium, slot.field, slot.index);
            let stored = interface.set(&layout, slot, 1.0 + vr as f64);
            assert_eq!(
                stored,
                ![2, 5].contains(&slot.field),
                "{}",
                layout.name(slot)
            );
        }
        for slot in layout.slots() {
            let vr = layout.vr(slot.cilium, slot.field, slot.index);
            if let Some(v) = interface.get(&layout, slot) {
                assert_eq!(v, 1.0 + vr as f64, "{}", layout.name(slot));
            }
        }
        assert!(interface.is_stale(), "base and phi mark the cilia stale");
        assert_eq!(
            interface.resistance()[1][2][0][1],
            value(&interface, "cilium[2].R[3,1,2]").unwrap()
        );
        assert_eq!(
            interface.force_at_rest()[0][1][2],
            value(&interface, "cilium[1].Frest[2,3]").unwrap()
        );
        // an FMU state holds it bit for bit
        let bytes = postcard::to_allocvec(&interface).unwrap();
        assert_eq!(
            postcard::from_bytes::<StructureInterface>(&bytes).unwrap(),
            interface
        );
    }

    #[test]
    fn start_resistance_on_every_cilium() {
        let row = Row::along_y(2, 1.0, 0.0);
        let r = [
            [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]],
            [[0.5; 3]; 3],
        ];
        let interface = StructureInterface::new(&row, 2).with_resistance(&r);
        assert_eq!(interface.resistance(), [r.to_vec(), r.to_vec()]);
        assert_eq!(
            interface.force_at_rest(),
            [vec![[0.0; 3]; 2], vec![[0.0; 3]; 2]]
        );
        assert_eq!(interface.bases(), [[0.0; 3], [0.0, 1.0, 0.0]]);
    }
}
