//! The instruction of a tape before it is lowered for the interpreter: an operation kind
//! over up to four source registers and one or two destinations. The same shape holds
//! virtual registers (written once, while the superinstructions are formed) and, after
//! allocation, the registers of the register file.

use crate::codegen::schedule::Call;

/// What an instruction computes from its sources `s0..s3`, in this order of operations (a
/// fused kind rounds after every operation, as the operations it replaces did).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// `s0 + s1`.
    Add,
    /// `s0 - s1`.
    Sub,
    /// `s0 * s1`.
    Mul,
    /// `s0 / s1`.
    Div,
    /// `-s0`.
    Neg,
    /// `s0`.
    Copy,
    /// `f(s0)`.
    Call(Call),
    /// `s0.powf(s1)`.
    Powf,
    /// `(d, d2) = sincos(s0)`.
    SinCos,
    /// `s0 * s1 + s2`.
    MulAdd,
    /// `s0 * s1 - s2`.
    MulSub,
    /// `s2 - s0 * s1`.
    SubMul,
    /// `(s0 * s1) * s2`.
    Mul3,
    /// `((s0 * s1) * s2) * s3`.
    Mul4,
    /// `-(s0 * s1)`.
    NegMul,
    /// `s0 * s1 + s2 * s3`.
    Dot,
    /// `s0 * s1 - s2 * s3`.
    DotSub,
    /// `(s0 * s1) * s2 + s3`.
    Mul3Add,
    /// `(s0 * s1) * s2 - s3`.
    Mul3Sub,
    /// `s3 - (s0 * s1) * s2`.
    SubMul3,
    /// Removed (fused into its reader).
    Dead,
}

impl Kind {
    /// The number of sources.
    pub(crate) fn arity(self) -> usize {
        match self {
            Kind::Dead => 0,
            Kind::Neg | Kind::Copy | Kind::Call(_) | Kind::SinCos => 1,
            Kind::Add | Kind::Sub | Kind::Mul | Kind::Div | Kind::Powf | Kind::NegMul => 2,
            Kind::MulAdd | Kind::MulSub | Kind::SubMul | Kind::Mul3 => 3,
            Kind::Mul4
            | Kind::Dot
            | Kind::DotSub
            | Kind::Mul3Add
            | Kind::Mul3Sub
            | Kind::SubMul3 => 4,
        }
    }
}

/// One instruction: `d` (and, for `SinCos`, `d2`) from `s[..arity]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Ins {
    pub(crate) kind: Kind,
    pub(crate) d: u32,
    /// The cosine of a `SinCos`.
    pub(crate) d2: u32,
    pub(crate) s: [u32; 4],
}

impl Ins {
    /// `kind` of `sources` into `d`.
    pub(crate) fn new(kind: Kind, d: u32, sources: &[u32]) -> Ins {
        let mut s = [0; 4];
        s[..sources.len()].copy_from_slice(sources);
        Ins { kind, d, d2: d, s }
    }

    /// The registers read.
    pub(crate) fn sources(&self) -> &[u32] {
        &self.s[..self.kind.arity()]
    }

    /// The registers written.
    pub(crate) fn dests(&self) -> impl Iterator<Item = u32> {
        let n = match self.kind {
            Kind::Dead => 0,
            Kind::SinCos => 2,
            _ => 1,
        };
        [self.d, self.d2].into_iter().take(n)
    }
}
