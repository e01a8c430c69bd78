//! Particle storage: struct of arrays, one contiguous `Vec` per field.

/// The particles' state, struct-of-arrays. Index order is the solver's working order
/// (sorted by neighbour cell, so it changes every step); `id` is the stable identity.
///
/// Units are code units: positions in length, velocities in length/time, `mass` in mass,
/// `h` (smoothing length) in length and `density` the SPH surface density (mass/length²).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Particles {
    /// x position.
    pub x: Vec<f64>,
    /// y position.
    pub y: Vec<f64>,
    /// x velocity.
    pub vx: Vec<f64>,
    /// y velocity.
    pub vy: Vec<f64>,
    /// Particle mass.
    pub mass: Vec<f64>,
    /// Smoothing length.
    pub h: Vec<f64>,
    /// Surface density by summation, `Σ_a = Σ_b m_b W(r_ab, h_a)`.
    pub density: Vec<f64>,
    /// Stable particle identity, 0..N at creation.
    pub id: Vec<u32>,
}

impl Particles {
    /// Empty storage with room for `n` particles.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            vx: Vec::with_capacity(n),
            vy: Vec::with_capacity(n),
            mass: Vec::with_capacity(n),
            h: Vec::with_capacity(n),
            density: Vec::with_capacity(n),
            id: Vec::with_capacity(n),
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Appends a particle at `(x, y)` with velocity `(vx, vy)`, mass `m` and smoothing length
    /// `h`; its id is its creation index and its density is filled in by the solver.
    pub fn push(&mut self, x: f64, y: f64, vx: f64, vy: f64, m: f64, h: f64) {
        let id = u32::try_from(self.len()).expect("particle count fits in u32");
        self.x.push(x);
        self.y.push(y);
        self.vx.push(vx);
        self.vy.push(vy);
        self.mass.push(m);
        self.h.push(h);
        self.density.push(0.0);
        self.id.push(id);
    }

    /// A copy with the particles in id order (for output), independent of the working order.
    pub fn in_id_order(&self) -> Particles {
        let n = self.len();
        let mut out = Particles {
            x: vec![0.0; n],
            y: vec![0.0; n],
            vx: vec![0.0; n],
            vy: vec![0.0; n],
            mass: vec![0.0; n],
            h: vec![0.0; n],
            density: vec![0.0; n],
            id: vec![0; n],
        };
        for i in 0..n {
            let k = self.id[i] as usize;
            out.x[k] = self.x[i];
            out.y[k] = self.y[i];
            out.vx[k] = self.vx[i];
            out.vy[k] = self.vy[i];
            out.mass[k] = self.mass[i];
            out.h[k] = self.h[i];
            out.density[k] = self.density[i];
            out.id[k] = self.id[i];
        }
        out
    }
}
