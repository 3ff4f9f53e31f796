//! Aitken's dynamic relaxation (Küttler & Wall 2008) for the strong coupling of `strong.rs`.

use super::AccelerationState;
use super::scaling::InterfaceScaling;
use super::settings::AitkenSettings;
use super::strong::Acceleration;

/// Aitken's dynamic relaxation: with the residual $r_k = G(x_k) - x_k$,
/// $x_{k+1} = x_k + \omega_k r_k$,
/// $\omega_k = -\omega_{k-1}\, \tilde r_{k-1}^\top (\tilde r_k - \tilde r_{k-1}) /
/// \lVert \tilde r_k - \tilde r_{k-1}\rVert^2$, $\omega_0$ = `initial_relaxation`,
/// $|\omega_k| \le$ `max_relaxation`, where $\tilde r = D r$ is the residual scaled by the
/// quantities' scales ($D$ = [`InterfaceScaling::weights`]), so that positions, velocities and
/// forces count alike. The factor restarts from $\omega_0$ at every step.
#[derive(Debug, Clone)]
pub struct Aitken {
    initial_relaxation: f64,
    max_relaxation: f64,
    omega: f64,
    /// The scaled residual of the previous iteration, once there is one.
    previous: Vec<f64>,
    residual: Vec<f64>,
    has_previous: bool,
}

impl Aitken {
    /// Aitken relaxation for `inputs` coupled inputs.
    pub fn new(settings: &AitkenSettings, inputs: usize) -> Self {
        Aitken {
            initial_relaxation: settings.initial_relaxation,
            max_relaxation: settings.max_relaxation,
            omega: settings.initial_relaxation,
            previous: vec![0.0; inputs],
            residual: vec![0.0; inputs],
            has_previous: false,
        }
    }

    /// The relaxation factor of the last iteration.
    pub fn relaxation(&self) -> f64 {
        self.omega
    }
}

impl Acceleration for Aitken {
    fn name(&self) -> &'static str {
        "aitken"
    }

    fn begin_step(&mut self) {
        self.omega = self.initial_relaxation;
        self.has_previous = false;
    }

    fn next_iterate(
        &mut self,
        iterate: &[f64],
        image: &[f64],
        scaling: &InterfaceScaling,
        next: &mut [f64],
    ) {
        let w = scaling.weights();
        for c in 0..self.residual.len() {
            self.residual[c] = w[c] * (image[c] - iterate[c]);
        }
        if self.has_previous {
            let (mut num, mut den) = (0.0, 0.0);
            for c in 0..self.residual.len() {
                let d = self.residual[c] - self.previous[c];
                num += self.previous[c] * d;
                den += d * d;
            }
            if den > 0.0 {
                self.omega =
                    (-self.omega * num / den).clamp(-self.max_relaxation, self.max_relaxation);
            }
        }
        for c in 0..next.len() {
            next[c] = iterate[c] + self.omega * (image[c] - iterate[c]);
        }
        std::mem::swap(&mut self.previous, &mut self.residual);
        self.has_previous = true;
    }

    fn end_step(&mut self, _accepted: bool) {}

    fn state(&self) -> AccelerationState {
        AccelerationState::Aitken { omega: self.omega }
    }

    fn set_state(&mut self, state: AccelerationState) -> Result<(), String> {
        match state {
            AccelerationState::Aitken { omega } => {
                self.omega = omega;
                Ok(())
            }
            other => Err(format!("aitken cannot continue from {other:?}")),
        }
    }
}
