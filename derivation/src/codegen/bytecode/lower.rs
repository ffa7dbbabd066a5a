//! The executed form of a tape: each instruction rewritten to read the previous
//! instruction's result from an accumulator the interpreter keeps in a machine register,
//! instead of from the register file.
//!
//! Every instruction still stores its result into its register (a later reader finds it
//! there), and also leaves it in the accumulator; an operand that is the value the
//! immediately preceding instruction computed is read from the accumulator. Straight-line
//! code from expression trees is mostly such chains (`a * b`, then `+ c`, then `* d`), and a
//! chain through the accumulator waits only for the arithmetic, not for a store to reach a
//! load. The operations and their operands are unchanged: `acc * r` where the program
//! multiplies `r * acc` is the same double (IEEE addition and multiplication are
//! commutative).

use super::ins::{Ins, Kind};
use super::ops::Op;
use crate::codegen::schedule::Call;

/// The accumulator form of `code` (with `accumulator` false, every operand is read from the
/// register file), ending with [`Op::Halt`].
pub(super) fn lower(code: &[Ins], accumulator: bool) -> Vec<Op> {
    let mut out = Vec::with_capacity(code.len() + 1);
    // the register the accumulator mirrors: the previous instruction's destination
    let mut acc: Option<u32> = None;
    for ins in code {
        let is = |r: u32| accumulator && acc == Some(r);
        let [a, b, c, e] = ins.s;
        let d = ins.d;
        let op = match ins.kind {
            Kind::Add if is(a) => Op::AddA { d, b },
            Kind::Add if is(b) => Op::AddA { d, b: a },
            Kind::Add => Op::Add { d, a, b },
            Kind::Sub if is(a) => Op::SubA { d, b },
            Kind::Sub if is(b) => Op::SubB { d, a },
            Kind::Sub => Op::Sub { d, a, b },
            Kind::Mul if is(a) => Op::MulA { d, b },
            Kind::Mul if is(b) => Op::MulA { d, b: a },
            Kind::Mul => Op::Mul { d, a, b },
            Kind::Div if is(a) => Op::DivA { d, b },
            Kind::Div if is(b) => Op::DivB { d, a },
            Kind::Div => Op::Div { d, a, b },
            Kind::Neg if is(a) => Op::NegA { d },
            Kind::Neg => Op::Neg { d, a },
            Kind::Copy => Op::Copy { d, a },
            Kind::Call(Call::Sqrt) => Op::Sqrt { d, a },
            Kind::Call(Call::Exp) => Op::Exp { d, a },
            Kind::Call(Call::Ln) => Op::Ln { d, a },
            Kind::Call(Call::Sin) => Op::Sin { d, a },
            Kind::Call(Call::Cos) => Op::Cos { d, a },
            Kind::Powf => Op::Powf { d, a, e: b },
            Kind::SinCos => Op::SinCos { s: d, c: ins.d2, a },
            Kind::MulAdd if is(a) => Op::MulAddF { d, b, c },
            Kind::MulAdd if is(b) => Op::MulAddF { d, b: a, c },
            Kind::MulAdd if is(c) => Op::MulAddC { d, a, b },
            Kind::MulAdd => Op::MulAdd { d, a, b, c },
            Kind::MulSub if is(a) => Op::MulSubF { d, b, c },
            Kind::MulSub if is(b) => Op::MulSubF { d, b: a, c },
            Kind::MulSub if is(c) => Op::MulSubC { d, a, b },
            Kind::MulSub => Op::MulSub { d, a, b, c },
            Kind::SubMul if is(a) => Op::SubMulF { d, b, c },
            Kind::SubMul if is(b) => Op::SubMulF { d, b: a, c },
            Kind::SubMul if is(c) => Op::SubMulC { d, a, b },
            Kind::SubMul => Op::SubMul { d, a, b, c },
            Kind::Mul3 if is(a) => Op::Mul3F { d, b, c },
            Kind::Mul3 if is(b) => Op::Mul3F { d, b: a, c },
            Kind::Mul3 if is(c) => Op::Mul3C { d, a, b },
            Kind::Mul3 => Op::Mul3 { d, a, b, c },
            Kind::Mul4 if is(a) => Op::Mul4F { d, b, c, e },
            Kind::Mul4 if is(b) => Op::Mul4F { d, b: a, c, e },
            Kind::Mul4 if is(e) => Op::Mul4E { d, a, b, c },
            Kind::Mul4 => Op::Mul4 { d, a, b, c, e },
            Kind::NegMul if is(a) => Op::NegMulA { d, b },
            Kind::NegMul if is(b) => Op::NegMulA { d, b: a },
            Kind::NegMul => Op::NegMul { d, a, b },
            // a * b + c * e: either product may come first
            Kind::Dot if is(a) => Op::DotF { d, b, c, e },
            Kind::Dot if is(b) => Op::DotF { d, b: a, c, e },
            Kind::Dot if is(c) => Op::DotF {
                d,
                b: e,
                c: a,
                e: b,
            },
            Kind::Dot if is(e) => Op::DotF {
                d,
                b: c,
                c: a,
                e: b,
            },
            Kind::Dot => Op::Dot { d, a, b, c, e },
            Kind::DotSub if is(a) => Op::DotSubF { d, b, c, e },
            Kind::DotSub if is(b) => Op::DotSubF { d, b: a, c, e },
            Kind::DotSub if is(c) => Op::DotSubG { d, a, b, e },
            Kind::DotSub if is(e) => Op::DotSubG { d, a, b, e: c },
            Kind::DotSub => Op::DotSub { d, a, b, c, e },
            Kind::Mul3Add if is(a) => Op::Mul3AddF { d, b, c, e },
            Kind::Mul3Add if is(b) => Op::Mul3AddF { d, b: a, c, e },
            Kind::Mul3Add if is(e) => Op::Mul3AddC { d, a, b, c },
            Kind::Mul3Add => Op::Mul3Add { d, a, b, c, e },
            Kind::Mul3Sub if is(a) => Op::Mul3SubF { d, b, c, e },
            Kind::Mul3Sub if is(b) => Op::Mul3SubF { d, b: a, c, e },
            Kind::Mul3Sub if is(e) => Op::Mul3SubC { d, a, b, c },
            Kind::Mul3Sub => Op::Mul3Sub { d, a, b, c, e },
            Kind::SubMul3 if is(a) => Op::SubMul3F { d, b, c, e },
            Kind::SubMul3 if is(b) => Op::SubMul3F { d, b: a, c, e },
            Kind::SubMul3 if is(e) => Op::SubMul3C { d, a, b, c },
            Kind::SubMul3 => Op::SubMul3 { d, a, b, c, e },
            Kind::Dead => continue,
        };
        acc = Some(if ins.kind == Kind::SinCos { ins.d2 } else { d });
        out.push(op);
    }
    out.push(Op::Halt);
    out
}
