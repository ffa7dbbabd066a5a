//! The interpreters of a tape, both generated from the one list of operations
//! ([`op_table!`]): a loop over the instructions generic over what a register holds (one
//! `f64`, or `L` lanes of them), so that the batched run performs, lane by lane, exactly the
//! operations of the single one; and, for single runs, a threaded form in which every
//! instruction carries its handler and each handler calls the next one's (`Threaded`).

use super::ops::{op_table, Op};

/// What a register holds: one value, or one value per lane. Every operation is the IEEE
/// operation of `f64` (lane by lane), and the calls are the same functions the generated Rust
/// calls (`libm`'s `sin`, `cos`, `sincos`; std's `sqrt`, `exp`, `ln`, `powf`). No method is
/// named like an inherent method of `f64` (`sin`, `sqrt`, ...): on a plain `f64` the
/// inherent one would be called instead (std's `sin` is not `libm`'s).
pub(crate) trait Lane: Copy {
    fn zero() -> Self;
    fn add(self, o: Self) -> Self;
    fn sub(self, o: Self) -> Self;
    fn mul(self, o: Self) -> Self;
    fn div(self, o: Self) -> Self;
    fn neg(self) -> Self;
    fn root(self) -> Self;
    fn exponential(self) -> Self;
    fn logarithm(self) -> Self;
    fn sine(self) -> Self;
    fn cosine(self) -> Self;
    fn power(self, e: Self) -> Self;
    fn sincos(self) -> (Self, Self);
}

impl Lane for f64 {
    #[inline(always)]
    fn zero() -> f64 {
        0.0
    }
    #[inline(always)]
    fn add(self, o: f64) -> f64 {
        self + o
    }
    #[inline(always)]
    fn sub(self, o: f64) -> f64 {
        self - o
    }
    #[inline(always)]
    fn mul(self, o: f64) -> f64 {
        self * o
    }
    #[inline(always)]
    fn div(self, o: f64) -> f64 {
        self / o
    }
    #[inline(always)]
    fn neg(self) -> f64 {
        -self
    }
    #[inline(always)]
    fn root(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn exponential(self) -> f64 {
        f64::exp(self)
    }
    #[inline(always)]
    fn logarithm(self) -> f64 {
        f64::ln(self)
    }
    #[inline(always)]
    fn sine(self) -> f64 {
        libm::sin(self)
    }
    #[inline(always)]
    fn cosine(self) -> f64 {
        libm::cos(self)
    }
    #[inline(always)]
    fn power(self, e: f64) -> f64 {
        f64::powf(self, e)
    }
    #[inline(always)]
    fn sincos(self) -> (f64, f64) {
        libm::sincos(self)
    }
}

impl<const L: usize> Lane for [f64; L] {
    #[inline(always)]
    fn zero() -> Self {
        [0.0; L]
    }
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] + o[l])
    }
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] - o[l])
    }
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] * o[l])
    }
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        std::array::from_fn(|l| self[l] / o[l])
    }
    #[inline(always)]
    fn neg(self) -> Self {
        std::array::from_fn(|l| -self[l])
    }
    #[inline(always)]
    fn root(self) -> Self {
        std::array::from_fn(|l| f64::sqrt(self[l]))
    }
    #[inline(always)]
    fn exponential(self) -> Self {
        std::array::from_fn(|l| f64::exp(self[l]))
    }
    #[inline(always)]
    fn logarithm(self) -> Self {
        std::array::from_fn(|l| f64::ln(self[l]))
    }
    #[inline(always)]
    fn sine(self) -> Self {
        std::array::from_fn(|l| libm::sin(self[l]))
    }
    #[inline(always)]
    fn cosine(self) -> Self {
        std::array::from_fn(|l| libm::cos(self[l]))
    }
    #[inline(always)]
    fn power(self, e: Self) -> Self {
        std::array::from_fn(|l| f64::powf(self[l], e[l]))
    }
    #[inline(always)]
    fn sincos(self) -> (Self, Self) {
        let mut s = [0.0; L];
        let mut c = [0.0; L];
        for l in 0..L {
            (s[l], c[l]) = libm::sincos(self[l]);
        }
        (s, c)
    }
}

macro_rules! interpreter {
    ($acc:ident; $($(#[$doc:meta])* $name:ident { $($field:ident),* } => $value:expr;)*) => {
        /// Runs `code` on the register file at `r`.
        ///
        /// # Safety
        /// `code` must end with [`Op::Halt`], and every register index of `code` must be below
        /// the length of the register file at `r` (`Tape::compile` emits the `Halt` and checks
        /// every register, and the callers size the register file to `Tape::registers`).
        #[inline(always)]
        pub(crate) unsafe fn exec<V: Lane>(code: &[Op], r: *mut V) {
            // Every instruction reads its operands before it writes, so a destination may be
            // one of its own operands (the allocator reuses a register freed by it).
            macro_rules! get {
                ($i:expr) => {
                    // SAFETY: `$i` is below the register file's length (the contract).
                    unsafe { *r.add($i as usize) }
                };
            }
            // the previous instruction's result (`lower`): held in a machine register
            // across instructions, so that a chain of operations does not wait on memory
            let mut $acc = V::zero();
            let mut next = code.as_ptr();
            // No bounds test per instruction: the tape ends with `Halt`, the loop's only
            // exit.
            loop {
                // SAFETY: `next` points into `code`, at or before its final `Halt` (the
                // contract): it starts at the first instruction and advances one per
                // iteration, and the iteration that reads the `Halt` returns.
                let op = unsafe { *next };
                // SAFETY: `op` is not the final `Halt` unless this iteration returns, so the
                // next instruction is in `code` (one past its end at most, not read).
                next = unsafe { next.add(1) };
                let (d, v) = match op {
                    $(Op::$name { d, $($field),* } => (d, $value),)*
                    Op::SinCos { s, c, a } => {
                        let (sv, cv) = get!(a).sincos();
                        // SAFETY: as for `get!`.
                        unsafe { *r.add(s as usize) = sv };
                        (c, cv)
                    }
                    Op::Halt => return,
                };
                // SAFETY: as for `get!`.
                unsafe { *r.add(d as usize) = v };
                $acc = v;
            }
        }
    };
}
op_table!(interpreter);

/// A handler of the threaded interpreter: computes its instruction at `t` on the register
/// file at `r` with the previous result `acc`, then calls the next instruction's handler and
/// returns what it returns (the result of the last instruction of the block).
type Handler = unsafe fn(*const Threaded, *mut f64, f64) -> f64;

/// One instruction of the threaded interpreter: its handler and its registers (the fields of
/// its [`Op`]; a `SinCos` keeps its sine's register in `b`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Threaded {
    f: Handler,
    d: u32,
    a: u32,
    b: u32,
    c: u32,
    e: u32,
}

/// Instructions per block of the threaded form: a block ends with a return to the loop of
/// [`exec_threaded`]. Where the compiler turns a handler's call of the next one into a jump
/// (a tail call, what makes the form fast), this costs one call per block; where it does
/// not, the calls nest at most this deep.
const BLOCK: usize = 64;

macro_rules! threaded {
    ($acc:ident; $($(#[$doc:meta])* $name:ident { $($field:ident),* } => $value:expr;)*) => {
        /// The handlers, one per operation: `t` points at an instruction of a block built by
        /// [`thread`], `r` at a register file holding every register of the block.
        #[allow(non_snake_case, unused_variables)]
        mod handlers {
            use super::{Lane, Threaded};

            $(
                $(#[$doc])*
                ///
                /// # Safety
                /// `t` must point at an instruction of a block built by [`super::thread`], all
                /// of whose registers are in the register file at `r`.
                pub(super) unsafe fn $name(t: *const Threaded, r: *mut f64, $acc: f64) -> f64 {
                    // SAFETY: `t` points at an instruction of a block (the contract).
                    let this = unsafe { *t };
                    let d = this.d;
                    $(let $field = this.$field;)*
                    #[allow(unused_macros)]
                    macro_rules! get {
                        ($i:expr) => {
                            // SAFETY: every register of the block is in the file at `r`.
                            unsafe { *r.add($i as usize) }
                        };
                    }
                    let v: f64 = $value;
                    // SAFETY: as for `get!`.
                    unsafe { *r.add(d as usize) = v };
                    // SAFETY: an operation is followed by another instruction of its block,
                    // at the latest the block's `end`.
                    let next = unsafe { t.add(1) };
                    // SAFETY: `next` is an instruction of the same block, whose handler's
                    // contract this one's implies.
                    unsafe { ((*next).f)(next, r, v) }
                }
            )*

            /// `(r[b], r[d]) = sincos(r[a])`, leaving the cosine.
            ///
            /// # Safety
            /// As for the other handlers.
            pub(super) unsafe fn sin_cos(t: *const Threaded, r: *mut f64, $acc: f64) -> f64 {
                // SAFETY: `t` points at an instruction of a block (the contract).
                let Threaded { d, a, b, .. } = unsafe { *t };
                // SAFETY: `a`, `b` and `d` are registers of the block, in the file at `r`.
                let (s, c) = unsafe { *r.add(a as usize) }.sincos();
                // SAFETY: as above.
                unsafe { *r.add(b as usize) = s };
                // SAFETY: as above.
                unsafe { *r.add(d as usize) = c };
                // SAFETY: an operation is followed by another instruction of its block.
                let next = unsafe { t.add(1) };
                // SAFETY: `next` is an instruction of the same block.
                unsafe { ((*next).f)(next, r, c) }
            }

            /// The end of a block: returns the last result to [`super::exec_threaded`].
            ///
            /// # Safety
            /// None needed (it reads nothing); `unsafe` for the handlers' common type.
            pub(super) unsafe fn end(_t: *const Threaded, _r: *mut f64, $acc: f64) -> f64 {
                $acc
            }
        }

        /// The threaded form of `code`: its instructions (without the final `Halt`) in blocks
        /// of [`BLOCK`], each block followed by an `end`.
        pub(crate) fn thread(code: &[Op]) -> Vec<Threaded> {
            let end = Threaded { f: handlers::end, d: 0, a: 0, b: 0, c: 0, e: 0 };
            let ops: Vec<&Op> = code.iter().filter(|op| !matches!(op, Op::Halt)).collect();
            let mut out = Vec::with_capacity(ops.len() + ops.len() / BLOCK + 1);
            for block in ops.chunks(BLOCK) {
                for op in block {
                    let mut t = end;
                    match **op {
                        $(Op::$name { d, $($field),* } => {
                            t.f = handlers::$name;
                            t.d = d;
                            $(t.$field = $field;)*
                        })*
                        Op::SinCos { s, c, a } => {
                            t.f = handlers::sin_cos;
                            (t.d, t.a, t.b) = (c, a, s);
                        }
                        Op::Halt => {}
                    }
                    out.push(t);
                }
                out.push(end);
            }
            out
        }
    };
}
op_table!(threaded);

/// Runs the threaded form `code` (built by [`thread`]) on the register file at `r`.
///
/// # Safety
/// `code` must be what [`thread`] returned for a tape whose registers are all below the
/// length of the register file at `r`.
pub(crate) unsafe fn exec_threaded(code: &[Threaded], r: *mut f64) {
    let mut acc = 0.0;
    let mut start = 0;
    while start < code.len() {
        // SAFETY: `start` is the first instruction of a block (blocks are `BLOCK`
        // instructions and an `end`, the last one possibly shorter), whose handlers the
        // contract makes sound.
        acc = unsafe { (code[start].f)(&code[start], r, acc) };
        start += BLOCK + 1;
    }
}
