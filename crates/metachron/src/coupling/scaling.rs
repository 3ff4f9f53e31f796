//! The scale of each coupled quantity: what "converged" means for inputs of very different
//! sizes (positions ~1e-6 m, velocities ~1e-4 m/s, forces ~1e-12 N, resistances ~1e-9 N s/m
//! for a cilium), and how IQN-ILS weights them in its least-squares problem.

use std::collections::BTreeMap;

use super::CoupledSystem;
use super::settings::quantity_of;

/// A `coupling.scaling` key that names no quantity of the system's coupled inputs.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("no coupled input of quantity `{key}`")]
pub struct UnknownQuantity {
    /// The key.
    pub key: String,
    /// The quantities of the coupled inputs.
    pub known: Vec<String>,
}

/// The scale $s_q$ of every coupled quantity, and the scaled residual.
///
/// A quantity is a destination instance and a [`quantity_of`] name (`fluid` / `r`,
/// `cilia` / `Frest`). Its scale is the value given in `coupling.scaling` (for every instance
/// with inputs of that name) or, otherwise, automatic: the largest magnitude of its inputs at
/// the first iteration of each step (the iterate and its new value), over the run so far.
/// So the scale never falls to zero once the quantity has been nonzero. A quantity that has
/// been zero throughout (R = 0 under the explicit splitting, a quiescent start) has scale 0
/// and weight 0; it takes the magnitude of the first nonzero value that appears within a
/// step, so a residual is never divided by zero.
#[derive(Debug, Clone)]
pub struct InterfaceScaling {
    /// Per input: its quantity.
    quantity: Vec<usize>,
    /// Per quantity: `instance.name`, for messages.
    names: Vec<String>,
    /// Per quantity: whether its scale was given (never updated).
    given: Vec<bool>,
    /// Per quantity: the scale (0 while unknown).
    scale: Vec<f64>,
    /// Per input: 1 / scale of its quantity, or 0 while the scale is 0.
    weight: Vec<f64>,
}

impl InterfaceScaling {
    /// The quantities of `sys`'s coupled inputs, with the scales given in `given`.
    pub fn new(
        sys: &CoupledSystem,
        given: &BTreeMap<String, f64>,
    ) -> Result<Self, UnknownQuantity> {
        let mut keys: Vec<(String, String)> = Vec::new();
        let mut quantity = Vec::with_capacity(sys.inputs().len());
        for c in 0..sys.inputs().len() {
            let (instance, variable) = sys.input_name(c);
            let key = (instance.to_owned(), quantity_of(variable).to_owned());
            let q = match keys.iter().position(|k| *k == key) {
                Some(q) => q,
                None => {
                    keys.push(key);
                    keys.len() - 1
                }
            };
            quantity.push(q);
        }
        if let Some(key) = given.keys().find(|g| !keys.iter().any(|(_, q)| q == *g)) {
            let mut known: Vec<String> = keys.iter().map(|(_, q)| q.clone()).collect();
            known.sort();
            known.dedup();
            return Err(UnknownQuantity {
                key: key.clone(),
                known,
            });
        }
        let scale: Vec<f64> = keys
            .iter()
            .map(|(_, q)| given.get(q).copied().unwrap_or(0.0))
            .collect();
        let mut scaling = InterfaceScaling {
            weight: vec![0.0; quantity.len()],
            quantity,
            names: keys.iter().map(|(i, q)| format!("{i}.{q}")).collect(),
            given: keys.iter().map(|(_, q)| given.contains_key(q)).collect(),
            scale,
        };
        scaling.update_weights();
        Ok(scaling)
    }

    /// The quantities as `instance.name` and their current scales.
    pub fn scales(&self) -> impl Iterator<Item = (&str, f64)> {
        self.names
            .iter()
            .map(String::as_str)
            .zip(self.scale.iter().copied())
    }

    /// Per input: 1 / scale of its quantity (0 while the scale is 0).
    pub fn weights(&self) -> &[f64] {
        &self.weight
    }

    /// Takes the magnitudes of an iterate `x` and its image `g` into the automatic scales:
    /// every quantity at the first iteration of a step (`first`), later only those whose
    /// scale is still 0.
    pub fn observe(&mut self, first: bool, x: &[f64], g: &[f64]) {
        let mut changed = false;
        for c in 0..self.quantity.len() {
            let q = self.quantity[c];
            if self.given[q] || !(first || self.weight[c] == 0.0) {
                continue;
            }
            let m = x[c].abs().max(g[c].abs());
            if m > self.scale[q] {
                self.scale[q] = m;
                changed = true;
            }
        }
        if changed {
            self.update_weights();
        }
    }

    /// The largest scaled residual $|g_c - x_c| / s_q$ and its input. A residual on a
    /// quantity of scale 0 is 0 (both values are 0 then, see [`observe`](Self::observe)).
    pub fn worst(&self, x: &[f64], g: &[f64]) -> (f64, usize) {
        let mut worst = (0.0, 0);
        for c in 0..self.quantity.len() {
            let r = (g[c] - x[c]).abs();
            let scaled = if self.weight[c] > 0.0 {
                r * self.weight[c]
            } else if r > 0.0 {
                f64::INFINITY
            } else {
                0.0
            };
            if scaled > worst.0 || scaled.is_nan() {
                worst = (scaled, c);
            }
        }
        worst
    }

    /// Sets the scales (those of [`scales`](Self::scales), from a checkpoint); an error when
    /// their number differs from the number of quantities.
    pub fn set_scales(&mut self, scales: &[f64]) -> Result<(), String> {
        if scales.len() != self.scale.len() {
            return Err(format!(
                "{} coupled quantities, the checkpoint has scales of {}",
                self.scale.len(),
                scales.len()
            ));
        }
        self.scale.copy_from_slice(scales);
        self.update_weights();
        Ok(())
    }

    fn update_weights(&mut self) {
        for c in 0..self.quantity.len() {
            let s = self.scale[self.quantity[c]];
            self.weight[c] = if s > 0.0 { 1.0 / s } else { 0.0 };
        }
    }
}
