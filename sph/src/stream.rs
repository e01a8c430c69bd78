//! The mass-transfer stream: particles injected just inside L1.
//!
//! Particle `k = 0, 1, 2, …` is born when `Ṁ t` first reaches `(k + 1) m` (mass rate `Ṁ`,
//! particle mass `m`), so the injected mass is `m ⌊Ṁ t / m⌋`, within one particle of `Ṁ t`.
//! It is placed at `x = b₁ − δ` on the primary's side of L1 (`b₁` from the primary, offset
//! `δ`), at a height `y = η_k` across the nozzle drawn from a Gaussian of width `σ`, and moves
//! (corotating frame) at the inflow speed `u` along the Lubow & Shu (1975, ApJ 198, 383)
//! stream direction ([`Binary::stream_direction`]): the direction of the growing mode of the
//! linearised motion about L1, which a stream of low sound speed `c ≪ a Ω` follows. The
//! default width is that of isothermal gas at rest in the potential across the nozzle,
//! `Φ ≈ Φ(L1) + ½ (A − 1) η²` (`A = μ₁/b₁³ + μ₂/(1−b₁)³`): `σ = c / ((A − 1)^{1/2} Ω)`.
//!
//! The heights come from the two-dimensional R2 low-discrepancy sequence (Roberts 2018,
//! "The unreasonable effectiveness of quasirandom sequences") through the Box–Muller
//! transform, so injection is deterministic and fills the Gaussian evenly.

use roche_potential::Binary;

/// The stream of a run (see the module documentation). Positions are primary-centred and
/// corotating; the particles carry canonical momentum `p = v + ẑ × x`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct L1Stream {
    /// Mass rate `Ṁ` (mass per time).
    pub mdot: f64,
    /// Particle mass `m`.
    pub particle_mass: f64,
    /// Inflow speed `u` along the stream direction (corotating frame).
    pub speed: f64,
    /// Gaussian width `σ` of the heights across the nozzle (length; 0: all on the axis).
    pub spread: f64,
    /// Smoothing length of the new particles.
    pub h: f64,
    origin: [f64; 2],
    direction: [f64; 2],
}

impl L1Stream {
    /// The stream of `binary` injected `offset` inside L1 (see the module documentation).
    pub fn new(
        binary: &Binary,
        mdot: f64,
        particle_mass: f64,
        speed: f64,
        spread: f64,
        offset: f64,
        h: f64,
    ) -> Self {
        Self {
            mdot,
            particle_mass,
            speed,
            spread,
            h,
            origin: [binary.l1() - offset, 0.0],
            direction: binary.stream_direction(),
        }
    }

    /// The default width `c / (A − 1)^{1/2}` for sound speed `c` (code units, `Ω = 1`).
    pub fn isothermal_width(binary: &Binary, sound_speed: f64) -> f64 {
        sound_speed / (binary.l1_tidal_coefficient() - 1.0).sqrt()
    }

    /// The injection point on the axis, `(b₁ − δ, 0)`.
    pub fn origin(&self) -> [f64; 2] {
        self.origin
    }

    /// Particles due by time `t`: `⌊Ṁ t / m⌋`.
    pub(crate) fn due(&self, t: f64) -> u64 {
        births_due(self.mdot, self.particle_mass, t)
    }

    /// Position and canonical momentum `[x, y, p_x, p_y]` of particle `k`.
    pub fn particle(&self, k: u64) -> [f64; 4] {
        let [u1, u2] = r2_point(k);
        let eta =
            self.spread * (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        let (x, y) = (self.origin[0], self.origin[1] + eta);
        let (vx, vy) = (
            self.speed * self.direction[0],
            self.speed * self.direction[1],
        );
        [x, y, vx - y, vy + x]
    }
}

/// Particles due by time `t` at the mass rate `mdot` in particles of mass `m`: `⌊Ṁ t / m⌋`.
pub(crate) fn births_due(mdot: f64, m: f64, t: f64) -> u64 {
    (mdot * t / m).floor() as u64
}

/// Point `k` of the two-dimensional R2 low-discrepancy sequence in `[0, 1)²` (Roberts 2018):
/// `(½ + k/g, ½ + k/g²) mod 1`, `g` the plastic number.
pub(crate) fn r2_point(k: u64) -> [f64; 2] {
    const G: f64 = 1.324_717_957_244_746;
    let kf = k as f64;
    [(0.5 + kf / G).fract(), (0.5 + kf / (G * G)).fract()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn injection_follows_the_mass_rate_and_fills_the_gaussian() {
        // ⌊Ṁ t/m⌋ particles; 4000 heights have mean 0 and rms σ to ~2 % (quasi-random: better
        // than the 1/√N ≈ 1.6 % of random draws); the velocity is u along the stream.
        let b = Binary::new(0.2).unwrap();
        let s = L1Stream::new(&b, 1e-4, 1e-7, 0.05, 0.01, 0.01, 0.005);
        assert_eq!(s.due(0.0), 0);
        assert_eq!(s.due(1.0), 1000);
        let n = 4000;
        let (mut sum, mut sum2) = (0.0, 0.0);
        for k in 0..n {
            let [x, y, px, py] = s.particle(k);
            assert_eq!(x, b.l1() - 0.01);
            sum += y;
            sum2 += y * y;
            let (vx, vy) = (px + y, py - x);
            let [dx, dy] = b.stream_direction();
            assert!((vx - 0.05 * dx).abs() < 1e-15 && (vy - 0.05 * dy).abs() < 1e-15);
        }
        let mean = sum / n as f64;
        let rms = (sum2 / n as f64 - mean * mean).sqrt();
        assert!(
            mean.abs() < 2e-4 && (rms / 0.01 - 1.0).abs() < 0.02,
            "{mean} {rms}"
        );
    }
}
