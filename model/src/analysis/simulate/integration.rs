//! The integration: the state `(q, q')` with the accelerations of [`Model::accelerations`]
//! (or [`DynModel::accelerations`]), Dopri5 with dense output, and the trajectory sampled from
//! it on the output grid. One driver serves both: a [`Plant`] is what it integrates, the
//! fixed-size model (its state on the stack) or a model whose size is known at run time.

use std::cell::Cell;

use nalgebra::allocator::Allocator;
use nalgebra::{Const, DVector, DefaultAllocator, Dim, Dyn, OVector, SVector, U1};
use ode_solvers::continuous_output_model::ContinuousOutputModel;
use ode_solvers::dop_shared::{IntegrationError, Stats};
use ode_solvers::{Dopri5, OutputType, System};

use super::{BaseMotion, DynBaseMotion, SimulationError, SimulationOptions};
use crate::dynamic::{DynModel, DynOutputs};
use crate::{Energy, Model, ModelError, Outputs, ParameterSet};

/// Work done by the integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SolverStats {
    /// Accepted steps.
    pub accepted_steps: u32,
    /// Rejected steps (after the first accepted one, as Dopri5 counts them).
    pub rejected_steps: u32,
    /// Right-hand-side (acceleration) evaluations by the integrator, including the two of
    /// its initial step-size guess; the evaluations at the output samples are not counted.
    pub rhs_evaluations: u64,
}

/// A simulated trajectory sampled at the output times (from the integrator's dense output).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<const N: usize, const K: usize> {
    /// Output times `i * output_step` (s).
    pub time: Vec<f64>,
    /// Coordinates.
    pub q: Vec<SVector<f64, N>>,
    /// Coordinate rates.
    pub qd: Vec<SVector<f64, N>>,
    /// Coordinate accelerations, from the equations of motion at the sampled state.
    pub qdd: Vec<SVector<f64, N>>,
    /// Energies as the model defines them (for the thesis's models `T` is the absolute
    /// kinetic energy, so it includes the base motion).
    pub energy: Vec<Energy>,
    /// The model's named outputs with their first two time derivatives.
    pub outputs: Vec<Outputs<K>>,
    /// Integrator statistics.
    pub stats: SolverStats,
}

/// [`Trajectory`] of a model whose sizes are known at run time.
#[derive(Debug, Clone, PartialEq)]
pub struct DynTrajectory {
    /// Output times `i * output_step` (s).
    pub time: Vec<f64>,
    /// Coordinates.
    pub q: Vec<DVector<f64>>,
    /// Coordinate rates.
    pub qd: Vec<DVector<f64>>,
    /// Coordinate accelerations.
    pub qdd: Vec<DVector<f64>>,
    /// Energies.
    pub energy: Vec<Energy>,
    /// The named outputs with their first two time derivatives.
    pub outputs: Vec<DynOutputs>,
    /// Integrator statistics.
    pub stats: SolverStats,
}

/// One output sample of a plant: `q`, `q'`, `q''`, the energies and the outputs.
type Sample<V, O> = (V, V, V, Energy, O);

macro_rules! trajectory_methods {
    () => {
        /// Number of samples.
        pub fn len(&self) -> usize {
            self.time.len()
        }

        /// Whether there are no samples.
        pub fn is_empty(&self) -> bool {
            self.time.is_empty()
        }

        /// Total mechanical energy `T + V` at each sample.
        pub fn total_energy(&self) -> Vec<f64> {
            self.energy
                .iter()
                .map(|e| e.kinetic + e.potential)
                .collect()
        }

        fn from_samples<S>(samples: S, capacity: usize, stats: SolverStats) -> Self
        where
            S: IntoIterator<
                Item = (
                    f64,
                    Sample<<Self as TrajectoryTypes>::Vector, <Self as TrajectoryTypes>::Outputs>,
                ),
            >,
        {
            let mut t = Self {
                time: Vec::with_capacity(capacity),
                q: Vec::with_capacity(capacity),
                qd: Vec::with_capacity(capacity),
                qdd: Vec::with_capacity(capacity),
                energy: Vec::with_capacity(capacity),
                outputs: Vec::with_capacity(capacity),
                stats,
            };
            for (time, (q, qd, qdd, energy, outputs)) in samples {
                t.time.push(time);
                t.q.push(q);
                t.qd.push(qd);
                t.qdd.push(qdd);
                t.energy.push(energy);
                t.outputs.push(outputs);
            }
            t
        }
    };
}

/// The element types of a trajectory (for the one sample-collecting constructor).
trait TrajectoryTypes {
    type Vector;
    type Outputs;
}

impl<const N: usize, const K: usize> TrajectoryTypes for Trajectory<N, K> {
    type Vector = SVector<f64, N>;
    type Outputs = Outputs<K>;
}

impl TrajectoryTypes for DynTrajectory {
    type Vector = DVector<f64>;
    type Outputs = DynOutputs;
}

impl<const N: usize, const K: usize> Trajectory<N, K> {
    trajectory_methods!();
}

impl DynTrajectory {
    trajectory_methods!();
}

/// What the integrator drives: the right-hand side `(q, q')' = (q', q'')` and what is kept at
/// each output time.
trait Plant {
    /// What one output sample holds.
    type Sample;
    /// Number of coordinates `n` (the state has `2 n`).
    fn dof(&self) -> usize;
    /// The largest step the base motion allows ([`BaseMotion::step_limit`]).
    fn step_limit(&self) -> f64;
    /// `dy = (q', q'')` at time `t` and state `y = (q, q')`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), ModelError>;
    /// The sample at time `t` and state `y`.
    fn sample(&self, t: f64, y: &[f64]) -> Result<Self::Sample, ModelError>;
}

/// A generated model with its parameters and base motion: the state on the stack.
struct FixedPlant<'a, M: Model<N, C, K>, const N: usize, const C: usize, const K: usize> {
    p: &'a M::Parameters,
    base: &'a BaseMotion<C>,
}

impl<M, const N: usize, const C: usize, const K: usize> Plant for FixedPlant<'_, M, N, C, K>
where
    M: Model<N, C, K>,
{
    type Sample = Sample<SVector<f64, N>, Outputs<K>>;

    fn dof(&self) -> usize {
        N
    }

    fn step_limit(&self) -> f64 {
        self.base.step_limit()
    }

    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), ModelError> {
        let q = SVector::<f64, N>::from(std::array::from_fn(|i| y[i]));
        let qd = SVector::<f64, N>::from(std::array::from_fn(|i| y[N + i]));
        let a = M::accelerations(self.p, &q, &qd, &self.base.at(t))?;
        for i in 0..N {
            dy[i] = qd[i];
            dy[N + i] = a[i];
        }
        Ok(())
    }

    fn sample(&self, t: f64, y: &[f64]) -> Result<Self::Sample, ModelError> {
        let q = SVector::<f64, N>::from(std::array::from_fn(|j| y[j]));
        let qd = SVector::<f64, N>::from(std::array::from_fn(|j| y[N + j]));
        let b = self.base.at(t);
        let qdd = M::accelerations(self.p, &q, &qd, &b)?;
        let energy = M::energy(self.p, &q, &qd, &b);
        let outputs = M::outputs(self.p, &q, &qd, &qdd, &b);
        Ok((q, qd, qdd, energy, outputs))
    }
}

/// A model of run-time size with its parameters and base motion.
struct DynPlant<'a> {
    model: &'a dyn DynModel,
    p: &'a [f64],
    base: &'a DynBaseMotion,
}

impl Plant for DynPlant<'_> {
    type Sample = Sample<DVector<f64>, DynOutputs>;

    fn dof(&self) -> usize {
        self.model.dof()
    }

    fn step_limit(&self) -> f64 {
        self.base.step_limit()
    }

    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) -> Result<(), ModelError> {
        let n = self.dof();
        let (q, qd) = y.split_at(n);
        let a = self.model.accelerations(self.p, q, qd, &self.base.at(t))?;
        dy[..n].copy_from_slice(qd);
        dy[n..].copy_from_slice(a.as_slice());
        Ok(())
    }

    fn sample(&self, t: f64, y: &[f64]) -> Result<Self::Sample, ModelError> {
        let n = self.dof();
        let (q, qd) = y.split_at(n);
        let b = self.base.at(t);
        let qdd = self.model.accelerations(self.p, q, qd, &b)?;
        let energy = self.model.energy(self.p, q, qd, &b)?;
        let outputs = self.model.outputs(self.p, q, qd, qdd.as_slice(), &b)?;
        Ok((
            DVector::from_column_slice(q),
            DVector::from_column_slice(qd),
            qdd,
            energy,
            outputs,
        ))
    }
}

/// The right-hand side of a plant for Dopri5. `System::system` cannot fail, so the first
/// model error is kept here, later evaluations return zero derivatives without calling the
/// model, and `solout` stops the integration after the current step.
struct Rhs<'a, S: Plant> {
    plant: &'a S,
    failed: Cell<bool>,
    error: Cell<Option<(f64, ModelError)>>,
    evaluations: Cell<u64>,
}

/// `ode_solvers` owns its system; a reference lets us read the error and counters back.
struct RhsRef<'r, 'a, S: Plant>(&'r Rhs<'a, S>);

impl<S, D> System<f64, OVector<f64, D>> for RhsRef<'_, '_, S>
where
    S: Plant,
    D: Dim,
    DefaultAllocator: Allocator<D>,
{
    fn system(&self, t: f64, y: &OVector<f64, D>, dy: &mut OVector<f64, D>) {
        let rhs = self.0;
        rhs.evaluations.set(rhs.evaluations.get() + 1);
        if rhs.failed.get() {
            dy.fill(0.0);
            return;
        }
        if let Err(e) = rhs.plant.rhs(t, y.as_slice(), dy.as_mut_slice()) {
            rhs.failed.set(true);
            rhs.error.set(Some((t, e)));
            dy.fill(0.0);
        }
    }

    fn solout(&mut self, _t: f64, _y: &OVector<f64, D>, _dy: &OVector<f64, D>) -> bool {
        self.0.failed.get()
    }
}

/// The checks of every simulation before it starts: the options, the base motion's
/// validation and the initial state.
fn check_start(
    opts: &SimulationOptions,
    base_ok: Result<(), SimulationError>,
    q0: &[f64],
    qd0: &[f64],
) -> Result<(), SimulationError> {
    opts.validate()?;
    base_ok?;
    for (what, v) in [("q0", q0), ("qd0", qd0)] {
        if let Some(index) = v.iter().position(|x| !x.is_finite()) {
            return Err(SimulationError::NonFiniteInitialState { what, index });
        }
    }
    Ok(())
}

/// Simulates the nonlinear equations of motion of `M` from `(q0, qd0)` at `t = 0` under the
/// base motion `base`, sampled every `opts.output_step` up to `opts.t_end`.
///
/// Checks the parameters ([`ParameterSet::validate`]), the options, the base motion and the
/// initial state first. A model error in the right-hand side (a singular mass matrix, a
/// non-finite state) stops the integration and is returned as [`SimulationError::Model`]:
/// a trajectory never contains NaN.
pub fn simulate<M, const N: usize, const C: usize, const K: usize>(
    p: &M::Parameters,
    q0: SVector<f64, N>,
    qd0: SVector<f64, N>,
    base: &BaseMotion<C>,
    opts: &SimulationOptions,
) -> Result<Trajectory<N, K>, SimulationError>
where
    M: Model<N, C, K>,
{
    p.validate().map_err(SimulationError::InvalidParameters)?;
    check_start(opts, base.validate(), q0.as_slice(), qd0.as_slice())?;
    let plant = FixedPlant::<M, N, C, K> { p, base };
    let y0: Vec<f64> = q0.iter().chain(qd0.iter()).copied().collect();
    // A stack-allocated state for the common sizes (no allocation per vector operation
    // inside Dopri5), a heap one beyond.
    macro_rules! fixed {
        ($($n:literal => $s:literal),*) => {
            match N {
                $($n => integrate(Const::<$s>, &plant, &y0, opts),)*
                _ => integrate(Dyn(2 * N), &plant, &y0, opts),
            }
        };
    }
    let (samples, stats) =
        fixed!(1 => 2, 2 => 4, 3 => 6, 4 => 8, 5 => 10, 6 => 12, 7 => 14, 8 => 16)?;
    let count = samples.len();
    Ok(Trajectory::from_samples(samples, count, stats))
}

/// [`simulate`] for a model whose size is known at run time: parameters `p` in declaration
/// order, the initial state `(q0, qd0)`, one channel of `base` per excitation channel.
pub fn simulate_dyn(
    model: &dyn DynModel,
    p: &[f64],
    q0: &[f64],
    qd0: &[f64],
    base: &DynBaseMotion,
    opts: &SimulationOptions,
) -> Result<DynTrajectory, SimulationError> {
    model
        .validate(p)
        .map_err(SimulationError::InvalidParameters)?;
    let n = model.dof();
    for (what, v) in [("q0", q0), ("qd0", qd0)] {
        if v.len() != n {
            return Err(SimulationError::Model {
                time: 0.0,
                error: ModelError::Invalid(format!(
                    "{what}: {} values given, the model has {n} coordinates",
                    v.len()
                )),
            });
        }
    }
    if base.channels.len() != model.channel_count() {
        return Err(SimulationError::Model {
            time: 0.0,
            error: ModelError::Invalid(format!(
                "base motion: {} channels given, the model has {}",
                base.channels.len(),
                model.channel_count()
            )),
        });
    }
    check_start(opts, base.validate(), q0, qd0)?;
    let plant = DynPlant { model, p, base };
    let y0: Vec<f64> = q0.iter().chain(qd0).copied().collect();
    let (samples, stats) = integrate(Dyn(2 * n), &plant, &y0, opts)?;
    let count = samples.len();
    Ok(DynTrajectory::from_samples(samples, count, stats))
}

/// Integrates `plant` from `y0` on the state dimension `dim` (`2 n`, stack-allocated for
/// `Const`) and samples the dense output on the grid `i * output_step`.
#[allow(clippy::type_complexity)]
fn integrate<S, D>(
    dim: D,
    plant: &S,
    y0: &[f64],
    opts: &SimulationOptions,
) -> Result<(Vec<(f64, S::Sample)>, SolverStats), SimulationError>
where
    S: Plant,
    D: Dim,
    DefaultAllocator: Allocator<D>,
{
    debug_assert_eq!(dim.value(), 2 * plant.dof());
    let samples = opts.samples();
    let t_last = (samples - 1) as f64 * opts.output_step;
    let rhs = Rhs {
        plant,
        failed: Cell::new(false),
        error: Cell::new(None),
        evaluations: Cell::new(0),
    };
    let y0 = OVector::<f64, D>::from_fn_generic(dim, U1, |i, _| y0[i]);
    let mut dense = ContinuousOutputModel::<f64, OVector<f64, D>>::new();
    let h_max = plant
        .step_limit()
        .min(opts.max_step.unwrap_or(f64::INFINITY))
        .min(t_last);
    let result = run_dopri5(&rhs, y0, t_last, h_max, opts, &mut dense);
    // A model error comes first: whatever the integrator made of the zero derivatives that
    // followed it is meaningless.
    if let Some((time, error)) = rhs.error.take() {
        return Err(SimulationError::Model { time, error });
    }
    let stats = solver_stats(result?, rhs.evaluations.get())?;
    Ok((sample_dense_output(&dense, plant, opts)?, stats))
}

/// Runs Dopri5 from `y0` at `t = 0` to `t_last` with continuous output into `dense`.
fn run_dopri5<S, D>(
    rhs: &Rhs<'_, S>,
    y0: OVector<f64, D>,
    t_last: f64,
    h_max: f64,
    opts: &SimulationOptions,
    dense: &mut ContinuousOutputModel<f64, OVector<f64, D>>,
) -> Result<Stats, SimulationError>
where
    S: Plant,
    D: Dim,
    DefaultAllocator: Allocator<D>,
{
    let mut stepper = Dopri5::from_param(
        RhsRef(rhs),
        0.0,
        t_last,
        opts.output_step,
        y0,
        opts.rtol,
        opts.atol,
        0.9,   // safety factor (Hairer's default)
        0.04,  // PI controller beta
        0.2,   // smallest step ratio
        10.0,  // largest step ratio
        h_max, // largest step
        0.0,   // initial step: automatic
        opts.max_steps,
        1000, // stiffness test every 1000 accepted steps
        OutputType::Continuous,
    );
    stepper
        .integrate_with_continuous_output_model(dense)
        .map_err(integration_error)
}

/// The integrator's failure as a [`SimulationError`].
fn integration_error(e: IntegrationError) -> SimulationError {
    match e {
        IntegrationError::MaxNumStepReached { x, n_step } => SimulationError::TooManySteps {
            time: x,
            steps: n_step,
        },
        IntegrationError::StepSizeUnderflow { x } => SimulationError::StepSizeUnderflow { time: x },
        IntegrationError::StiffnessDetected { x } => SimulationError::Stiff { time: x },
    }
}

/// Dopri5's counters with ours; no accepted step means no dense output at all.
fn solver_stats(s: Stats, rhs_evaluations: u64) -> Result<SolverStats, SimulationError> {
    if s.accepted_steps == 0 {
        return Err(SimulationError::IncompleteOutput { time: 0.0 });
    }
    Ok(SolverStats {
        accepted_steps: s.accepted_steps,
        rejected_steps: s.rejected_steps,
        rhs_evaluations,
    })
}

/// Samples the dense output on the exact grid `i * output_step` (the last step may end an ulp
/// short of the last output time, hence the clamp), with `q''`, energies and outputs from the
/// model at each sample.
fn sample_dense_output<S, D>(
    dense: &ContinuousOutputModel<f64, OVector<f64, D>>,
    plant: &S,
    opts: &SimulationOptions,
) -> Result<Vec<(f64, S::Sample)>, SimulationError>
where
    S: Plant,
    D: Dim,
    DefaultAllocator: Allocator<D>,
{
    let samples = opts.samples();
    let (_, t_hi) = dense.bounds();
    let mut out = Vec::with_capacity(samples);
    for i in 0..samples {
        let t = i as f64 * opts.output_step;
        let y = dense
            .evaluate(t.min(t_hi))
            .ok_or(SimulationError::IncompleteOutput { time: t })?;
        let sample = plant
            .sample(t, y.as_slice())
            .map_err(|error| SimulationError::Model { time: t, error })?;
        out.push((t, sample));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{opts, theta_h1};
    use super::super::{Channel, ChannelError};
    use super::*;
    use crate::models::{HeadNeck4, HeadNeck4Parameters, ThetaH1};
    use nalgebra::Vector4;
    use std::f64::consts::TAU;

    #[test]
    fn free_motion_of_head_neck4_conserves_energy() {
        let p = HeadNeck4Parameters::representative();
        let q0 = Vector4::new(0.2, 0.3, 0.35, -0.2);
        let qd0 = Vector4::new(0.5, -1.0, 1.5, 2.0);
        let o = SimulationOptions {
            rtol: 1e-10,
            atol: 1e-12,
            ..opts(10.0)
        };
        let traj = simulate::<HeadNeck4, 4, 3, 6>(&p, q0, qd0, &BaseMotion::at_rest(), &o).unwrap();
        assert_eq!(traj.len(), 10_001);
        assert!((traj.time[10_000] - 10.0).abs() < 1e-12);
        assert_eq!(traj.q[0], q0);
        let e = traj.total_energy();
        let t_max = traj.energy.iter().map(|e| e.kinetic).fold(0.0, f64::max);
        let drift = e.iter().map(|x| (x - e[0]).abs()).fold(0.0, f64::max);
        // Relative to the largest kinetic energy (stricter than relative to T + V, which
        // carries the arbitrary gravitational offset).
        let rel = drift / t_max;
        eprintln!(
            "energy drift {drift:.3e} J, T_max {t_max:.4} J, E0 {:.4} J, rel {rel:.3e}, {:?}",
            e[0], traj.stats
        );
        assert!(rel < 1e-8, "relative energy drift {rel:e}");
        // The motion is genuinely three-dimensional and large.
        assert!(traj.q.iter().any(|q| q[1].abs() > 0.3));
        // With the default tolerances it still conserves energy to about 1e-6.
        let loose =
            simulate::<HeadNeck4, 4, 3, 6>(&p, q0, qd0, &BaseMotion::at_rest(), &opts(10.0))
                .unwrap()
                .total_energy();
        let rel_loose = loose
            .iter()
            .map(|x| (x - loose[0]).abs())
            .fold(0.0, f64::max)
            / t_max;
        eprintln!("default tolerances: rel drift {rel_loose:.3e}");
        assert!(rel_loose < 1e-5, "relative energy drift {rel_loose:e}");
    }

    /// Zero crossings (linear interpolation) of a sampled signal.
    fn zero_crossings(t: &[f64], x: &[f64]) -> Vec<f64> {
        (1..x.len())
            .filter(|&i| x[i - 1] != 0.0 && x[i - 1].signum() != x[i].signum())
            .map(|i| t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]))
            .collect()
    }

    #[test]
    fn theta_h1_small_oscillation_period_is_linear() {
        let p = theta_h1();
        let k_eff = p.beta_theta_h - p.m_h * p.g * p.len_h; // cos(theta0) = 1 upright
        let j = p.m_h * p.len_h * p.len_h + p.i_yy_p;
        let period = TAU / (k_eff / j).sqrt();
        let q0 = SVector::<f64, 1>::new(0.01);
        let traj = simulate::<ThetaH1, 1, 2, 3>(
            &p,
            q0,
            SVector::zeros(),
            &BaseMotion::at_rest(),
            &opts(5.0),
        )
        .unwrap();
        let theta: Vec<f64> = traj.q.iter().map(|q| q[0]).collect();
        let z = zero_crossings(&traj.time, &theta);
        assert!(z.len() > 20, "{} crossings", z.len());
        let measured = 2.0 * (z[z.len() - 1] - z[0]) / (z.len() - 1) as f64;
        let rel = (measured / period - 1.0).abs();
        eprintln!("period {period:.6} s, measured {measured:.6} s, rel {rel:.2e}");
        assert!(rel < 1e-4, "period error {rel:e}");
        // Amplitude is kept (undamped).
        let amp = theta.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!((amp - 0.01).abs() < 1e-8, "amplitude {amp}");
    }

    #[test]
    fn theta_h1_base_sine_far_below_resonance_is_quasi_static() {
        let p = theta_h1();
        let k_eff = p.beta_theta_h - p.m_h * p.g * p.len_h;
        let j = p.m_h * p.len_h * p.len_h + p.i_yy_p;
        let f_n = (k_eff / j).sqrt() / TAU;
        // Base x: 5 cm at 1/20 of the natural frequency.
        let (amp, f) = (0.05, f_n / 20.0);
        let w = TAU * f;
        // Linear: J th'' + k_eff th = -m L x'' = m L A w^2 sin(w t).
        let quasi_static = p.m_h * p.len_h * amp * w * w / k_eff;
        let steady = quasi_static / (1.0 - (w * w * j / k_eff));
        // Start on the steady-state solution th = steady sin(w t), so no free vibration.
        let base = BaseMotion {
            channels: [Channel::sine(amp, f, 0.0).unwrap(), Channel::Zero],
        };
        let qd0 = SVector::<f64, 1>::new(steady * w);
        let traj =
            simulate::<ThetaH1, 1, 2, 3>(&p, SVector::zeros(), qd0, &base, &opts(2.0 / f)).unwrap();
        let peak = traj.q.iter().fold(0.0f64, |m, q| m.max(q[0].abs()));
        let rel_qs = (peak / quasi_static - 1.0).abs();
        let rel_lin = (peak / steady - 1.0).abs();
        eprintln!(
            "f_n {f_n:.4} Hz, f {f:.4} Hz, peak {peak:.6e} rad, quasi-static {quasi_static:.6e} \
             (rel {rel_qs:.2e}), linear steady {steady:.6e} (rel {rel_lin:.2e})"
        );
        assert!(rel_qs < 5e-3, "vs quasi-static {rel_qs:e}");
        assert!(rel_lin < 1e-5, "vs linear steady state {rel_lin:e}");
        // The whole history follows the steady-state sine.
        let worst = traj
            .time
            .iter()
            .zip(&traj.q)
            .map(|(t, q)| (q[0] - steady * (w * t).sin()).abs())
            .fold(0.0, f64::max);
        assert!(worst < 1e-5 * steady, "history error {worst:e}");

        // Outputs: head.x, head.y, head.z with rates and accelerations equal to central
        // differences of the sampled values (over 10 samples, 10 ms).
        let s = 10;
        let h = s as f64 * traj.time[1];
        let (mut err_rate, mut err_acc, mut scale_rate, mut scale_acc) =
            (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        for i in s..traj.len() - s {
            let (a, b, c) = (&traj.outputs[i - s], &traj.outputs[i], &traj.outputs[i + s]);
            for k in [0, 2] {
                let rate = (c.value[k] - a.value[k]) / (2.0 * h);
                let acc = (c.value[k] - 2.0 * b.value[k] + a.value[k]) / (h * h);
                err_rate = err_rate.max((rate - b.rate[k]).abs());
                err_acc = err_acc.max((acc - b.acceleration[k]).abs());
                scale_rate = scale_rate.max(b.rate[k].abs());
                scale_acc = scale_acc.max(b.acceleration[k].abs());
            }
        }
        eprintln!(
            "outputs: rate error {:.2e} of {scale_rate:.3e}, acceleration error {:.2e} of {scale_acc:.3e}",
            err_rate, err_acc
        );
        assert!(err_rate < 1e-4 * scale_rate, "rate {err_rate:e}");
        assert!(err_acc < 1e-4 * scale_acc, "acceleration {err_acc:e}");
        // The head's absolute x follows the base (quasi-static: nearly rigid).
        let x_head = traj
            .outputs
            .iter()
            .fold(0.0f64, |m, o| m.max(o.value[0].abs()));
        assert!(
            (x_head / amp - 1.0).abs() < 0.01,
            "head x amplitude {x_head}"
        );
    }

    #[test]
    fn invalid_options_inputs_and_parameters_are_typed_errors() {
        let p = theta_h1();
        let z = SVector::<f64, 1>::zeros();
        let at_rest = BaseMotion::<2>::at_rest();
        let run = |o: SimulationOptions| simulate::<ThetaH1, 1, 2, 3>(&p, z, z, &at_rest, &o);
        let name_of = |r: Result<Trajectory<1, 3>, SimulationError>| match r {
            Err(SimulationError::InvalidOption { name, .. }) => name,
            other => panic!("expected InvalidOption, got {other:?}"),
        };
        let d = SimulationOptions::default();
        assert_eq!(name_of(run(SimulationOptions { t_end: 0.0, ..d })), "t_end");
        assert_eq!(
            name_of(run(SimulationOptions {
                t_end: f64::NAN,
                ..d
            })),
            "t_end"
        );
        assert_eq!(
            name_of(run(SimulationOptions {
                t_end: f64::INFINITY,
                ..d
            })),
            "t_end"
        );
        assert_eq!(
            name_of(run(SimulationOptions {
                output_step: -1e-3,
                ..d
            })),
            "output_step"
        );
        assert_eq!(
            name_of(run(SimulationOptions {
                output_step: 2.0,
                ..d
            })),
            "output_step"
        );
        assert_eq!(
            name_of(run(SimulationOptions {
                output_step: 1e-12,
                ..d
            })),
            "output_step"
        );
        assert_eq!(name_of(run(SimulationOptions { rtol: 0.0, ..d })), "rtol");
        assert_eq!(name_of(run(SimulationOptions { rtol: 1e-17, ..d })), "rtol");
        assert_eq!(name_of(run(SimulationOptions { atol: -1.0, ..d })), "atol");
        assert_eq!(
            name_of(run(SimulationOptions { max_steps: 0, ..d })),
            "max_steps"
        );
        assert_eq!(
            name_of(run(SimulationOptions {
                max_step: Some(0.0),
                ..d
            })),
            "max_step"
        );
        assert!(run(d).is_ok());

        let nan = SVector::<f64, 1>::new(f64::NAN);
        let e = simulate::<ThetaH1, 1, 2, 3>(&p, z, nan, &at_rest, &d).unwrap_err();
        assert_eq!(
            e,
            SimulationError::NonFiniteInitialState {
                what: "qd0",
                index: 0
            }
        );
        assert!(e.to_string().contains("qd0[0]"));

        let mut bad = p;
        bad.m_h = -1.0;
        let e = simulate::<ThetaH1, 1, 2, 3>(&bad, z, z, &at_rest, &d).unwrap_err();
        assert!(
            matches!(e, SimulationError::InvalidParameters(ModelError::InvalidParameter { ref name, .. }) if name == "m_h"),
            "{e:?}"
        );

        let base = BaseMotion {
            channels: [
                Channel::Zero,
                Channel::Sine {
                    amplitude: 1.0,
                    frequency: -2.0,
                    phase: 0.0,
                },
            ],
        };
        let e = simulate::<ThetaH1, 1, 2, 3>(&p, z, z, &base, &d).unwrap_err();
        assert_eq!(
            e,
            SimulationError::InvalidBase {
                channel: 1,
                error: ChannelError::NegativeFrequency {
                    what: "frequency",
                    value: -2.0
                }
            }
        );
        assert!(std::error::Error::source(&e).is_some());

        let e = simulate::<ThetaH1, 1, 2, 3>(
            &p,
            SVector::<f64, 1>::new(0.5),
            z,
            &at_rest,
            &SimulationOptions { max_steps: 3, ..d },
        )
        .unwrap_err();
        assert!(matches!(e, SimulationError::TooManySteps { .. }), "{e:?}");
    }

    #[test]
    fn singular_mass_matrix_is_propagated_not_nan() {
        // Zero rotational inertias: upright, the phi rows of M vanish (they scale with
        // sin(theta)^2).
        let p = HeadNeck4Parameters {
            i_yy_o: 0.0,
            i_yz_o: 0.0,
            i_zz_o: 0.0,
            i_yy_p: 0.0,
            i_yz_p: 0.0,
            i_zz_p: 0.0,
            ..HeadNeck4Parameters::representative()
        };
        let z = Vector4::zeros();
        let e = simulate::<HeadNeck4, 4, 3, 6>(&p, z, z, &BaseMotion::at_rest(), &opts(1.0))
            .unwrap_err();
        assert_eq!(
            e,
            SimulationError::Model {
                time: 0.0,
                error: ModelError::SingularMassMatrix
            }
        );
        // Tilted, the same model is regular.
        let q0 = Vector4::new(0.1, 0.0, 0.1, 0.0);
        assert!(
            simulate::<HeadNeck4, 4, 3, 6>(&p, q0, z, &BaseMotion::at_rest(), &opts(0.01)).is_ok()
        );
    }

    crate::lagrangian! {
        /// Test model whose mass `m (1 - q^2)` vanishes at `q = 1`: coasting from `q = 0`
        /// with `q' = 1`, energy conservation `(1 - q^2) q'^2 = 1` drives the velocity to
        /// infinity at `q = 1`, reached at `t = pi / 4`.
        Vanishing {
            coordinates { q }
            parameters { m > 0 }
            excitation { x }
            kinetic = m / 2 * (1 - q^2) * dt(q)^2 + 0 * x;
        }
    }

    crate::lagrangian! {
        /// Test model whose mass matrix `diag(m, m (1 - a^2))` loses definiteness at
        /// `|a| = 1` on a smooth solution: with `b' = 0` the momentum of `b` stays zero and
        /// `a` moves uniformly, through `a = 1` at finite speed.
        Degenerate {
            coordinates { a, b }
            parameters { m > 0 }
            kinetic = m / 2 * (dt(a)^2 + (1 - a^2) * dt(b)^2);
        }
    }

    #[test]
    fn mass_matrix_failure_mid_run_stops_with_the_model_error() {
        let p = DegenerateParameters { m: 1.0 };
        let q0 = SVector::<f64, 2>::zeros();
        let qd0 = SVector::<f64, 2>::new(1.0, 0.0);
        let o = SimulationOptions {
            max_step: Some(0.1),
            ..opts(2.0)
        };
        let r = simulate::<Degenerate, 2, 0, 0>(&p, q0, qd0, &BaseMotion::at_rest(), &o);
        eprintln!("{r:?}");
        match r {
            Err(SimulationError::Model { time, error }) => {
                assert_eq!(error, ModelError::SingularMassMatrix);
                // a = t reaches 1 at t = 1; the failing evaluation is a stage at most one step
                // (0.1 s here) later.
                assert!((1.0..1.1).contains(&time), "failed at t = {time}");
            }
            other => panic!("expected a model error, got {other:?}"),
        }
        // Stopped before the singularity, the same run is fine and exact.
        let traj = simulate::<Degenerate, 2, 0, 0>(
            &p,
            q0,
            qd0,
            &BaseMotion::at_rest(),
            &SimulationOptions {
                max_step: Some(0.1),
                ..opts(0.9)
            },
        )
        .unwrap();
        assert!((traj.q[900][0] - 0.9).abs() < 1e-12);
    }

    #[test]
    fn finite_time_blow_up_is_a_step_size_underflow() {
        let p = VanishingParameters { m: 1.0 };
        let r = simulate::<Vanishing, 1, 1, 0>(
            &p,
            SVector::zeros(),
            SVector::<f64, 1>::new(1.0),
            &BaseMotion::at_rest(),
            &opts(2.0),
        );
        eprintln!("{r:?}");
        match r {
            Err(SimulationError::StepSizeUnderflow { time }) => {
                let rel = (time / std::f64::consts::FRAC_PI_4 - 1.0).abs();
                assert!(rel < 1e-6, "stopped at t = {time}");
            }
            other => panic!("expected a step-size underflow, got {other:?}"),
        }
    }

    /// Rough timing of the benchmark's workload (run with `--ignored --nocapture`, in
    /// release mode for a meaningful number): 10 s of HeadNeck4 under a 0.5 g, 5 Hz base z
    /// sine, output at 1 kHz, default tolerances.
    #[test]
    #[ignore]
    fn rough_benchmark_head_neck4_10_s() {
        let p = HeadNeck4Parameters::representative();
        let base = BaseMotion {
            channels: [
                Channel::Zero,
                Channel::Zero,
                Channel::sine_acceleration(0.5 * 9.81, 5.0, 0.0).unwrap(),
            ],
        };
        let q0 = Vector4::new(0.1, 0.05, 0.15, 0.0);
        let o = opts(10.0);
        let run = || simulate::<HeadNeck4, 4, 3, 6>(&p, q0, Vector4::zeros(), &base, &o).unwrap();
        let first = run();
        let mut times: Vec<f64> = (0..21)
            .map(|_| {
                let t = std::time::Instant::now();
                std::hint::black_box(run());
                t.elapsed().as_secs_f64() * 1e3
            })
            .collect();
        times.sort_by(f64::total_cmp);
        eprintln!(
            "HeadNeck4 10 s @ 1 kHz: median {:.2} ms (min {:.2}, max {:.2}); {:?}",
            times[10], times[0], times[20], first.stats
        );
    }
}
