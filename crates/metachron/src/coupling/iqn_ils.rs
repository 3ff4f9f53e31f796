//! IQN-ILS: the interface quasi-Newton method with an approximation of the inverse Jacobian
//! from a least-squares model (Degroote, Bathe & Vierendeels, Comput. Struct. 87 (2009) 793),
//! for the strong coupling of `strong.rs`.
//!
//! With the iterates $x_i$, their images $\tilde x_i = G(x_i)$ and residuals
//! $r_i = \tilde x_i - x_i$, every iteration adds the column pair
//! $\Delta r = r_k - r_{k-1}$, $\Delta\tilde x = \tilde x_k - \tilde x_{k-1}$ to the matrices
//! $V$ and $W$ (newest first). The coefficients $\alpha$ of the combination of past changes
//! that best cancels the residual solve the least-squares problem
//! $\min_\alpha \lVert D (V\alpha + r_k) \rVert_2$, scaled by the quantities' scales
//! ($D$ = [`InterfaceScaling::weights`]), and the next iterate is
//! $x_{k+1} = \tilde x_k + W\alpha$. For an affine $G$ on $n$ unknowns this is a Krylov
//! method: $x_{k+1} = G(y_k)$ where $y_k$ minimises the residual over the affine span of
//! $x_0 \dots x_k$ (GMRES), so iterate $x_{n+1}$ at the latest is the fixed point, confirmed
//! by the $(n+2)$-th evaluation of $G$ (tested).
//!
//! - Without any column (the first iteration of the run, or of every step when
//!   `reused_windows = 0`), the step is a relaxation $x_1 = x_0 + \omega_0 r_0$.
//! - The columns of the last `reused_windows` accepted steps stay in the model (IQN-ILS(q)),
//!   so that after the first steps even the first iteration of a step is a quasi-Newton one;
//!   at most `max_columns` are kept (the oldest go first).
//! - The least-squares problem is solved by a QR decomposition of $DV$, rebuilt every
//!   iteration by modified Gram-Schmidt (repeated where it cancels), newest column first.
//!   The QR2 filter (Haelterman, Bogaers, Scheufele, Uekermann & Mehl, Comput. Struct. 171
//!   (2016) 9) drops a column whose part orthogonal to the newer ones is shorter than
//!   `filter_limit` times the column: (nearly) dependent information, which would make $R$
//!   singular or amplify noise. A zero column (unchanged data) is always dropped, and so is
//!   every column beyond the number of unknowns, so more columns than unknowns never reach
//!   the solve. A column that is only round-off (its norm below 1e3 epsilons of the data it
//!   is the difference of, as when a map makes no progress) is not added at all: the
//!   relative QR2 test alone would keep it and take a huge step along it.

use std::collections::VecDeque;

use super::AccelerationState;
use super::scaling::InterfaceScaling;
use super::settings::{IqnIlsSettings, QrFilter};
use super::strong::Acceleration;

/// The orthogonal part, relative to the column, below which `filter = "none"` drops a
/// column: dependent to round-off.
const DEPENDENT: f64 = 1e-13;

/// A new column is round-off, not information, when its weighted norm is below this many
/// machine epsilons times the weighted norms of the four vectors it is the difference of
/// (the iterates and images of the last two iterations).
const ROUND_OFF: f64 = 1e3;

/// One column pair of the model.
#[derive(Debug, Clone)]
struct Column {
    /// The step (window) it comes from.
    window: u64,
    /// $\Delta r$, raw units.
    dr: Vec<f64>,
    /// $\Delta \tilde x$, raw units.
    dg: Vec<f64>,
}

/// The IQN-ILS acceleration (see the module documentation of `iqn_ils.rs`).
#[derive(Debug, Clone)]
pub struct IqnIls {
    initial_relaxation: f64,
    max_columns: usize,
    reused_windows: u64,
    limit: f64,
    n: usize,
    window: u64,
    /// Newest first.
    columns: VecDeque<Column>,
    /// Dropped columns, kept for their allocations.
    spare: Vec<Column>,
    previous_residual: Vec<f64>,
    previous_image: Vec<f64>,
    /// Weighted norms of the previous iterate and image.
    previous_size: f64,
    has_previous: bool,
    residual: Vec<f64>,
    /// Orthonormal columns of Q, `n` values each.
    q: Vec<f64>,
    /// R, column-major with leading dimension `max_columns`.
    r: Vec<f64>,
    scratch: Vec<f64>,
    coefficients: Vec<f64>,
    dropped: Vec<bool>,
    filtered: u64,
}

impl IqnIls {
    /// IQN-ILS for `inputs` coupled inputs.
    pub fn new(settings: &IqnIlsSettings, inputs: usize) -> Self {
        let m = settings.max_columns.max(1);
        IqnIls {
            initial_relaxation: settings.initial_relaxation,
            max_columns: m,
            reused_windows: settings.reused_windows as u64,
            limit: match settings.filter {
                QrFilter::Qr2 => settings.filter_limit.max(DEPENDENT),
                QrFilter::None => DEPENDENT,
            },
            n: inputs,
            window: 0,
            columns: VecDeque::with_capacity(m + 1),
            spare: Vec::new(),
            previous_residual: vec![0.0; inputs],
            previous_image: vec![0.0; inputs],
            previous_size: 0.0,
            has_previous: false,
            residual: vec![0.0; inputs],
            q: Vec::new(),
            r: Vec::new(),
            scratch: vec![0.0; inputs],
            coefficients: Vec::new(),
            dropped: Vec::new(),
            filtered: 0,
        }
    }

    /// Columns in the model now.
    pub fn columns(&self) -> usize {
        self.columns.len()
    }

    /// Columns the QR filter has dropped so far.
    pub fn filtered(&self) -> u64 {
        self.filtered
    }

    /// Adds the column of the last two iterations, unless it is round-off: its weighted
    /// norm below [`ROUND_OFF`] epsilons of the weighted sizes of the vectors it comes from
    /// (`size`: those of this iteration). A map that does not change its residual (no
    /// progress) gives such columns, which would otherwise pass the relative QR2 test.
    fn push_column(&mut self, image: &[f64], weights: &[f64], size: f64) {
        let change: f64 = (0..self.n)
            .map(|c| (weights[c] * (self.residual[c] - self.previous_residual[c])).powi(2))
            .sum::<f64>()
            .sqrt();
        let noise = ROUND_OFF * f64::EPSILON * (size + self.previous_size);
        // Also refuses NaN.
        if change.partial_cmp(&noise) != Some(std::cmp::Ordering::Greater) {
            self.filtered += 1;
            return;
        }
        let mut column = self.spare.pop().unwrap_or_else(|| Column {
            window: 0,
            dr: vec![0.0; self.n],
            dg: vec![0.0; self.n],
        });
        column.window = self.window;
        for (c, (dr, dg)) in column.dr.iter_mut().zip(&mut column.dg).enumerate() {
            *dr = self.residual[c] - self.previous_residual[c];
            *dg = image[c] - self.previous_image[c];
        }
        self.columns.push_front(column);
    }

    /// Drops the columns of steps older than `reused_windows` and those beyond
    /// `max_columns`, oldest first.
    fn trim(&mut self) {
        while let Some(oldest) = self.columns.back() {
            if oldest.window + self.reused_windows < self.window
                || self.columns.len() > self.max_columns
            {
                let column = self.columns.pop_back().expect("a column");
                self.spare.push(column);
            } else {
                break;
            }
        }
    }

    /// QR decomposition of the weighted $\Delta r$ columns, newest first, with the filter:
    /// dropped columns leave the model. Returns the number of columns kept.
    fn factorize(&mut self, weights: &[f64]) -> usize {
        let (n, m) = (self.n, self.columns.len());
        let ld = self.max_columns;
        self.q.resize(ld * n, 0.0);
        self.r.resize(ld * ld, 0.0);
        self.dropped.clear();
        self.dropped.resize(m, false);
        let mut kept = 0;
        for j in 0..m {
            let v = &mut self.scratch;
            for ((v, w), dr) in v.iter_mut().zip(weights).zip(&self.columns[j].dr) {
                *v = w * dr;
            }
            let norm0 = norm(v);
            let rcol = &mut self.r[kept * ld..(kept + 1) * ld];
            rcol.iter_mut().for_each(|x| *x = 0.0);
            // Modified Gram-Schmidt, repeated once when the first pass cancelled more than
            // half the column's length (Kahan and Parlett's "twice is enough", Giraud et
            // al. 2005).
            let mut before = norm0;
            for _ in 0..2 {
                for (i, ri) in rcol.iter_mut().enumerate().take(kept) {
                    let qi = &self.q[i * n..(i + 1) * n];
                    let h = dot(qi, v);
                    *ri += h;
                    for (v, q) in v.iter_mut().zip(qi) {
                        *v -= h * q;
                    }
                }
                let after = norm(v);
                if kept == 0 || after > std::f64::consts::FRAC_1_SQRT_2 * before {
                    break;
                }
                before = after;
            }
            let orthogonal = norm(v);
            // Also drops a zero column (0 > 0 is false) and one made of NaN.
            let independent =
                orthogonal.partial_cmp(&(self.limit * norm0)) == Some(std::cmp::Ordering::Greater);
            if !independent || kept == n {
                self.dropped[j] = true;
                continue;
            }
            rcol[kept] = orthogonal;
            let qk = &mut self.q[kept * n..(kept + 1) * n];
            for (q, v) in qk.iter_mut().zip(v.iter()) {
                *q = v / orthogonal;
            }
            kept += 1;
        }
        if kept < m {
            self.filtered += (m - kept) as u64;
            let all = std::mem::take(&mut self.columns);
            for (j, column) in all.into_iter().enumerate() {
                if self.dropped[j] {
                    self.spare.push(column);
                } else {
                    self.columns.push_back(column);
                }
            }
        }
        kept
    }
}

/// The dot product, with four partial sums so that the compiler can vectorise it (a single
/// running sum is a chain of dependent additions).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (a4, b4) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = a4
        .remainder()
        .iter()
        .zip(b4.remainder())
        .map(|(x, y)| x * y)
        .sum();
    let mut sums = [0.0; 4];
    for (x, y) in a4.zip(b4) {
        for k in 0..4 {
            sums[k] += x[k] * y[k];
        }
    }
    (sums[0] + sums[1]) + (sums[2] + sums[3]) + tail
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

impl Acceleration for IqnIls {
    fn name(&self) -> &'static str {
        "iqn-ils"
    }

    fn begin_step(&mut self) {
        self.window += 1;
        self.has_previous = false;
    }

    fn next_iterate(
        &mut self,
        iterate: &[f64],
        image: &[f64],
        scaling: &InterfaceScaling,
        next: &mut [f64],
    ) {
        let n = self.n;
        let w = scaling.weights();
        for ((r, g), x) in self.residual.iter_mut().zip(image).zip(iterate) {
            *r = g - x;
        }
        let weighted_norm = |v: &[f64]| -> f64 {
            v.iter()
                .zip(w)
                .map(|(x, w)| (x * w).powi(2))
                .sum::<f64>()
                .sqrt()
        };
        let size = weighted_norm(iterate) + weighted_norm(image);
        if self.has_previous {
            self.push_column(image, w, size);
        }
        self.trim();
        self.previous_residual.copy_from_slice(&self.residual);
        self.previous_image.copy_from_slice(image);
        self.previous_size = size;
        self.has_previous = true;

        let kept = self.factorize(w);
        if kept == 0 {
            for ((next, x), r) in next.iter_mut().zip(iterate).zip(&self.residual) {
                *next = x + self.initial_relaxation * r;
            }
            return;
        }
        // alpha = -R^{-1} Q^T D r.
        let ld = self.max_columns;
        for ((s, w), r) in self.scratch.iter_mut().zip(w).zip(&self.residual) {
            *s = w * r;
        }
        self.coefficients.clear();
        for i in 0..kept {
            let qi = &self.q[i * n..(i + 1) * n];
            self.coefficients.push(-dot(qi, &self.scratch));
        }
        for i in (0..kept).rev() {
            let mut s = self.coefficients[i];
            for j in i + 1..kept {
                s -= self.r[j * ld + i] * self.coefficients[j];
            }
            self.coefficients[i] = s / self.r[i * ld + i];
        }
        next.copy_from_slice(image);
        for (j, column) in self.columns.iter().enumerate() {
            let a = self.coefficients[j];
            for (next, dg) in next.iter_mut().zip(&column.dg) {
                *next += a * dg;
            }
        }
    }

    fn end_step(&mut self, accepted: bool) {
        if !accepted {
            while self
                .columns
                .front()
                .is_some_and(|c| c.window == self.window)
            {
                let column = self.columns.pop_front().expect("a column");
                self.spare.push(column);
            }
        }
    }

    fn state(&self) -> AccelerationState {
        AccelerationState::IqnIls {
            window: self.window,
            filtered: self.filtered,
            columns: self
                .columns
                .iter()
                .map(|c| (c.window, c.dr.clone(), c.dg.clone()))
                .collect(),
        }
    }

    fn set_state(&mut self, state: AccelerationState) -> Result<(), String> {
        let AccelerationState::IqnIls {
            window,
            filtered,
            columns,
        } = state
        else {
            return Err(format!("iqn-ils cannot continue from {state:?}"));
        };
        if columns.len() > self.max_columns {
            return Err(format!(
                "the checkpoint has {} columns, max_columns is {}",
                columns.len(),
                self.max_columns
            ));
        }
        if let Some((_, dr, dg)) = columns
            .iter()
            .find(|(_, dr, dg)| dr.len() != self.n || dg.len() != self.n)
        {
            return Err(format!(
                "a column of the checkpoint has {} and {} values, the system has {} coupled inputs",
                dr.len(),
                dg.len(),
                self.n
            ));
        }
        self.window = window;
        self.filtered = filtered;
        self.spare.extend(self.columns.drain(..));
        self.columns.extend(
            columns
                .into_iter()
                .map(|(window, dr, dg)| Column { window, dr, dg }),
        );
        self.has_previous = false;
        Ok(())
    }
}
