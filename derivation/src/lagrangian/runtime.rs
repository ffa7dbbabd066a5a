//! A derived model's programs as run-time tapes ([`crate::codegen::bytecode`]): the standard
//! flat layout of their inputs ([`InputLayout`]), one [`Tape`] per generated function
//! ([`tapes`]), the sensitivity programs derived on demand for a model declared without
//! `generate { sensitivities }` ([`sensitivity_programs`]), and the listing of every program
//! ([`listing`]). The tapes compute what the macro's generated functions compute, bit for bit.

use std::collections::HashMap;
use std::ops::Range;

use super::derive::{self, Built, Input, OutputSensitivity, Sensitivity, Slot};
use crate::codegen::bytecode::{Tape, TapeError};
use crate::codegen::Program;
use crate::expr::SymbolId;

/// Where each input of a model's tapes sits in one flat slice:
/// `[parameters | q | qd | qdd | q0 | base position | base velocity | base acceleration |
/// time]`, parameters in declaration order, coordinates in equation order, channels in
/// declaration order (the arguments of the generated functions: `p`, `q`, `qd`, `qdd`, `q0`,
/// `base.position`, `base.velocity`, `base.acceleration`, `base.time`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputLayout {
    /// The parameters.
    pub parameters: Range<usize>,
    /// The coordinates `q`.
    pub q: Range<usize>,
    /// The velocities `q'`.
    pub qd: Range<usize>,
    /// The accelerations `q''`.
    pub qdd: Range<usize>,
    /// The operating point `q0` of the linearizations.
    pub q0: Range<usize>,
    /// The excitation channels' positions.
    pub base_position: Range<usize>,
    /// The channels' velocities.
    pub base_velocity: Range<usize>,
    /// The channels' accelerations.
    pub base_acceleration: Range<usize>,
    /// Time.
    pub time: usize,
    /// The length of the whole slice.
    pub len: usize,
}

impl InputLayout {
    /// The layout of a model of `parameters` parameters, `coordinates` coordinates and
    /// `channels` excitation channels.
    pub fn new(parameters: usize, coordinates: usize, channels: usize) -> InputLayout {
        let mut next = 0;
        let mut range = |n: usize| {
            next += n;
            next - n..next
        };
        let parameters = range(parameters);
        let q = range(coordinates);
        let qd = range(coordinates);
        let qdd = range(coordinates);
        let q0 = range(coordinates);
        let base_position = range(channels);
        let base_velocity = range(channels);
        let base_acceleration = range(channels);
        let time = range(1).start;
        InputLayout {
            parameters,
            q,
            qd,
            qdd,
            q0,
            base_position,
            base_velocity,
            base_acceleration,
            time,
            len: next,
        }
    }

    /// The layout of a derived model, sized by its declarations.
    pub fn of(built: &Built) -> InputLayout {
        let d = &built.declarations;
        InputLayout::new(d.parameters.len(), d.coordinates.len(), d.excitation.len())
    }

    /// Where `input` sits, or `None` for an index outside the declared sizes.
    pub fn index(&self, input: Input) -> Option<usize> {
        let at = |r: &Range<usize>, i: usize| (i < r.len()).then(|| r.start + i);
        match input {
            Input::Parameter(i) => at(&self.parameters, i),
            Input::Coordinate(i, 0) => at(&self.q, i),
            Input::Coordinate(i, 1) => at(&self.qd, i),
            Input::Coordinate(i, 2) => at(&self.qdd, i),
            Input::Coordinate(..) => None,
            Input::OperatingPoint(i) => at(&self.q0, i),
            Input::Channel(c, 0) => at(&self.base_position, c),
            Input::Channel(c, 1) => at(&self.base_velocity, c),
            Input::Channel(c, 2) => at(&self.base_acceleration, c),
            Input::Channel(..) => None,
            Input::Time => Some(self.time),
        }
    }
}

/// The tape of `linearize_with_sensitivities`: the outputs of [`Tapes::linear`] in the same
/// order, then one per [`Slot`] (see [`derive::Sensitivity`]).
#[derive(Debug, Clone)]
pub struct SensitivityTape {
    /// The tape.
    pub tape: Tape,
    /// Where each derivative output goes.
    pub slots: Vec<Slot>,
}

/// The tape of `linearize_outputs_with_sensitivities`: the outputs of
/// [`Tapes::output_linear`] in the same order, then one per slot `(parameter, entry index)`
/// (see [`derive::OutputSensitivity`]).
#[derive(Debug, Clone)]
pub struct OutputSensitivityTape {
    /// The tape.
    pub tape: Tape,
    /// `(parameter, entry index)` of each derivative output.
    pub slots: Vec<(usize, usize)>,
}

/// One tape per program of [`derive::Programs`], each with that program's output order, all
/// reading one slice in [`Self::layout`].
#[derive(Debug, Clone)]
pub struct Tapes {
    /// Where every input sits.
    pub layout: InputLayout,
    /// The mass matrix's upper triangle, row by row (`mass_matrix`).
    pub mass: Tape,
    /// The upper triangle, then `rest_i` (`mass_matrix_and_rest`).
    pub mass_and_rest: Tape,
    /// `T`, `V`, `D` (`energy`).
    pub energy: Tape,
    /// `M0`, `C0`, `K0` (n x n each), `B0` (n x c), row-major, then `r0` (`linearize`).
    pub linear: Tape,
    /// Per output channel its value, rate and acceleration (`outputs`).
    pub outputs: Tape,
    /// Per output channel `value0`, then per coordinate `p_q`, `a_qdd`, `a_qd`, `a_q`, then per
    /// channel `p_base`, `a_base` (`linearize_outputs`).
    pub output_linear: Tape,
    /// `linearize_with_sensitivities`, if the model has the program (declared with
    /// `generate { sensitivities }`, or derived by [`sensitivity_programs`]).
    pub sensitivity: Option<SensitivityTape>,
    /// `linearize_outputs_with_sensitivities`, likewise.
    pub output_sensitivity: Option<OutputSensitivityTape>,
}

/// The tapes of every program of `built`, reading [`InputLayout::of`]`(built)`.
pub fn tapes(built: &mut Built) -> Result<Tapes, TapeError> {
    let layout = InputLayout::of(built);
    let index: HashMap<SymbolId, usize> = built
        .inputs
        .iter()
        .filter_map(|&(s, input)| layout.index(input).map(|i| (s, i)))
        .collect();
    let input_index = |s: SymbolId| index.get(&s).copied();
    let pool = &mut built.pool;
    let p = &built.programs;
    let mut tape = |program: &Program| Tape::compile(program, pool, &input_index);
    Ok(Tapes {
        mass: tape(&p.mass.program)?,
        mass_and_rest: tape(&p.mass_and_rest.program)?,
        energy: tape(&p.energy.program)?,
        linear: tape(&p.linear.program)?,
        outputs: tape(&p.outputs.program)?,
        output_linear: tape(&p.output_linear.program)?,
        sensitivity: match &p.sensitivity {
            Some(s) => Some(SensitivityTape {
                tape: tape(&s.compiled.program)?,
                slots: s.slots.clone(),
            }),
            None => None,
        },
        output_sensitivity: match &p.output_sensitivity {
            Some(s) => Some(OutputSensitivityTape {
                tape: tape(&s.compiled.program)?,
                slots: s.slots.clone(),
            }),
            None => None,
        },
        layout,
    })
}

/// Derives the two sensitivity programs (`linearize_with_sensitivities` and
/// `linearize_outputs_with_sensitivities`, as `generate { sensitivities }` would) into
/// `built.programs` where they are missing, so that every model loaded at run time offers
/// sensitivities. Programs already there are kept.
pub fn sensitivity_programs(built: &mut Built) {
    let parameters = built.declarations.parameter_symbols.clone();
    if built.programs.sensitivity.is_none() {
        let s: Sensitivity = derive::sensitivity(&mut built.pool, &built.derived, &parameters);
        built.programs.sensitivity = Some(s);
    }
    if built.programs.output_sensitivity.is_none() {
        let d = &built.declarations;
        let entries = derive::output_linearization(
            &mut built.pool,
            &built.derived,
            &built.outputs,
            &d.coordinate_symbols,
            &d.channel_symbols,
        );
        let s: OutputSensitivity =
            derive::output_sensitivity(&mut built.pool, &entries, &parameters);
        built.programs.output_sensitivity = Some(s);
    }
}

/// Every program of `built` as plain text ([`Program::to_plain`]), each headed by
/// `== <name>` and in a fixed order: `mass`, `mass_and_rest`, `energy`, `linear`, `outputs`,
/// `output_linear`, then `sensitivity` and `output_sensitivity` where present.
pub fn listing(built: &mut Built) -> String {
    let p = &built.programs;
    let mut programs: Vec<(&str, &Program)> = vec![
        ("mass", &p.mass.program),
        ("mass_and_rest", &p.mass_and_rest.program),
        ("energy", &p.energy.program),
        ("linear", &p.linear.program),
        ("outputs", &p.outputs.program),
        ("output_linear", &p.output_linear.program),
    ];
    if let Some(s) = &p.sensitivity {
        programs.push(("sensitivity", &s.compiled.program));
    }
    if let Some(s) = &p.output_sensitivity {
        programs.push(("output_sensitivity", &s.compiled.program));
    }
    let mut text = String::new();
    for (name, program) in programs {
        text.push_str(&format!("== {name}\n"));
        text.push_str(&program.to_plain(&mut built.pool));
    }
    text
}

/// A 64-bit fingerprint of a [`listing`] (FNV-1a): the generated code carries the one of its
/// programs (`PROGRAMS_FINGERPRINT`), so a test can show that the programs a model file
/// builds at run time are the ones the macro built inside the compiler.
pub fn fingerprint(listing: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in listing.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}
