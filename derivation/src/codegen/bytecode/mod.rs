//! The run-time back end: a program compiled into a compact register tape and run by an
//! interpreter, for models loaded from text at run time.
//!
//! A [`Tape`] is compiled from the same emission plan as the generated Rust
//! ([`super::schedule`]): the same statements, and in every expression the same
//! floating-point operations on the same operands in the same order (Rust evaluates
//! `a + b + c` as `(a + b) + c` and never contracts `a * b + c` into a fused multiply-add;
//! the tape's `a * b + c` instruction rounds twice, too), with the same functions (`libm`'s
//! `sincos`, `sin` and `cos`; std's `sqrt`, `powf`, `exp`, `ln`). Its results are therefore
//! bit-identical to the compiled code's.
//!
//! Layout of the register file: the inputs (copied in once, `[0, input_len)`), the constants
//! (copied from the tape), the outputs (copied out once), then the values, each register
//! reused once its value is dead. Instructions are three-address (four for the
//! superinstructions); every register index is checked when the tape is compiled, so the
//! inner loop has no bounds checks.

mod compile;
mod run;

use std::fmt;

use crate::codegen::Program;
use crate::expr::{Pool, SymbolId};

pub use compile::Options;

/// One instruction; registers are indices into the register file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Ins {
    Add {
        d: u32,
        a: u32,
        b: u32,
    },
    Sub {
        d: u32,
        a: u32,
        b: u32,
    },
    Mul {
        d: u32,
        a: u32,
        b: u32,
    },
    Div {
        d: u32,
        a: u32,
        b: u32,
    },
    /// `d = a * b + c`, rounded twice.
    MulAdd {
        d: u32,
        a: u32,
        b: u32,
        c: u32,
    },
    /// `d = c + a * b`, rounded twice.
    AddMul {
        d: u32,
        c: u32,
        a: u32,
        b: u32,
    },
    /// `d = a * b - c`, rounded twice.
    MulSub {
        d: u32,
        a: u32,
        b: u32,
        c: u32,
    },
    /// `d = c - a * b`, rounded twice.
    SubMul {
        d: u32,
        c: u32,
        a: u32,
        b: u32,
    },
    /// `d = (a * b) * c`.
    Mul3 {
        d: u32,
        a: u32,
        b: u32,
        c: u32,
    },
    Neg {
        d: u32,
        a: u32,
    },
    Copy {
        d: u32,
        a: u32,
    },
    Sqrt {
        d: u32,
        a: u32,
    },
    Exp {
        d: u32,
        a: u32,
    },
    Ln {
        d: u32,
        a: u32,
    },
    Sin {
        d: u32,
        a: u32,
    },
    Cos {
        d: u32,
        a: u32,
    },
    /// `d = a.powf(e)`, `e` a constant's register.
    Powf {
        d: u32,
        a: u32,
        e: u32,
    },
    /// `(s, c) = sincos(a)`.
    SinCos {
        s: u32,
        c: u32,
        a: u32,
    },
}

impl Ins {
    /// Every register the instruction reads or writes.
    fn registers(&self) -> Vec<u32> {
        match *self {
            Ins::Add { d, a, b }
            | Ins::Sub { d, a, b }
            | Ins::Mul { d, a, b }
            | Ins::Div { d, a, b } => vec![d, a, b],
            Ins::MulAdd { d, a, b, c }
            | Ins::AddMul { d, c, a, b }
            | Ins::MulSub { d, a, b, c }
            | Ins::SubMul { d, c, a, b }
            | Ins::Mul3 { d, a, b, c } => vec![d, a, b, c],
            Ins::Neg { d, a }
            | Ins::Copy { d, a }
            | Ins::Sqrt { d, a }
            | Ins::Exp { d, a }
            | Ins::Ln { d, a }
            | Ins::Sin { d, a }
            | Ins::Cos { d, a } => vec![d, a],
            Ins::Powf { d, a, e } => vec![d, a, e],
            Ins::SinCos { s, c, a } => vec![s, c, a],
        }
    }
}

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
    code: Vec<Ins>,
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

    /// The number of instructions.
    pub fn instructions(&self) -> usize {
        self.code.len()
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
        // SAFETY: `compile` checked every register of `code` against `registers`, and
        // `regs` holds exactly `registers` values.
        unsafe { run::exec(&self.code, regs.as_mut_ptr()) };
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
        // SAFETY: as in `run`.
        unsafe { run::exec(&self.code, regs.as_mut_ptr()) };
        outputs.copy_from_slice(&regs[self.output_base..self.output_base + self.output_len]);
        Ok(())
    }
}
