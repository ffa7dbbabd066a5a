//! The interpreter of a tape: one loop over three-address instructions on a register file,
//! generic over what a register holds (one `f64`, or `L` lanes of them), so that the batched
//! run performs, lane by lane, exactly the operations of the single one.

use super::Ins;

/// What a register holds: one value, or one value per lane. Every operation is the IEEE
/// operation of `f64` (lane by lane), and the calls are the same functions the generated Rust
/// calls (`libm`'s `sin`, `cos`, `sincos`; std's `sqrt`, `exp`, `ln`, `powf`).
pub(crate) trait Lane: Copy {
    fn add(self, o: Self) -> Self;
    fn sub(self, o: Self) -> Self;
    fn mul(self, o: Self) -> Self;
    fn div(self, o: Self) -> Self;
    fn neg(self) -> Self;
    fn sqrt(self) -> Self;
    fn exp(self) -> Self;
    fn ln(self) -> Self;
    fn sin(self) -> Self;
    fn cos(self) -> Self;
    fn powf(self, e: Self) -> Self;
    fn sincos(self) -> (Self, Self);
}

impl Lane for f64 {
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
    fn sqrt(self) -> f64 {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn exp(self) -> f64 {
        f64::exp(self)
    }
    #[inline(always)]
    fn ln(self) -> f64 {
        f64::ln(self)
    }
    #[inline(always)]
    fn sin(self) -> f64 {
        libm::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> f64 {
        libm::cos(self)
    }
    #[inline(always)]
    fn powf(self, e: f64) -> f64 {
        f64::powf(self, e)
    }
    #[inline(always)]
    fn sincos(self) -> (f64, f64) {
        libm::sincos(self)
    }
}

impl<const L: usize> Lane for [f64; L] {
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
    fn sqrt(self) -> Self {
        std::array::from_fn(|l| f64::sqrt(self[l]))
    }
    #[inline(always)]
    fn exp(self) -> Self {
        std::array::from_fn(|l| f64::exp(self[l]))
    }
    #[inline(always)]
    fn ln(self) -> Self {
        std::array::from_fn(|l| f64::ln(self[l]))
    }
    #[inline(always)]
    fn sin(self) -> Self {
        std::array::from_fn(|l| libm::sin(self[l]))
    }
    #[inline(always)]
    fn cos(self) -> Self {
        std::array::from_fn(|l| libm::cos(self[l]))
    }
    #[inline(always)]
    fn powf(self, e: Self) -> Self {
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

/// Runs `code` on the register file at `r`.
///
/// # Safety
/// Every register index of `code` must be below the length of the register file at `r`
/// (`Tape::compile` checks it for every instruction it emits, and the callers size the
/// register file to `Tape::registers`).
#[inline(always)]
pub(crate) unsafe fn exec<V: Lane>(code: &[Ins], r: *mut V) {
    // Every instruction reads its operands before it writes, so a destination may be one of
    // its own operands (the register allocator reuses a register freed by this instruction).
    macro_rules! get {
        ($i:expr) => {
            // SAFETY: `$i` is below the register file's length (the function's contract).
            unsafe { *r.add($i as usize) }
        };
    }
    macro_rules! set {
        ($i:expr, $v:expr) => {{
            let v = $v;
            // SAFETY: as for `get!`.
            unsafe { *r.add($i as usize) = v }
        }};
    }
    for ins in code {
        match *ins {
            Ins::Add { d, a, b } => set!(d, get!(a).add(get!(b))),
            Ins::Sub { d, a, b } => set!(d, get!(a).sub(get!(b))),
            Ins::Mul { d, a, b } => set!(d, get!(a).mul(get!(b))),
            Ins::Div { d, a, b } => set!(d, get!(a).div(get!(b))),
            Ins::MulAdd { d, a, b, c } => set!(d, get!(a).mul(get!(b)).add(get!(c))),
            Ins::AddMul { d, c, a, b } => set!(d, get!(c).add(get!(a).mul(get!(b)))),
            Ins::MulSub { d, a, b, c } => set!(d, get!(a).mul(get!(b)).sub(get!(c))),
            Ins::SubMul { d, c, a, b } => set!(d, get!(c).sub(get!(a).mul(get!(b)))),
            Ins::Mul3 { d, a, b, c } => set!(d, get!(a).mul(get!(b)).mul(get!(c))),
            Ins::Neg { d, a } => set!(d, get!(a).neg()),
            Ins::Copy { d, a } => set!(d, get!(a)),
            Ins::Sqrt { d, a } => set!(d, get!(a).sqrt()),
            Ins::Exp { d, a } => set!(d, get!(a).exp()),
            Ins::Ln { d, a } => set!(d, get!(a).ln()),
            Ins::Sin { d, a } => set!(d, get!(a).sin()),
            Ins::Cos { d, a } => set!(d, get!(a).cos()),
            Ins::Powf { d, a, e } => set!(d, get!(a).powf(get!(e))),
            Ins::SinCos { s, c, a } => {
                let (sv, cv) = get!(a).sincos();
                set!(s, sv);
                set!(c, cv);
            }
        }
    }
}
