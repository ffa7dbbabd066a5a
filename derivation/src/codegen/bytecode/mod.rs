//! The run-time back end: a program compiled into a compact register tape and run by an
//! interpreter, for models loaded from text at run time.
//!
//! A [`Tape`] is compiled from the same emission plan as the generated Rust
//! ([`super::schedule`]): the same statements, and in every expression the same
//! floating-point operations on the same operands in the same order (Rust evaluates
//! `a + b + c` as `(a + b) + c` and never contracts `a * b + c` into a fused multiply-add;
//! the tape's `a * b + c` instruction rounds twice, too), with the same functions (`libm`'s
//! `sincos`, `sin` and `cos`; std's `sqrt`, `powf`, `exp`, `ln`). Its results are therefore
//! bit-identical to the compiled code's (`tests/tests/runtime_tapes.rs` checks every
//! generated function of every catalog model).
//!
//! How it is built, one file each:
//! - `compile`: the schedule's operations recorded as single-assignment instructions
//!   (`ins`), products read once fused into the sum or product that reads them
//!   (superinstructions such as `a * b + c * d`, which still round after every operation),
//!   then placed in a register file: the inputs (copied in once, `[0, input_len)`), the
//!   constants (copied from the tape), the outputs (copied out once), then the values, each
//!   register reused once its value is dead. Every register index is checked here, so the
//!   interpreters have no bounds checks.
//! - `lower`: an operand that is the previous instruction's result is read from an
//!   accumulator held in a machine register (chains do not wait on memory).
//! - `ops`: the one list of executed operations, from which `run` generates the two
//!   interpreters: a loop generic over one value or `L` lanes per register ([`Tape::run_lanes`]),
//!   and for single runs ([`Tape::run`]) a threaded form in which each instruction carries
//!   its handler and each handler jumps to the next one's.
//!
//! The choices were measured on HeadNeck4's M + rest (163 operations), each against the one
//! before, in the same process: the superinstructions took it from 163 instructions to 84,
//! the accumulator took about 25% off the time per call, the threaded form another 16%.
//! Machine instructions per call under callgrind: 2453 with the first superinstructions (113
//! instructions), 1794 with all of them and the accumulator (84), 1324 threaded; the
//! compiled function, 624.

mod compile;
mod ins;
mod lower;
mod ops;
mod run;

use std::fmt;

use crate::codegen::Program;
use crate::expr::{Pool, SymbolId};

pub use compile::Options;

/// Why a tape could not be compiled or run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TapeError {
    /// The program reads an input symbol the input map does not place.
    UnmappedInput {
        /// The symbol, as written in the model.
        symbol: String,
    },
    /// The program reads a temporary no earlier statement binds (a malformed program).
    UnboundTemporary {
        /// The temporary's name.
        symbol: String,
    },
    /// The register file would not be addressable with 32-bit indices.
    TooLarge {
        /// The registers needed.
        registers: usize,
    },
    /// An invariant of the compiler failed (a bug, reported instead of run).
    Internal(&'static str),
    /// [`Tape::run`] got fewer inputs than the tape reads.
    InputLength {
        /// [`Tape::input_len`].
        needed: usize,
        /// The length given.
        given: usize,
    },
    /// [`Tape::run`] got an output slice of another length than the tape writes.
    OutputLength {
        /// [`Tape::output_len`].
        expected: usize,
        /// The length given.
        given: usize,
    },
}

impl fmt::Display for TapeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TapeError::UnmappedInput { symbol } => {
                write!(
                    f,
                    "the program reads `{symbol}`, which has no place in the inputs"
                )
            }
            TapeError::UnboundTemporary { symbol } => write!(
                f,
                "the program reads `{symbol}` before any statement computes it"
            ),
            TapeError::TooLarge { registers } => write!(
                f,
                "the program needs {registers} registers, more than a tape can address"
            ),
            TapeError::Internal(what) => write!(f, "internal error of the tape compiler: {what}"),
            TapeError::InputLength { needed, given } => {
                write!(f, "the tape reads {needed} inputs, but {given} were given")
            }
            TapeError::OutputLength { expected, given } => write!(
                f,
                "the tape writes {expected} outputs, but the output slice holds {given}"
            ),
        }
    }
}

impl std::error::Error for TapeError {}

/// A program compiled for the interpreter: the run-time twin of the program's generated Rust,
/// computing bit-identical results (module documentation).
#[derive(Debug, Clone)]
pub struct Tape {
    code: Vec<ops::Op>,
    threaded: Vec<run::Threaded>,
    constants: Vec<f64>,
    input_len: usize,
    constant_base: usize,
    output_base: usize,
    output_len: usize,
    registers: usize,
}

impl Tape {
    /// Compiles `program` (whose temporaries and inputs live in `pool`) through its schedule
    /// in the order of the generated `mass_matrix_and_rest` (each output right after the
    /// temporaries it needs). `input_index(s)` is where input symbol `s` sits in the flat
    /// input slice of [`Self::run`]; an input it does not place is an error.
    pub fn compile(
        program: &Program,
        pool: &mut Pool,
        input_index: &dyn Fn(SymbolId) -> Option<usize>,
    ) -> Result<Tape, TapeError> {
        compile::compile(program, pool, input_index, Options::default())
    }

    /// [`Self::compile`] with a choice of superinstructions and schedule order (the values
    /// computed are the same for every choice).
    pub fn compile_with(
        program: &Program,
        pool: &mut Pool,
        input_index: &dyn Fn(SymbolId) -> Option<usize>,
        options: Options,
    ) -> Result<Tape, TapeError> {
        compile::compile(program, pool, input_index, options)
    }

    /// The number of inputs the tape reads: its largest input index plus one.
    pub fn input_len(&self) -> usize {
        self.input_len
    }

    /// The number of outputs, `program.outputs.len()`, written in that order.
    pub fn output_len(&self) -> usize {
        self.output_len
    }

    /// The number of instructions (a superinstruction counts one).
    pub fn instructions(&self) -> usize {
        // the final `Halt` is not an operation
        self.code.len() - 1
    }

    /// The instructions, one per line, for inspection (the format is not stable).
    pub fn listing(&self) -> String {
        self.code.iter().map(|i| format!("{i:?}\n")).collect()
    }

    /// The size of the register file (inputs, constants, outputs and values).
    pub fn registers(&self) -> usize {
        self.registers
    }

    fn check(&self, inputs: usize, outputs: usize) -> Result<(), TapeError> {
        if inputs < self.input_len {
            return Err(TapeError::InputLength {
                needed: self.input_len,
                given: inputs,
            });
        }
        if outputs != self.output_len {
            return Err(TapeError::OutputLength {
                expected: self.output_len,
                given: outputs,
            });
        }
        Ok(())
    }

    /// One evaluation: the program's outputs at `inputs` (at least [`Self::input_len`]
    /// values; later ones are not read, so one slice of a model's whole input layout serves
    /// every tape of it) into `outputs` ([`Self::output_len`] values). `scratch` is the
    /// register file; it is grown as needed and never shrunk, so a reused one allocates
    /// nothing.
    pub fn run(
        &self,
        inputs: &[f64],
        outputs: &mut [f64],
        scratch: &mut Vec<f64>,
    ) -> Result<(), TapeError> {
        self.check(inputs.len(), outputs.len())?;
        if scratch.len() < self.registers {
            scratch.resize(self.registers, 0.0);
        }
        let regs = &mut scratch[..self.registers];
        regs[..self.input_len].copy_from_slice(&inputs[..self.input_len]);
        regs[self.constant_base..self.output_base].copy_from_slice(&self.constants);
        // SAFETY: `threaded` is `run::thread` of `code`, every register of which `compile`
        // checked against `registers`, and `regs` holds exactly `registers` values.
        unsafe { run::exec_threaded(&self.threaded, regs.as_mut_ptr()) };
        outputs.copy_from_slice(&regs[self.output_base..self.output_base + self.output_len]);
        Ok(())
    }

    /// `L` evaluations at once, lane-major: `inputs[i][l]` is input `i` of evaluation `l`,
    /// and likewise the outputs. Each instruction runs over all lanes before the next one
    /// (the arithmetic vectorizes across lanes); lane `l` is bit-identical to [`Self::run`]
    /// of lane `l`'s inputs.
    pub fn run_lanes<const L: usize>(
        &self,
        inputs: &[[f64; L]],
        outputs: &mut [[f64; L]],
        scratch: &mut Vec<[f64; L]>,
    ) -> Result<(), TapeError> {
        self.check(inputs.len(), outputs.len())?;
        if scratch.len() < self.registers {
            scratch.resize(self.registers, [0.0; L]);
        }
        let regs = &mut scratch[..self.registers];
        regs[..self.input_len].copy_from_slice(&inputs[..self.input_len]);
        for (r, &c) in regs[self.constant_base..self.output_base]
            .iter_mut()
            .zip(&self.constants)
        {
            *r = [c; L];
        }
        // SAFETY: `code` ends with the `Halt` `lower` appends, `compile` checked every
        // register of it against `registers`, and `regs` holds exactly `registers` lanes.
        unsafe { run::exec(&self.code, regs.as_mut_ptr()) };
        outputs.copy_from_slice(&regs[self.output_base..self.output_base + self.output_len]);
        Ok(())
    }
}
