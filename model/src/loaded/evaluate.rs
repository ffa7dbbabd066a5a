//! [`DynModel`] for [`LoadedModel`]: each function fills the tape's flat input slice
//! (`derivation::lagrangian::runtime::InputLayout`), runs the tape of the program the macro
//! would have compiled, and puts the outputs where the generated function puts them.

use std::cell::RefCell;

use derivation::codegen::bytecode::Tape;
use derivation::lagrangian::derive::Part;
use nalgebra::{DMatrix, DVector};

use super::LoadedModel;
use crate::dynamic::{
    check_batch, check_len, DynBase, DynLinearization, DynModel, DynOutputLinearization,
    DynOutputs, Equations,
};
use crate::{Description, Energy, ModelError};

/// The lanes of one batched run: states evaluated together by [`Tape::run_lanes`].
const LANES: usize = 8;

/// Per-thread work space of the tapes (no allocation per call once warm).
#[derive(Default)]
struct Work {
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    registers: Vec<f64>,
    lane_inputs: Vec<[f64; LANES]>,
    lane_outputs: Vec<[f64; LANES]>,
    lane_registers: Vec<[f64; LANES]>,
}

thread_local! {
    static WORK: RefCell<Work> = RefCell::new(Work::default());
}

/// What one call gives the tape.
#[derive(Default)]
struct Args<'a> {
    p: &'a [f64],
    q: Option<&'a [f64]>,
    qd: Option<&'a [f64]>,
    qdd: Option<&'a [f64]>,
    q0: Option<&'a [f64]>,
    base: Option<&'a DynBase>,
}

impl LoadedModel {
    /// Checks the argument lengths and writes them into `inputs` (zeros elsewhere).
    fn fill(&self, args: &Args, inputs: &mut Vec<f64>) -> Result<(), ModelError> {
        let layout = &self.tapes.layout;
        inputs.clear();
        inputs.resize(layout.len, 0.0);
        check_len("parameters", args.p, layout.parameters.len())?;
        inputs[layout.parameters.clone()].copy_from_slice(args.p);
        for (what, values, range) in [
            ("q", args.q, &layout.q),
            ("qd", args.qd, &layout.qd),
            ("qdd", args.qdd, &layout.qdd),
            ("q0", args.q0, &layout.q0),
        ] {
            if let Some(v) = values {
                check_len(what, v, range.len())?;
                inputs[range.clone()].copy_from_slice(v);
            }
        }
        if let Some(b) = args.base {
            let c = layout.base_position.len();
            if b.position.len() != c || b.velocity.len() != c || b.acceleration.len() != c {
                return Err(ModelError::Invalid(format!(
                    "base motion: {} channels given, the model has {c}",
                    b.channels()
                )));
            }
            inputs[layout.base_position.clone()].copy_from_slice(&b.position);
            inputs[layout.base_velocity.clone()].copy_from_slice(&b.velocity);
            inputs[layout.base_acceleration.clone()].copy_from_slice(&b.acceleration);
            inputs[layout.time] = b.time;
        }
        Ok(())
    }

    /// Runs `tape` on `args` and hands its outputs to `read`.
    fn run<T>(
        &self,
        tape: &Tape,
        args: &Args,
        read: impl FnOnce(&[f64]) -> T,
    ) -> Result<T, ModelError> {
        WORK.with(|w| {
            let mut w = w.borrow_mut();
            let Work {
                inputs,
                outputs,
                registers,
                ..
            } = &mut *w;
            self.fill(args, inputs)?;
            outputs.clear();
            outputs.resize(tape.output_len(), 0.0);
            tape.run(inputs, outputs, registers)
                .map_err(|e| ModelError::Invalid(format!("the model's tape: {e}")))?;
            Ok(read(outputs))
        })
    }
}

/// The symmetric matrix whose upper triangle `upper` holds row by row.
fn symmetric(n: usize, upper: &[f64]) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(n, n);
    let mut k = 0;
    for i in 0..n {
        for j in i..n {
            m[(i, j)] = upper[k];
            m[(j, i)] = upper[k];
            k += 1;
        }
    }
    m
}

/// `M0`, `C0`, `K0`, `B0` (row-major) and `r0` from the outputs of the linearization tape.
fn linearization(n: usize, c: usize, out: &[f64]) -> DynLinearization {
    let mut lin = DynLinearization::zeros(n, c);
    let mut k = 0;
    for m in [&mut lin.m0, &mut lin.c0, &mut lin.k0] {
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] = out[k];
                k += 1;
            }
        }
    }
    for i in 0..n {
        for j in 0..c {
            lin.b0[(i, j)] = out[k];
            k += 1;
        }
    }
    for i in 0..n {
        lin.r0[i] = out[k];
        k += 1;
    }
    lin
}

/// The output linearization from the outputs of its tape (the order of
/// `derivation::lagrangian::derive::Programs::output_linear`).
fn output_linearization(n: usize, c: usize, k: usize, out: &[f64]) -> DynOutputLinearization {
    let mut o = DynOutputLinearization::zeros(n, c, k);
    let mut at = 0;
    let mut next = || {
        at += 1;
        out[at - 1]
    };
    for idx in 0..k {
        o.value0[idx] = next();
        for j in 0..n {
            o.p_q[(idx, j)] = next();
            o.a_qdd[(idx, j)] = next();
            o.a_qd[(idx, j)] = next();
            o.a_q[(idx, j)] = next();
        }
        for j in 0..c {
            o.p_base[(idx, j)] = next();
            o.a_base[(idx, j)] = next();
        }
    }
    o
}

/// The entry `index` (in the output linearization's order) of `o`, for a derivative slot.
fn output_entry(
    o: &mut DynOutputLinearization,
    n: usize,
    c: usize,
    index: usize,
) -> Option<&mut f64> {
    let per_output = 1 + 4 * n + 2 * c;
    let (idx, r) = (index / per_output, index % per_output);
    if idx >= o.outputs() {
        return None;
    }
    if r == 0 {
        return o.value0.get_mut(idx);
    }
    let r = r - 1;
    if r < 4 * n {
        let (j, which) = (r / 4, r % 4);
        let m = match which {
            0 => &mut o.p_q,
            1 => &mut o.a_qdd,
            2 => &mut o.a_qd,
            _ => &mut o.a_q,
        };
        return m.get_mut((idx, j));
    }
    let r = r - 4 * n;
    let (j, which) = (r / 2, r % 2);
    let m = if which == 0 {
        &mut o.p_base
    } else {
        &mut o.a_base
    };
    m.get_mut((idx, j))
}

impl DynModel for LoadedModel {
    fn description(&self) -> &Description {
        &self.description
    }

    fn equations(&self) -> Equations<'_> {
        self.equations_text()
    }

    fn mass_matrix(&self, p: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError> {
        let n = self.dof();
        let args = Args {
            p,
            q: Some(q),
            ..Args::default()
        };
        self.run(&self.tapes.mass, &args, |out| symmetric(n, out))
    }

    fn mass_matrix_and_rest(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        base: &DynBase,
    ) -> Result<(DMatrix<f64>, DVector<f64>), ModelError> {
        let n = self.dof();
        let args = Args {
            p,
            q: Some(q),
            qd: Some(qd),
            base: Some(base),
            ..Args::default()
        };
        self.run(&self.tapes.mass_and_rest, &args, |out| {
            let upper = n * (n + 1) / 2;
            (
                symmetric(n, &out[..upper]),
                DVector::from_column_slice(&out[upper..]),
            )
        })
    }

    fn residual(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        base: &DynBase,
    ) -> Result<DVector<f64>, ModelError> {
        check_len("qdd", qdd, self.dof())?;
        let (m, rest) = self.mass_matrix_and_rest(p, q, qd, base)?;
        Ok(m * DVector::from_column_slice(qdd) + rest)
    }

    fn energy(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        base: &DynBase,
    ) -> Result<Energy, ModelError> {
        let args = Args {
            p,
            q: Some(q),
            qd: Some(qd),
            base: Some(base),
            ..Args::default()
        };
        self.run(&self.tapes.energy, &args, |out| Energy {
            kinetic: out[0],
            potential: out[1],
            dissipation: out[2],
        })
    }

    fn linearize(&self, p: &[f64], q0: &[f64]) -> Result<DynLinearization, ModelError> {
        let (n, c) = (self.dof(), self.channel_count());
        let args = Args {
            p,
            q0: Some(q0),
            ..Args::default()
        };
        self.run(&self.tapes.linear, &args, |out| linearization(n, c, out))
    }

    fn outputs(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        base: &DynBase,
    ) -> Result<DynOutputs, ModelError> {
        let k = self.output_count();
        let args = Args {
            p,
            q: Some(q),
            qd: Some(qd),
            qdd: Some(qdd),
            base: Some(base),
            ..Args::default()
        };
        self.run(&self.tapes.outputs, &args, |out| DynOutputs {
            value: DVector::from_fn(k, |i, _| out[3 * i]),
            rate: DVector::from_fn(k, |i, _| out[3 * i + 1]),
            acceleration: DVector::from_fn(k, |i, _| out[3 * i + 2]),
        })
    }

    fn linearize_outputs(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<DynOutputLinearization, ModelError> {
        let (n, c, k) = (self.dof(), self.channel_count(), self.output_count());
        let args = Args {
            p,
            q0: Some(q0),
            ..Args::default()
        };
        self.run(&self.tapes.output_linear, &args, |out| {
            output_linearization(n, c, k, out)
        })
    }

    fn linearize_with_sensitivities(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<(DynLinearization, Vec<DynLinearization>), ModelError> {
        let (n, c, np) = (self.dof(), self.channel_count(), self.parameter_count());
        let (tape, _) = self.sensitivity_tapes()?;
        let args = Args {
            p,
            q0: Some(q0),
            ..Args::default()
        };
        self.run(&tape.tape, &args, |out| {
            let entries = n * n * 3 + n * c + n;
            let lin = linearization(n, c, &out[..entries]);
            let mut d = vec![DynLinearization::zeros(n, c); np];
            for (slot, &v) in tape.slots.iter().zip(&out[entries..]) {
                let Some(x) = d.get_mut(slot.parameter) else {
                    continue;
                };
                match slot.part {
                    Part::Mass => x.m0[(slot.row, slot.col)] = v,
                    Part::Damping => x.c0[(slot.row, slot.col)] = v,
                    Part::Stiffness => x.k0[(slot.row, slot.col)] = v,
                    Part::Input => x.b0[(slot.row, slot.col)] = v,
                    Part::Residual => x.r0[slot.row] = v,
                }
            }
            (lin, d)
        })
    }

    fn linearize_outputs_with_sensitivities(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<(DynOutputLinearization, Vec<DynOutputLinearization>), ModelError> {
        let (n, c, k, np) = (
            self.dof(),
            self.channel_count(),
            self.output_count(),
            self.parameter_count(),
        );
        let (_, tape) = self.sensitivity_tapes()?;
        let args = Args {
            p,
            q0: Some(q0),
            ..Args::default()
        };
        self.run(&tape.tape, &args, |out| {
            let entries = k * (1 + 4 * n + 2 * c);
            let o = output_linearization(n, c, k, &out[..entries]);
            let mut d = vec![DynOutputLinearization::zeros(n, c, k); np];
            for (&(parameter, index), &v) in tape.slots.iter().zip(&out[entries..]) {
                if let Some(x) = d
                    .get_mut(parameter)
                    .and_then(|x| output_entry(x, n, c, index))
                {
                    *x = v;
                }
            }
            (o, d)
        })
    }

    fn mass_matrix_and_rest_batch(
        &self,
        p: &[f64],
        q: &[&[f64]],
        qd: &[&[f64]],
        base: &[DynBase],
    ) -> Result<Vec<(DMatrix<f64>, DVector<f64>)>, ModelError> {
        check_batch(q.len(), qd.len(), base.len())?;
        let n = self.dof();
        let upper = n * (n + 1) / 2;
        let tape = &self.tapes.mass_and_rest;
        let mut result = Vec::with_capacity(q.len());
        WORK.with(|w| {
            let mut w = w.borrow_mut();
            let Work {
                inputs,
                lane_inputs,
                lane_outputs,
                lane_registers,
                ..
            } = &mut *w;
            for start in (0..q.len()).step_by(LANES) {
                let lanes = (q.len() - start).min(LANES);
                lane_inputs.clear();
                lane_inputs.resize(self.tapes.layout.len, [0.0; LANES]);
                for l in 0..LANES {
                    // a short last batch repeats its last state in the idle lanes
                    let s = start + l.min(lanes - 1);
                    let args = Args {
                        p,
                        q: Some(q[s]),
                        qd: Some(qd[s]),
                        base: Some(&base[s]),
                        ..Args::default()
                    };
                    self.fill(&args, inputs)?;
                    for (lane, &v) in lane_inputs.iter_mut().zip(inputs.iter()) {
                        lane[l] = v;
                    }
                }
                lane_outputs.clear();
                lane_outputs.resize(tape.output_len(), [0.0; LANES]);
                tape.run_lanes(lane_inputs, lane_outputs, lane_registers)
                    .map_err(|e| ModelError::Invalid(format!("the model's tape: {e}")))?;
                for l in 0..lanes {
                    let out: Vec<f64> = lane_outputs.iter().map(|v| v[l]).collect();
                    result.push((
                        symmetric(n, &out[..upper]),
                        DVector::from_column_slice(&out[upper..]),
                    ));
                }
            }
            Ok::<(), ModelError>(())
        })?;
        Ok(result)
    }
}
