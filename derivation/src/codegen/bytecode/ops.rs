//! The executed instruction set of a tape, listed once: [`op_table!`] calls a macro with every
//! operation (its register fields and the value it computes), from which the instruction type
//! ([`Op`]) and both interpreters (`super::run`) are generated, so that they cannot disagree.
//!
//! In each entry, `acc` is the previous instruction's result (`super::lower`) and `get!(x)`
//! reads register `x`; every operation stores its value into its register `d` and leaves it
//! in `acc`. Besides these, [`Op::SinCos`] stores a sine and a cosine, and [`Op::Halt`] ends
//! the tape.

/// Calls `$callback! { acc; $(#[doc] Name { fields } => value;)* }` with every operation.
macro_rules! op_table {
    ($callback:ident) => {
        $callback! {
            acc;
            /// `r[a] + r[b]`.
            Add { a, b } => get!(a).add(get!(b));
            /// `acc + r[b]`.
            AddA { b } => acc.add(get!(b));
            /// `r[a] - r[b]`.
            Sub { a, b } => get!(a).sub(get!(b));
            /// `acc - r[b]`.
            SubA { b } => acc.sub(get!(b));
            /// `r[a] - acc`.
            SubB { a } => get!(a).sub(acc);
            /// `r[a] * r[b]`.
            Mul { a, b } => get!(a).mul(get!(b));
            /// `acc * r[b]`.
            MulA { b } => acc.mul(get!(b));
            /// `r[a] / r[b]`.
            Div { a, b } => get!(a).div(get!(b));
            /// `acc / r[b]`.
            DivA { b } => acc.div(get!(b));
            /// `r[a] / acc`.
            DivB { a } => get!(a).div(acc);
            /// `-r[a]`.
            Neg { a } => get!(a).neg();
            /// `-acc`.
            NegA {  } => acc.neg();
            /// `r[a]`.
            Copy { a } => get!(a);
            /// `sqrt(r[a])`.
            Sqrt { a } => get!(a).root();
            /// `exp(r[a])`.
            Exp { a } => get!(a).exponential();
            /// `ln(r[a])`.
            Ln { a } => get!(a).logarithm();
            /// `sin(r[a])`.
            Sin { a } => get!(a).sine();
            /// `cos(r[a])`.
            Cos { a } => get!(a).cosine();
            /// `r[a].powf(r[e])`.
            Powf { a, e } => get!(a).power(get!(e));
            /// `r[a] * r[b] + r[c]`.
            MulAdd { a, b, c } => get!(a).mul(get!(b)).add(get!(c));
            /// `acc * r[b] + r[c]`.
            MulAddF { b, c } => acc.mul(get!(b)).add(get!(c));
            /// `r[a] * r[b] + acc`.
            MulAddC { a, b } => get!(a).mul(get!(b)).add(acc);
            /// `r[a] * r[b] - r[c]`.
            MulSub { a, b, c } => get!(a).mul(get!(b)).sub(get!(c));
            /// `acc * r[b] - r[c]`.
            MulSubF { b, c } => acc.mul(get!(b)).sub(get!(c));
            /// `r[a] * r[b] - acc`.
            MulSubC { a, b } => get!(a).mul(get!(b)).sub(acc);
            /// `r[c] - r[a] * r[b]`.
            SubMul { a, b, c } => get!(c).sub(get!(a).mul(get!(b)));
            /// `r[c] - acc * r[b]`.
            SubMulF { b, c } => get!(c).sub(acc.mul(get!(b)));
            /// `acc - r[a] * r[b]`.
            SubMulC { a, b } => acc.sub(get!(a).mul(get!(b)));
            /// `(r[a] * r[b]) * r[c]`.
            Mul3 { a, b, c } => get!(a).mul(get!(b)).mul(get!(c));
            /// `(acc * r[b]) * r[c]`.
            Mul3F { b, c } => acc.mul(get!(b)).mul(get!(c));
            /// `(r[a] * r[b]) * acc`.
            Mul3C { a, b } => get!(a).mul(get!(b)).mul(acc);
            /// `((r[a] * r[b]) * r[c]) * r[e]`.
            Mul4 { a, b, c, e } => get!(a).mul(get!(b)).mul(get!(c)).mul(get!(e));
            /// `((acc * r[b]) * r[c]) * r[e]`.
            Mul4F { b, c, e } => acc.mul(get!(b)).mul(get!(c)).mul(get!(e));
            /// `((r[a] * r[b]) * r[c]) * acc`.
            Mul4E { a, b, c } => get!(a).mul(get!(b)).mul(get!(c)).mul(acc);
            /// `-(r[a] * r[b])`.
            NegMul { a, b } => get!(a).mul(get!(b)).neg();
            /// `-(acc * r[b])`.
            NegMulA { b } => acc.mul(get!(b)).neg();
            /// `r[a] * r[b] + r[c] * r[e]`.
            Dot { a, b, c, e } => get!(a).mul(get!(b)).add(get!(c).mul(get!(e)));
            /// `acc * r[b] + r[c] * r[e]`.
            DotF { b, c, e } => acc.mul(get!(b)).add(get!(c).mul(get!(e)));
            /// `r[a] * r[b] - r[c] * r[e]`.
            DotSub { a, b, c, e } => get!(a).mul(get!(b)).sub(get!(c).mul(get!(e)));
            /// `acc * r[b] - r[c] * r[e]`.
            DotSubF { b, c, e } => acc.mul(get!(b)).sub(get!(c).mul(get!(e)));
            /// `r[a] * r[b] - acc * r[e]`.
            DotSubG { a, b, e } => get!(a).mul(get!(b)).sub(acc.mul(get!(e)));
            /// `(r[a] * r[b]) * r[c] + r[e]`.
            Mul3Add { a, b, c, e } => get!(a).mul(get!(b)).mul(get!(c)).add(get!(e));
            /// `(acc * r[b]) * r[c] + r[e]`.
            Mul3AddF { b, c, e } => acc.mul(get!(b)).mul(get!(c)).add(get!(e));
            /// `(r[a] * r[b]) * r[c] + acc`.
            Mul3AddC { a, b, c } => get!(a).mul(get!(b)).mul(get!(c)).add(acc);
            /// `(r[a] * r[b]) * r[c] - r[e]`.
            Mul3Sub { a, b, c, e } => get!(a).mul(get!(b)).mul(get!(c)).sub(get!(e));
            /// `(acc * r[b]) * r[c] - r[e]`.
            Mul3SubF { b, c, e } => acc.mul(get!(b)).mul(get!(c)).sub(get!(e));
            /// `(r[a] * r[b]) * r[c] - acc`.
            Mul3SubC { a, b, c } => get!(a).mul(get!(b)).mul(get!(c)).sub(acc);
            /// `r[e] - (r[a] * r[b]) * r[c]`.
            SubMul3 { a, b, c, e } => get!(e).sub(get!(a).mul(get!(b)).mul(get!(c)));
            /// `r[e] - (acc * r[b]) * r[c]`.
            SubMul3F { b, c, e } => get!(e).sub(acc.mul(get!(b)).mul(get!(c)));
            /// `acc - (r[a] * r[b]) * r[c]`.
            SubMul3C { a, b, c } => acc.sub(get!(a).mul(get!(b)).mul(get!(c)));
        }
    };
}
pub(crate) use op_table;

macro_rules! define_op {
    ($acc:ident; $($(#[$doc:meta])* $name:ident { $($field:ident),* } => $value:expr;)*) => {
        /// One executed instruction: registers are indices into the register file.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub(crate) enum Op {
            $($(#[$doc])* $name { d: u32, $($field: u32),* },)*
            /// `(r[s], r[c]) = sincos(r[a])`, leaving the cosine in `acc`.
            SinCos { s: u32, c: u32, a: u32 },
            /// The end of the tape (its last instruction, and only there).
            Halt,
        }
    };
}
op_table!(define_op);
