//! Azimuthal Fourier modes of the surface density, spiral pitch angles, and disc
//! eccentricity.
//!
//! Every input is plain data: a polar-binned field, radii, or particle/cell arrays,
//! so the grid solver (its own cells) and the SPH solver (after binning its particles
//! into annuli and sectors) feed the same functions.
//!
//! # Conventions
//!
//! **Polar fields.** A field on `n_r` radial rows and `n_phi` azimuthal cells is a
//! row-major slice of length `n_r · n_phi`: `sigma[i * n_phi + k]` is the value in row
//! `i` (radii increasing with `i`) and azimuthal cell `k`. The cells are uniform in
//! `φ ∈ [0, 2π)`: cell `k` covers `[k Δφ, (k+1) Δφ)` and is centred at
//!
//! ```text
//! φ_k = (k + ½) Δφ,   Δφ = 2π / n_phi,
//! ```
//!
//! with `φ` measured counter-clockwise from `+x`, the sense in which the disc rotates.
//! Radii are passed as cell centres `r_i` (`n_r` values; the radius at which a row's
//! phase or velocity is evaluated) and, where areas are needed, cell edges
//! (`n_r + 1` values, `r_i` inside `[edges[i], edges[i+1])`): the area of cell
//! `(i, k)` is `ΔA_i = ½ (edges[i+1]² − edges[i]²) Δφ`.
//!
//! **Fourier coefficients.** For every row,
//!
//! ```text
//! c_m = (1/n_phi) Σ_k Σ_k e^{−i m φ_k},   m = 0, 1, …, m_max   (m_max ≤ n_phi/2),
//! ```
//!
//! the discrete form of `(1/2π) ∮ Σ e^{−imφ} dφ`, so `c_0` is the azimuthal mean and,
//! for a band-limited row,
//!
//! ```text
//! Σ(φ) = c_0 + Σ_{m ≥ 1} 2 |c_m| cos(m (φ − φ_m)).
//! ```
//!
//! * The **relative amplitude** is `A_m(r) = |c_m| / c_0` (dimensionless). A row
//!   `Σ = Σ̄ [1 + a cos(m(φ − φ_m))]` has `A_m = a/2`: this is the normalisation of the
//!   global mode strength `A_m = |∫ Σ e^{−imφ} dA| / ∫ Σ dA` of Lubow (1991, ApJ
//!   381, 259) and Murray (1996, MNRAS 279, 402) restricted to one annulus.
//! * The **phase** is the pattern angle `φ_m = −arg(c_m)/m`, wrapped into
//!   `(−π/m, π/m]` (radians): the azimuth of one crest (density maximum) of the
//!   m-armed pattern, the other crests lying at `φ_m + 2πj/m`. Note the sign: with the
//!   `e^{−imφ}` transform `arg(c_m) = −m φ_m`, so a pattern rotating forward
//!   (counter-clockwise) has an increasing phase.
//! * At `m = n_phi/2` (even `n_phi`) the cell-centred samples see only one quadrature
//!   of the mode (`c_m` is purely imaginary), so amplitude and phase there are
//!   aliased; use `m < n_phi/2` for measurements.
//!
//! The half-cell offset of `φ_k` is applied exactly, as the factor `e^{−iπm/n_phi}`
//! on the FFT output `X_m = Σ_k Σ_k e^{−2πimk/n_phi}` ([realfft]).
//!
//! **Spirals.** An m-armed spiral `Σ ∝ 1 + a cos(m(φ − φ_0(r)))` has its crest on the
//! curve `φ = φ_0(r)`; the pitch angle `i` between the arm and the azimuthal
//! direction satisfies (Binney & Tremaine 2008, §6.1)
//!
//! ```text
//! tan i = 1 / (r |dφ_0/dr|) = 1 / |dφ_0/d ln r|.
//! ```
//!
//! For a disc rotating counter-clockwise the arm is **trailing** (its outer parts lag
//! behind its inner parts) when `dφ_0/dr < 0`, and **leading** when `dφ_0/dr > 0`.
//! Tidal spirals and the WKB waves of [`wkb_tan_pitch`] are trailing.
//!
//! **Eccentricity.** Positions relative to the accretor, inertial-frame velocities
//! (add `Ω_orb × r` to corotating-frame velocities), `G M_1` passed explicitly
//! (`1/(1+q)` in binary units).
//!
//! # Parallelism and reproducibility
//!
//! Rows are transformed in parallel (rayon) when a field is large, and particle and
//! cell sums are split into fixed chunks of [`SUM_CHUNK`] whose compensated partial
//! sums are combined in chunk order. Each row's coefficients are computed by the same
//! arithmetic whichever thread runs it, and chunk boundaries do not depend on the
//! thread count, so every result is the same bits on every run and thread count.

use std::f64::consts::PI;
use std::fmt;
use std::ops::Range;
use std::sync::Arc;

use num_complex::Complex64;
use rayon::prelude::*;
use realfft::{RealFftPlanner, RealToComplex};
use roche_potential::eccentricity_vector;

use crate::line_fit::line_fit;
use crate::summation::NeumaierSum;

/// Highest mode of [`AzimuthalFourier::new`] (where `n_phi ≥ 16`): `m = 0…8`.
pub const DEFAULT_M_MAX: usize = 8;

/// Fields with fewer cells than this are transformed on the calling thread; the
/// result is the same either way.
const PARALLEL_MIN_CELLS: usize = 1 << 15;

/// Particles (or cells) per chunk of the parallel compensated sums. Fixed, so the
/// order of additions, and hence the result, does not depend on the thread count.
pub const SUM_CHUNK: usize = 4096;

/// Wraps `angle` into `(−period/2, period/2]`.
fn wrap(angle: f64, period: f64) -> f64 {
    let w = angle.rem_euclid(period);
    if w > 0.5 * period { w - period } else { w }
}

/// The crest longitude `−arg(c)/m` of coefficient `c`, in `(−π/m, π/m]`.
fn crest_phase(c: Complex64, m: usize) -> f64 {
    wrap(-c.im.atan2(c.re), 2.0 * PI) / m as f64
}

/// Checks radial cell edges: `n + 1` finite, non-negative, strictly increasing values.
fn check_edges(edges: &[f64], n_r: usize) {
    assert!(
        edges.len() == n_r + 1,
        "need n_r + 1 = {} radial edges, got {}",
        n_r + 1,
        edges.len()
    );
    assert!(
        edges[0] >= 0.0
            && edges.iter().all(|e| e.is_finite())
            && edges.windows(2).all(|w| w[0] < w[1]),
        "radial edges must be finite, non-negative and strictly increasing"
    );
}

/// Checks radii: finite, positive, strictly increasing.
fn check_radii(radii: &[f64]) {
    assert!(
        radii.iter().all(|r| r.is_finite() && *r > 0.0) && radii.windows(2).all(|w| w[0] < w[1]),
        "radii must be finite, positive and strictly increasing"
    );
}

/// Buffers of one worker: FFT input (destroyed by the transform), output and scratch.
struct Workspace {
    input: Vec<f64>,
    spectrum: Vec<Complex64>,
    scratch: Vec<Complex64>,
}

/// The azimuthal Fourier transform of polar fields with `n_phi` cells per row: owns
/// the real-to-complex FFT plan ([realfft]), the cell-centre phase factors and one set
/// of buffers per rayon worker, so that [`AzimuthalFourier::spectrum_into`] allocates
/// nothing after construction.
///
/// Build one per grid and reuse it for every snapshot.
pub struct AzimuthalFourier {
    n_phi: usize,
    m_max: usize,
    fft: Arc<dyn RealToComplex<f64>>,
    /// `e^{−iπm/n_phi} / n_phi` for `m = 0..=m_max`: the half-cell shift and the
    /// normalisation of `c_m`.
    shift: Vec<Complex64>,
    workspaces: Vec<Workspace>,
}

impl fmt::Debug for AzimuthalFourier {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("AzimuthalFourier")
            .field("n_phi", &self.n_phi)
            .field("m_max", &self.m_max)
            .field("workers", &self.workspaces.len())
            .finish()
    }
}

impl AzimuthalFourier {
    /// A transform for rows of `n_phi` cells, measuring `m = 0…min(8, n_phi/2)`.
    ///
    /// # Panics
    /// If `n_phi == 0`.
    pub fn new(n_phi: usize) -> Self {
        Self::with_m_max(n_phi, DEFAULT_M_MAX.min(n_phi / 2))
    }

    /// A transform for rows of `n_phi` cells, measuring `m = 0…m_max`.
    ///
    /// # Panics
    /// If `n_phi == 0` or `m_max > n_phi/2`.
    pub fn with_m_max(n_phi: usize, m_max: usize) -> Self {
        assert!(
            n_phi > 0,
            "AzimuthalFourier needs at least one azimuthal cell"
        );
        assert!(
            m_max <= n_phi / 2,
            "m_max = {m_max} exceeds n_phi/2 = {} (the highest resolved mode)",
            n_phi / 2
        );
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n_phi);
        let n = n_phi as f64;
        let shift = (0..=m_max)
            .map(|m| {
                let (s, c) = (-PI * m as f64 / n).sin_cos();
                Complex64::new(c / n, s / n)
            })
            .collect();
        let workspaces = (0..rayon::current_num_threads().max(1))
            .map(|_| Workspace {
                input: fft.make_input_vec(),
                spectrum: fft.make_output_vec(),
                scratch: fft.make_scratch_vec(),
            })
            .collect();
        Self {
            n_phi,
            m_max,
            fft,
            shift,
            workspaces,
        }
    }

    /// Azimuthal cells per row.
    pub fn n_phi(&self) -> usize {
        self.n_phi
    }

    /// Highest mode measured.
    pub fn m_max(&self) -> usize {
        self.m_max
    }

    /// The coefficients `c_m`, `m = 0…m_max`, of every row of the row-major field
    /// `sigma` (`[n_r][n_phi]`, see the module documentation; any units, e.g.
    /// mass/length²). Allocates the result; see [`AzimuthalFourier::spectrum_into`].
    ///
    /// # Panics
    /// If `sigma.len()` is not a multiple of `n_phi`.
    pub fn spectrum(&mut self, sigma: &[f64]) -> ModeSpectrum {
        let mut out = ModeSpectrum {
            n_r: 0,
            m_max: self.m_max,
            coefficients: Vec::new(),
        };
        self.spectrum_into(sigma, &mut out);
        out
    }

    /// As [`AzimuthalFourier::spectrum`], writing into `out` (whose storage is reused:
    /// no allocation when it already holds a spectrum of at least this size).
    ///
    /// # Panics
    /// If `sigma.len()` is not a multiple of `n_phi`.
    pub fn spectrum_into(&mut self, sigma: &[f64], out: &mut ModeSpectrum) {
        let n_phi = self.n_phi;
        assert!(
            sigma.len() % n_phi == 0,
            "field length {} is not a multiple of n_phi = {n_phi}",
            sigma.len()
        );
        let n_r = sigma.len() / n_phi;
        let n_m = self.m_max + 1;
        out.n_r = n_r;
        out.m_max = self.m_max;
        out.coefficients.clear();
        out.coefficients.resize(n_r * n_m, Complex64::new(0.0, 0.0));

        let fft = &*self.fft;
        let shift = &self.shift[..];
        let transform_rows = |ws: &mut Workspace, rows: &[f64], coefficients: &mut [Complex64]| {
            for (row, c) in rows
                .chunks_exact(n_phi)
                .zip(coefficients.chunks_exact_mut(n_m))
            {
                ws.input.copy_from_slice(row);
                fft.process_with_scratch(&mut ws.input, &mut ws.spectrum, &mut ws.scratch)
                    .expect("FFT buffers are sized by the plan at construction");
                for ((cm, xm), sm) in c.iter_mut().zip(&ws.spectrum).zip(shift) {
                    *cm = xm * sm;
                }
            }
        };

        let workers = self.workspaces.len();
        if workers == 1 || n_r < 2 || sigma.len() < PARALLEL_MIN_CELLS {
            transform_rows(&mut self.workspaces[0], sigma, &mut out.coefficients);
        } else {
            // At most `workers` chunks of contiguous rows, one workspace each.
            let rows_per_chunk = n_r.div_ceil(workers);
            sigma
                .par_chunks(rows_per_chunk * n_phi)
                .zip(out.coefficients.par_chunks_mut(rows_per_chunk * n_m))
                .zip(self.workspaces.par_iter_mut())
                .for_each(|((rows, coefficients), ws)| transform_rows(ws, rows, coefficients));
        }
    }
}

/// The azimuthal Fourier coefficients `c_m` (units of the field) of each row of a
/// polar field, `m = 0…m_max` (module documentation, "Conventions").
#[derive(Clone, Debug, PartialEq)]
pub struct ModeSpectrum {
    n_r: usize,
    m_max: usize,
    /// Row-major `[n_r][m_max + 1]`.
    coefficients: Vec<Complex64>,
}

impl ModeSpectrum {
    /// Number of radial rows.
    pub fn n_r(&self) -> usize {
        self.n_r
    }

    /// Highest mode stored.
    pub fn m_max(&self) -> usize {
        self.m_max
    }

    fn check_mode(&self, m: usize, allow_zero: bool) {
        assert!(
            m <= self.m_max && (allow_zero || m > 0),
            "mode m = {m} outside {}..={}",
            if allow_zero { 0 } else { 1 },
            self.m_max
        );
    }

    /// `c_m` of row `i` (units of the field).
    ///
    /// # Panics
    /// If `i ≥ n_r` or `m > m_max`.
    pub fn coefficient(&self, i: usize, m: usize) -> Complex64 {
        self.check_mode(m, true);
        self.row(i)[m]
    }

    /// `c_0 … c_{m_max}` of row `i`.
    ///
    /// # Panics
    /// If `i ≥ n_r`.
    pub fn row(&self, i: usize) -> &[Complex64] {
        assert!(i < self.n_r, "row {i} outside 0..{}", self.n_r);
        let n_m = self.m_max + 1;
        &self.coefficients[i * n_m..(i + 1) * n_m]
    }

    /// The azimuthal mean `c_0` of row `i` (units of the field).
    ///
    /// # Panics
    /// If `i ≥ n_r`.
    pub fn mean(&self, i: usize) -> f64 {
        self.row(i)[0].re
    }

    /// The relative amplitude `A_m = |c_m| / c_0` of row `i` (dimensionless; `a/2` for
    /// `Σ = Σ̄[1 + a cos(m(φ − φ_m))]`). Not finite where `c_0 = 0`.
    ///
    /// # Panics
    /// If `i ≥ n_r` or `m > m_max`.
    pub fn amplitude(&self, i: usize, m: usize) -> f64 {
        self.check_mode(m, true);
        let row = self.row(i);
        row[m].norm() / row[0].re
    }

    /// The phase `φ_m = −arg(c_m)/m ∈ (−π/m, π/m]` of row `i` (radians): the azimuth
    /// of a crest of the m-armed pattern. `0` where `c_m = 0`.
    ///
    /// # Panics
    /// If `i ≥ n_r`, `m == 0` or `m > m_max`.
    pub fn phase(&self, i: usize, m: usize) -> f64 {
        self.check_mode(m, false);
        crest_phase(self.row(i)[m], m)
    }

    /// [`ModeSpectrum::amplitude`] of mode `m` at every radius.
    ///
    /// # Panics
    /// If `m > m_max`.
    pub fn amplitudes(&self, m: usize) -> Vec<f64> {
        self.check_mode(m, true);
        (0..self.n_r).map(|i| self.amplitude(i, m)).collect()
    }

    /// [`ModeSpectrum::phase`] of mode `m` at every radius (wrapped; see
    /// [`unwrap_phase`]).
    ///
    /// # Panics
    /// If `m == 0` or `m > m_max`.
    pub fn phases(&self, m: usize) -> Vec<f64> {
        self.check_mode(m, false);
        (0..self.n_r).map(|i| self.phase(i, m)).collect()
    }

    /// The global strength and phase of mode `m ≥ 1` over the rows `rows` (an annulus
    /// range), with cell areas from the radial `edges` (`n_r + 1` values):
    ///
    /// ```text
    /// A_m = |∫ Σ e^{−imφ} dA| / ∫ Σ dA
    ///     = |Σ_i a_i c_m(r_i)| / Σ_i a_i c_0(r_i),   a_i = π (edges[i+1]² − edges[i]²),
    /// ```
    ///
    /// exactly the cell sum `Σ_{i,k} Σ_ik e^{−imφ_k} ΔA_i` (Lubow 1991; Murray 1996).
    /// `m = 1` measures eccentricity (`A_1` is proportional to `e`, not equal to it,
    /// and its crest lies towards apastron, where the gas lingers: quote it with
    /// [`disc_eccentricity`]), `m = 2` the tidal response. Sums are compensated, in
    /// row order.
    ///
    /// # Panics
    /// If `edges` is not `n_r + 1` finite, non-negative increasing values, `rows` is
    /// empty or beyond `n_r`, or `m` is outside `1..=m_max`.
    pub fn global_mode(&self, edges: &[f64], rows: Range<usize>, m: usize) -> GlobalMode {
        self.check_mode(m, false);
        check_edges(edges, self.n_r);
        self.check_rows(&rows);
        let (mut re, mut im, mut total) =
            (NeumaierSum::new(), NeumaierSum::new(), NeumaierSum::new());
        for i in rows {
            let (r0, r1) = (edges[i], edges[i + 1]);
            let area = PI * (r1 - r0) * (r1 + r0);
            let row = self.row(i);
            re.add(area * row[m].re);
            im.add(area * row[m].im);
            total.add(area * row[0].re);
        }
        GlobalMode::from_sums(re.total(), im.total(), total.total(), m)
    }

    /// The mean over the rows `rows` of each ring's relative amplitude `A_m = |c_m|/c_0`:
    /// the strength of an m-armed pattern whatever its winding. (The global
    /// [`ModeSpectrum::global_mode`] sums `c_m` across radii first, so along a wound spiral
    /// its terms cancel: an m = 2 spiral whose crest turns by ~π over the annulus leaves a
    /// global strength an order of magnitude below the rings' own, and that residual
    /// depends on how the arm's amplitude varies along it, not on the arm's strength.)
    ///
    /// # Panics
    /// If `rows` is empty or beyond `n_r`, or `m > m_max`.
    pub fn ring_mean_amplitude(&self, rows: Range<usize>, m: usize) -> f64 {
        self.check_mode(m, true);
        self.check_rows(&rows);
        let n = rows.len() as f64;
        rows.map(|i| self.amplitude(i, m)).sum::<f64>() / n
    }

    /// The angle (radians, counter-clockwise, in `(−π/m, π/m]`) by which this spectrum's
    /// m-armed pattern over the rows `rows` is turned from a `reference` pattern, given as
    /// the relative coefficients `c_m/c_0` of the same rows (`reference[k]` for row
    /// `rows.start + k`):
    ///
    /// ```text
    /// δ = −arg( Σ_i (c_m(r_i)/c_0(r_i)) · conj(ref_i) ) / m,
    /// ```
    ///
    /// the rotation of this pattern that best matches the reference in least squares
    /// (`Σ_i |x_i e^{imδ} − ref_i|²` is least). A pattern turned rigidly by δ gives δ
    /// exactly, however wound it is; each ring counts by its relative amplitude.
    ///
    /// # Panics
    /// If `rows` is empty or beyond `n_r`, `reference` does not have one value per row,
    /// `m == 0` or `m > m_max`.
    pub fn pattern_rotation(&self, reference: &[Complex64], rows: Range<usize>, m: usize) -> f64 {
        self.check_mode(m, false);
        self.check_rows(&rows);
        assert_eq!(
            reference.len(),
            rows.len(),
            "one reference coefficient per row"
        );
        let overlap: Complex64 = rows
            .zip(reference)
            .map(|(i, r)| {
                let row = self.row(i);
                row[m] / row[0].re * r.conj()
            })
            .sum();
        -overlap.arg() / m as f64
    }

    fn check_rows(&self, rows: &Range<usize>) {
        assert!(
            rows.start < rows.end && rows.end <= self.n_r,
            "row range {rows:?} must be non-empty and inside 0..{}",
            self.n_r
        );
    }
}

/// A global azimuthal mode: `A_m = |∫ Σ e^{−imφ} dA| / ∫ Σ dA` and its phase.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlobalMode {
    /// Mode number `m ≥ 1`.
    pub m: usize,
    /// Strength `A_m` (dimensionless; `a/2` for `Σ ∝ 1 + a cos(m(φ − φ_m))`).
    pub strength: f64,
    /// Crest longitude `φ_m = −arg(∫ Σ e^{−imφ} dA)/m ∈ (−π/m, π/m]` (radians).
    pub phase: f64,
    /// `∫ Σ dA` over the region (the mass, when Σ is a surface density).
    pub mass: f64,
}

impl GlobalMode {
    fn from_sums(re: f64, im: f64, mass: f64, m: usize) -> Self {
        let c = Complex64::new(re, im);
        Self {
            m,
            strength: c.norm() / mass,
            phase: crest_phase(c, m),
            mass,
        }
    }
}

/// Compensated sums of `K` quantities over `n` items, `add(p, sums)` adding item `p`'s
/// terms: items are split into fixed chunks of [`SUM_CHUNK`] summed in parallel, whose
/// totals are then added in chunk order, so the result does not depend on the thread
/// count.
fn chunked_sums<const K: usize>(
    n: usize,
    add: impl Fn(usize, &mut [NeumaierSum; K]) + Sync,
) -> [f64; K] {
    let partial: Vec<[f64; K]> = (0..n.div_ceil(SUM_CHUNK))
        .into_par_iter()
        .map(|chunk| {
            let mut sums = [NeumaierSum::new(); K];
            for p in chunk * SUM_CHUNK..((chunk + 1) * SUM_CHUNK).min(n) {
                add(p, &mut sums);
            }
            sums.map(|s| s.total())
        })
        .collect();
    let mut total = [NeumaierSum::new(); K];
    for part in &partial {
        for (t, &v) in total.iter_mut().zip(part) {
            t.add(v);
        }
    }
    total.map(|s| s.total())
}

fn check_lengths(lengths: &[usize]) {
    assert!(
        lengths.windows(2).all(|w| w[0] == w[1]),
        "particle arrays must have equal lengths, got {lengths:?}"
    );
}

/// The global mode `m ≥ 1` of particles (or cells) at (`x`, `y`) with masses `mass`,
/// counting those with `radii.start ≤ r < radii.end`:
///
/// ```text
/// A_m = |Σ_p m_p e^{−imφ_p}| / Σ_p m_p,   φ_p = atan2(y_p, x_p),
/// ```
///
/// the particle form of [`ModeSpectrum::global_mode`], needing no binning. For
/// particles of one Keplerian orbit spread uniformly in mean anomaly (time),
/// `A_1 = e` exactly (the time average of `cos ν` is `−e`) with the crest at apastron,
/// `ϖ + π`.
///
/// # Panics
/// If the slices differ in length or `m == 0`.
pub fn particle_mode(
    x: &[f64],
    y: &[f64],
    mass: &[f64],
    m: usize,
    radii: Range<f64>,
) -> GlobalMode {
    check_lengths(&[x.len(), y.len(), mass.len()]);
    assert!(m > 0, "particle_mode needs m >= 1");
    let mf = m as f64;
    let [re, im, total] = chunked_sums(x.len(), |p, s: &mut [NeumaierSum; 3]| {
        let r = x[p].hypot(y[p]);
        if radii.contains(&r) {
            let (sin, cos) = (mf * y[p].atan2(x[p])).sin_cos();
            s[0].add(mass[p] * cos);
            s[1].add(-(mass[p] * sin));
            s[2].add(mass[p]);
        }
    });
    GlobalMode::from_sums(re, im, total, m)
}

/// Unwraps the phases `phase` of an m-armed pattern (period `2π/m`) along radius:
/// each step between neighbours is taken as its representative in `(−π/m, π/m]`, and
/// the first value is kept. Requires the spiral to be resolved, `|Δφ_m| < π/m` per
/// radial step (`Δ ln r < π tan i / m`).
///
/// # Panics
/// If `m == 0`.
pub fn unwrap_phase(phase: &[f64], m: usize) -> Vec<f64> {
    assert!(m > 0, "unwrap_phase needs m >= 1");
    let period = 2.0 * PI / m as f64;
    let mut out = Vec::with_capacity(phase.len());
    let mut previous: Option<(f64, f64)> = None;
    for &p in phase {
        let value = match previous {
            None => p,
            Some((raw, unwrapped)) => unwrapped + wrap(p - raw, period),
        };
        out.push(value);
        previous = Some((p, value));
    }
    out
}

/// Sense of winding of a spiral in a disc rotating counter-clockwise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Winding {
    /// `dφ_0/dr < 0`: the outer arm lags the rotation (tidal and WKB density waves).
    Trailing,
    /// `dφ_0/dr > 0`: the outer arm leads the rotation.
    Leading,
    /// `dφ_0/dr = 0`: a straight radial feature (bar, `i = 90°`).
    Radial,
}

/// The pitch angle of a spiral arm `φ = φ_0(r)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PitchAngle {
    /// `dφ_0/d ln r = r dφ_0/dr` (radians).
    pub dphase_dlnr: f64,
    /// `tan i = 1/|dφ_0/d ln r|` (`∞` for a radial feature).
    pub tan_pitch: f64,
    /// `i = atan(tan i) ∈ (0, π/2]` (radians), the angle between the arm and the
    /// azimuthal direction.
    pub pitch: f64,
    /// Trailing or leading, from the sign of `dφ_0/d ln r`.
    pub winding: Winding,
}

impl PitchAngle {
    /// The pitch angle of an arm whose crest longitude changes by `dphase_dlnr`
    /// radians per unit `ln r`.
    pub fn from_slope(dphase_dlnr: f64) -> Self {
        let s = dphase_dlnr.abs();
        let winding = if dphase_dlnr < 0.0 {
            Winding::Trailing
        } else if dphase_dlnr > 0.0 {
            Winding::Leading
        } else {
            Winding::Radial
        };
        Self {
            dphase_dlnr,
            tan_pitch: s.recip(),
            pitch: 1.0_f64.atan2(s),
            winding,
        }
    }

    /// `dφ_0/dr` at radius `r` (radians/length).
    pub fn dphase_dr(&self, r: f64) -> f64 {
        self.dphase_dlnr / r
    }
}

/// Derivative `df/ds` at every node of the increasing nodes `s` by three-point
/// Lagrange differences: centred (`s_{j−1}, s_j, s_{j+1}`) inside, one-sided
/// (`s_0, s_1, s_2` and the last three) at the ends, a two-point difference when there
/// are only two nodes. Exact for quadratics in `s` on any spacing.
fn derivative(s: &[f64], f: &[f64]) -> Vec<f64> {
    let n = s.len();
    assert!(n >= 2, "a derivative needs at least two radii");
    if n == 2 {
        let d = (f[1] - f[0]) / (s[1] - s[0]);
        return vec![d, d];
    }
    let mut out = Vec::with_capacity(n);
    // First node: h1 = s1 − s0, h2 = s2 − s1.
    let (h1, h2) = (s[1] - s[0], s[2] - s[1]);
    out.push(
        -(2.0 * h1 + h2) / (h1 * (h1 + h2)) * f[0] + (h1 + h2) / (h1 * h2) * f[1]
            - h1 / (h2 * (h1 + h2)) * f[2],
    );
    for j in 1..n - 1 {
        let (hm, hp) = (s[j] - s[j - 1], s[j + 1] - s[j]);
        out.push(
            -hp / (hm * (hm + hp)) * f[j - 1]
                + (hp - hm) / (hm * hp) * f[j]
                + hm / (hp * (hm + hp)) * f[j + 1],
        );
    }
    // Last node: h1 = s_{n−2} − s_{n−3}, h2 = s_{n−1} − s_{n−2}.
    let (h1, h2) = (s[n - 2] - s[n - 3], s[n - 1] - s[n - 2]);
    out.push(
        h2 / (h1 * (h1 + h2)) * f[n - 3] - (h1 + h2) / (h1 * h2) * f[n - 2]
            + (2.0 * h2 + h1) / (h2 * (h1 + h2)) * f[n - 1],
    );
    out
}

/// The local pitch angle of an m-armed spiral at each of the radii `radii` (cell
/// centres, increasing, any spacing) from its crest longitudes `phase` (e.g.
/// [`ModeSpectrum::phases`]`(m)`): the phase is unwrapped ([`unwrap_phase`]) and
/// differentiated in `ln r` by three-point differences on the given radii (centred
/// inside, one-sided second order at the two ends), then
/// `tan i = 1/|dφ_0/d ln r| = 1/(r |dφ_0/dr|)`.
///
/// Differencing in `ln r` rather than `r` makes the stencil uniform on a logarithmic
/// grid and exact, on any grid, for a logarithmic spiral (`φ_0` linear in `ln r`) and
/// anything quadratic in `ln r`; in `r` it would err by `(Δr/r)²/3` relative for a
/// logarithmic spiral. Pass sub-slices for a radial range, and avoid radii where the
/// mode amplitude is at the noise level (its phase is then noise).
///
/// # Panics
/// If the slices differ in length, hold fewer than two radii, the radii are not
/// positive and increasing, or `m == 0`.
pub fn pitch_angle_profile(radii: &[f64], phase: &[f64], m: usize) -> Vec<PitchAngle> {
    check_lengths(&[radii.len(), phase.len()]);
    check_radii(radii);
    let unwrapped = unwrap_phase(phase, m);
    let ln_r: Vec<f64> = radii.iter().map(|r| r.ln()).collect();
    derivative(&ln_r, &unwrapped)
        .into_iter()
        .map(PitchAngle::from_slope)
        .collect()
}

/// A logarithmic spiral `φ_0(r) = φ_1 + (dφ_0/d ln r) ln r` fitted to measured crest
/// longitudes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LogSpiralFit {
    /// Pitch angle from the fitted slope `dφ_0/d ln r`.
    pub pitch: PitchAngle,
    /// `φ_1 = φ_0(r = 1)`, wrapped into `(−π/m, π/m]` (radians).
    pub phase_at_unit_radius: f64,
    /// Root-mean-square residual of the unwrapped phases about the fit (radians): a
    /// measure of how far the arm is from a logarithmic spiral.
    pub rms_residual: f64,
}

/// Least-squares logarithmic-spiral fit over the given radii: the crest longitudes
/// `phase` of an m-armed pattern are unwrapped ([`unwrap_phase`]) and fitted by
/// `φ_0 = φ_1 + b ln r` (unweighted ordinary least squares, [`line_fit`]), and the
/// pitch angle is `tan i = 1/|b|`, trailing for `b < 0`. Pass sub-slices for a radial
/// range.
///
/// # Panics
/// If the slices differ in length, hold fewer than two radii, the radii are not
/// positive and increasing, or `m == 0`.
pub fn fit_log_spiral(radii: &[f64], phase: &[f64], m: usize) -> LogSpiralFit {
    check_lengths(&[radii.len(), phase.len()]);
    assert!(radii.len() >= 2, "a spiral fit needs at least two radii");
    check_radii(radii);
    let unwrapped = unwrap_phase(phase, m);
    let ln_r: Vec<f64> = radii.iter().map(|r| r.ln()).collect();
    let fit = line_fit(&ln_r, &unwrapped);
    LogSpiralFit {
        pitch: PitchAngle::from_slope(fit.slope),
        phase_at_unit_radius: wrap(fit.intercept, 2.0 * PI / m as f64),
        rms_residual: fit.rms,
    }
}

/// The mass-weighted eccentricity of a disc of particles or cells (from the two-body
/// eccentricity vector of each).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscEccentricity {
    /// The mass-weighted mean eccentricity vector `Σ m_i e_i / Σ m_i` (dimensionless).
    pub vector: [f64; 2],
    /// `e_disc = |Σ m_i e_i| / Σ m_i`: keeps the phase, so incoherent (noise)
    /// eccentricities cancel.
    pub eccentricity: f64,
    /// The scalar mean `Σ m_i |e_i| / Σ m_i`, which has a noise floor (e.g. SPH
    /// velocity noise); `≥ eccentricity`.
    pub scalar_mean: f64,
    /// Longitude of periastron `ϖ = atan2(e_y, e_x) ∈ (−π, π]` (radians); its rate is
    /// the apsidal precession rate. Meaningless where `eccentricity` is at round-off.
    pub longitude_of_periastron: f64,
    /// `Σ m_i` (mass).
    pub mass: f64,
}

impl DiscEccentricity {
    fn from_sums([ex, ey, abs, mass]: [f64; 4]) -> Self {
        let vector = [ex / mass, ey / mass];
        Self {
            vector,
            eccentricity: vector[0].hypot(vector[1]),
            scalar_mean: abs / mass,
            longitude_of_periastron: ey.atan2(ex),
            mass,
        }
    }
}

/// Adds one particle's mass-weighted eccentricity terms.
fn add_eccentricity(
    sums: &mut [NeumaierSum; 4],
    gm: f64,
    position: [f64; 2],
    velocity: [f64; 2],
    mass: f64,
) {
    let e = eccentricity_vector(gm, position, velocity);
    sums[0].add(mass * e[0]);
    sums[1].add(mass * e[1]);
    sums[2].add(mass * e[0].hypot(e[1]));
    sums[3].add(mass);
}

/// The mass-weighted eccentricity of particles (or cells) with positions (`x`, `y`)
/// relative to the accretor (length), inertial-frame velocities (`vx`, `vy`)
/// (length/time) and masses `mass`, about a point mass `gm = G M_1` (length³/time²):
/// per particle ([`roche_potential::eccentricity_vector`])
///
/// ```text
/// e_i = [(|v|² − G M_1/r) r − (r·v) v] / G M_1,
/// ```
///
/// then `e_disc = |Σ m_i e_i| / Σ m_i`, the scalar mean `Σ m_i |e_i| / Σ m_i` and
/// `ϖ = atan2(e_y, e_x)`. Compensated sums in fixed chunks ([`SUM_CHUNK`]).
/// A particle at the origin makes the result NaN.
///
/// # Panics
/// If the slices differ in length.
pub fn disc_eccentricity(
    gm: f64,
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
) -> DiscEccentricity {
    disc_eccentricity_within(gm, x, y, vx, vy, mass, f64::INFINITY)
}

/// [`disc_eccentricity`] of the particles with `x² + y² < radius²`.
///
/// # Panics
/// If the slices differ in length.
pub fn disc_eccentricity_within(
    gm: f64,
    x: &[f64],
    y: &[f64],
    vx: &[f64],
    vy: &[f64],
    mass: &[f64],
    radius: f64,
) -> DiscEccentricity {
    check_lengths(&[x.len(), y.len(), vx.len(), vy.len(), mass.len()]);
    let r2 = radius * radius;
    DiscEccentricity::from_sums(chunked_sums(x.len(), |p, sums| {
        if x[p] * x[p] + y[p] * y[p] < r2 {
            add_eccentricity(sums, gm, [x[p], y[p]], [vx[p], vy[p]], mass[p]);
        }
    }))
}

/// [`disc_eccentricity`] of a polar-binned disc: cell `(i, k)` (module documentation,
/// "Conventions") sits at radius `centres[i]` and azimuth `φ_k = (k + ½) Δφ`, moves
/// with the inertial-frame velocity `v_r r̂ + v_φ φ̂` (length/time) and has mass
/// `Σ_ik ΔA_i`, `ΔA_i = ½ (edges[i+1]² − edges[i]²) Δφ`; `sigma`, `v_r` and `v_phi` are
/// row-major `[n_r][n_phi]` with `n_r = centres.len()` (the cell eccentricity of grid
/// studies such as Kley, Papaloizou & Ogilvie 2008, A&A 487, 671).
///
/// # Panics
/// If `edges.len() != centres.len() + 1`, the edges are invalid, the three fields
/// differ in length, or their length is not a positive multiple of `centres.len()`.
pub fn polar_disc_eccentricity(
    gm: f64,
    centres: &[f64],
    edges: &[f64],
    sigma: &[f64],
    v_r: &[f64],
    v_phi: &[f64],
) -> DiscEccentricity {
    let n_r = centres.len();
    check_edges(edges, n_r);
    check_lengths(&[sigma.len(), v_r.len(), v_phi.len()]);
    assert!(
        n_r > 0 && !sigma.is_empty() && sigma.len() % n_r == 0,
        "field length {} is not a positive multiple of n_r = {n_r}",
        sigma.len()
    );
    let n_phi = sigma.len() / n_r;
    let dphi = 2.0 * PI / n_phi as f64;
    let directions: Vec<(f64, f64)> = (0..n_phi)
        .map(|k| ((k as f64 + 0.5) * dphi).sin_cos())
        .collect();
    DiscEccentricity::from_sums(chunked_sums(sigma.len(), |p, sums| {
        let (i, k) = (p / n_phi, p % n_phi);
        let (sin, cos) = directions[k];
        let r = centres[i];
        let area = 0.5 * (edges[i + 1] - edges[i]) * (edges[i + 1] + edges[i]) * dphi;
        let velocity = [v_r[p] * cos - v_phi[p] * sin, v_r[p] * sin + v_phi[p] * cos];
        add_eccentricity(sums, gm, [r * cos, r * sin], velocity, sigma[p] * area);
    }))
}

/// The WKB pitch angle of an m-armed, non-self-gravitating density wave
/// (Lin & Shu 1964, ApJ 140, 646; Binney & Tremaine 2008, §6.2): from the
/// dispersion relation `m²(Ω − Ω_p)² = κ² + k² c²` and `tan i = m/(k r)`,
///
/// ```text
/// tan i = m c / (r √(m²(Ω − Ω_p)² − κ²)),
/// ```
///
/// with `r` (length), sound speed `c` (length/time), angular velocity `Ω`, epicyclic
/// frequency `κ` and pattern speed `Ω_p` (1/time). Returns `tan i` (dimensionless),
/// or `None` where the wave is evanescent, `m²(Ω − Ω_p)² ≤ κ²` (between the Lindblad
/// resonances, including corotation, and for `m = 0`).
pub fn wkb_tan_pitch(
    m: usize,
    r: f64,
    sound_speed: f64,
    omega: f64,
    kappa: f64,
    pattern_speed: f64,
) -> Option<f64> {
    let mf = m as f64;
    let d = mf * mf * (omega - pattern_speed).powi(2) - kappa * kappa;
    (d > 0.0).then(|| mf * sound_speed / (r * d.sqrt()))
}

/// [`wkb_tan_pitch`] in a Keplerian disc about `gm = G M_1` (length³/time²),
/// `Ω = κ = √(G M_1/r³)`. For `m = 2` and `Ω ≫ Ω_p` it tends to
/// `2/(√3 M) ≈ 1.155/M`, `M = rΩ/c` (since `4Ω² − κ² = 3Ω²`); tidal waves have
/// `Ω_p = Ω_orb`.
pub fn wkb_tan_pitch_keplerian(
    m: usize,
    gm: f64,
    r: f64,
    sound_speed: f64,
    pattern_speed: f64,
) -> Option<f64> {
    let omega = (gm / (r * r * r)).sqrt();
    wkb_tan_pitch(m, r, sound_speed, omega, omega, pattern_speed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_maps_into_half_open_interval() {
        assert_eq!(wrap(PI, 2.0 * PI), PI);
        assert_eq!(wrap(-PI, 2.0 * PI), PI);
        assert!((wrap(3.0 * PI + 0.25, 2.0 * PI) - (0.25 - PI)).abs() < 1e-15);
        // Crest phase of a negative real coefficient (either sign of zero): π/m.
        assert_eq!(crest_phase(Complex64::new(-1.0, 0.0), 2), PI / 2.0);
        assert_eq!(crest_phase(Complex64::new(-1.0, -0.0), 2), PI / 2.0);
    }

    /// The three-point stencils are exact for quadratics on a non-uniform grid
    /// (to round-off, 1e-12 absolute for O(1) values).
    #[test]
    fn derivative_exact_for_quadratics() {
        let s: Vec<f64> = (0..9).map(|j| (j as f64).powf(1.3) * 0.1 - 0.4).collect();
        let f: Vec<f64> = s.iter().map(|&v| 0.7 - 1.9 * v + 2.3 * v * v).collect();
        for (d, &v) in derivative(&s, &f).iter().zip(&s) {
            assert!(
                (d - (-1.9 + 4.6 * v)).abs() < 1e-12,
                "{d} vs {}",
                -1.9 + 4.6 * v
            );
        }
        // Two nodes: a straight line.
        let d = derivative(&[1.0, 3.0], &[2.0, 6.0]);
        assert_eq!(d, vec![2.0, 2.0]);
    }

    #[test]
    fn unwrap_removes_period_jumps() {
        let m = 3;
        let period = 2.0 * PI / m as f64;
        let truth: Vec<f64> = (0..50).map(|j| -0.3 * j as f64).collect();
        let wrapped: Vec<f64> = truth.iter().map(|&p| wrap(p, period)).collect();
        for (u, t) in unwrap_phase(&wrapped, m).iter().zip(&truth) {
            assert!((u - t).abs() < 1e-12);
        }
    }
}
