//! The compiled formula: a flat tape of instructions on registers of second-order hyper-dual
//! numbers, and its evaluator.
//!
//! Compilation: the folded tree is emitted in SSA form with common sub-expressions shared
//! (structurally equal instructions get one id), operations with a constant operand get their
//! own opcode (`a + c`, `c·a`, `c / a`, `aⁿ` for integer `n`, `a²`), then registers are
//! allocated by last use so that a formula needs only a handful of them.
//! Evaluation is one `match` per instruction over a fixed-size stack array: no recursion, no
//! allocation.

use std::collections::HashMap;

use crate::parse::{Bin, Node, Un};

/// A second-order hyper-dual number: a value with its exact first and second partial
/// derivatives with respect to `x` and `y`. Arithmetic on it is the chain rule, so a formula
/// evaluated on `x = (x, 1, 0, 0, 0, 0)`, `y = (y, 0, 1, 0, 0, 0)` gives `φ`, `∇φ` and `∇²φ`
/// exactly (to rounding).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Hd {
    pub(crate) v: f64,
    pub(crate) dx: f64,
    pub(crate) dy: f64,
    pub(crate) xx: f64,
    pub(crate) xy: f64,
    pub(crate) yy: f64,
}

impl Hd {
    const ZERO: Self = Self {
        v: 0.0,
        dx: 0.0,
        dy: 0.0,
        xx: 0.0,
        xy: 0.0,
        yy: 0.0,
    };

    #[inline]
    fn constant(v: f64) -> Self {
        Self { v, ..Self::ZERO }
    }

    /// `f(a)` given `f(a.v)`, `f'(a.v)`, `f''(a.v)`.
    #[inline]
    fn chain(a: Self, f: f64, d1: f64, d2: f64) -> Self {
        Self {
            v: f,
            dx: d1 * a.dx,
            dy: d1 * a.dy,
            xx: d1 * a.xx + d2 * a.dx * a.dx,
            xy: d1 * a.xy + d2 * a.dx * a.dy,
            yy: d1 * a.yy + d2 * a.dy * a.dy,
        }
    }

    /// `f(a, b)` given `f` and its partials `fa, fb, faa, fab, fbb` at `(a.v, b.v)`.
    #[inline]
    fn chain2(a: Self, b: Self, f: f64, fa: f64, fb: f64, faa: f64, fab: f64, fbb: f64) -> Self {
        Self {
            v: f,
            dx: fa * a.dx + fb * b.dx,
            dy: fa * a.dy + fb * b.dy,
            xx: fa * a.xx
                + fb * b.xx
                + faa * a.dx * a.dx
                + 2.0 * fab * a.dx * b.dx
                + fbb * b.dx * b.dx,
            xy: fa * a.xy
                + fb * b.xy
                + faa * a.dx * a.dy
                + fab * (a.dx * b.dy + a.dy * b.dx)
                + fbb * b.dx * b.dy,
            yy: fa * a.yy
                + fb * b.yy
                + faa * a.dy * a.dy
                + 2.0 * fab * a.dy * b.dy
                + fbb * b.dy * b.dy,
        }
    }

    #[inline]
    fn add(a: Self, b: Self) -> Self {
        Self {
            v: a.v + b.v,
            dx: a.dx + b.dx,
            dy: a.dy + b.dy,
            xx: a.xx + b.xx,
            xy: a.xy + b.xy,
            yy: a.yy + b.yy,
        }
    }

    #[inline]
    fn sub(a: Self, b: Self) -> Self {
        Self {
            v: a.v - b.v,
            dx: a.dx - b.dx,
            dy: a.dy - b.dy,
            xx: a.xx - b.xx,
            xy: a.xy - b.xy,
            yy: a.yy - b.yy,
        }
    }

    #[inline]
    fn scale(a: Self, c: f64) -> Self {
        Self {
            v: a.v * c,
            dx: a.dx * c,
            dy: a.dy * c,
            xx: a.xx * c,
            xy: a.xy * c,
            yy: a.yy * c,
        }
    }

    #[inline]
    fn mul(a: Self, b: Self) -> Self {
        Self {
            v: a.v * b.v,
            dx: a.dx * b.v + a.v * b.dx,
            dy: a.dy * b.v + a.v * b.dy,
            xx: a.xx * b.v + 2.0 * a.dx * b.dx + a.v * b.xx,
            xy: a.xy * b.v + a.dx * b.dy + a.dy * b.dx + a.v * b.xy,
            yy: a.yy * b.v + 2.0 * a.dy * b.dy + a.v * b.yy,
        }
    }

    #[inline]
    fn sq(a: Self) -> Self {
        Self::chain(a, a.v * a.v, 2.0 * a.v, 2.0)
    }

    #[inline]
    fn recip(a: Self) -> Self {
        let r = 1.0 / a.v;
        Self::chain(a, r, -r * r, 2.0 * r * r * r)
    }

    #[inline]
    fn powi(a: Self, n: i32) -> Self {
        // aⁿ⁻² computed once; aⁿ⁻¹ and aⁿ from it, so a = 0 gives exact zeros for n ≥ 2.
        let p2 = a.v.powi(n - 2);
        let p1 = p2 * a.v;
        let nf = f64::from(n);
        Self::chain(a, p1 * a.v, nf * p1, nf * (nf - 1.0) * p2)
    }

    #[inline]
    fn powf(a: Self, c: f64) -> Self {
        let p = a.v.powf(c);
        if a.v == 0.0 {
            return Self::chain(
                a,
                p,
                c * a.v.powf(c - 1.0),
                c * (c - 1.0) * a.v.powf(c - 2.0),
            );
        }
        let d1 = c * p / a.v;
        Self::chain(a, p, d1, (c - 1.0) * d1 / a.v)
    }

    #[inline]
    fn unary(a: Self, f: Un) -> Self {
        let v = a.v;
        match f {
            Un::Neg => Self::scale(a, -1.0),
            Un::Sqrt => {
                let s = v.sqrt();
                let d1 = 0.5 / s;
                Self::chain(a, s, d1, -0.5 * d1 / v)
            }
            Un::Exp => {
                let e = v.exp();
                Self::chain(a, e, e, e)
            }
            Un::Ln => {
                let r = 1.0 / v;
                Self::chain(a, v.ln(), r, -r * r)
            }
            Un::Sin => {
                let (s, c) = v.sin_cos();
                Self::chain(a, s, c, -s)
            }
            Un::Cos => {
                let (s, c) = v.sin_cos();
                Self::chain(a, c, -s, -c)
            }
            Un::Tan => {
                let t = v.tan();
                let d1 = 1.0 + t * t;
                Self::chain(a, t, d1, 2.0 * t * d1)
            }
            Un::Sinh => Self::chain(a, v.sinh(), v.cosh(), v.sinh()),
            Un::Cosh => Self::chain(a, v.cosh(), v.sinh(), v.cosh()),
            Un::Tanh => {
                let t = v.tanh();
                let d1 = 1.0 - t * t;
                Self::chain(a, t, d1, -2.0 * t * d1)
            }
            Un::Asin | Un::Acos => {
                let w = 1.0 - v * v;
                let d1 = 1.0 / w.sqrt();
                let d2 = v * d1 / w;
                if f == Un::Asin {
                    Self::chain(a, v.asin(), d1, d2)
                } else {
                    Self::chain(a, v.acos(), -d1, -d2)
                }
            }
            Un::Atan => {
                let d1 = 1.0 / (1.0 + v * v);
                Self::chain(a, v.atan(), d1, -2.0 * v * d1 * d1)
            }
        }
    }

    #[inline]
    fn binary(a: Self, b: Self, f: Bin) -> Self {
        let (u, w) = (a.v, b.v);
        match f {
            Bin::Add => Self::add(a, b),
            Bin::Sub => Self::sub(a, b),
            Bin::Mul => Self::mul(a, b),
            Bin::Div => Self::mul(a, Self::recip(b)),
            Bin::Pow => {
                // uʷ = exp(w ln u): the partials of the two-argument power.
                let p = u.powf(w);
                let l = u.ln();
                let pu1 = w * u.powf(w - 1.0);
                Self::chain2(
                    a,
                    b,
                    p,
                    pu1,
                    p * l,
                    w * (w - 1.0) * u.powf(w - 2.0),
                    u.powf(w - 1.0) * (1.0 + w * l),
                    p * l * l,
                )
            }
            Bin::Atan2 => {
                let r2 = u * u + w * w;
                let r4 = r2 * r2;
                Self::chain2(
                    a,
                    b,
                    u.atan2(w),
                    w / r2,
                    -u / r2,
                    -2.0 * u * w / r4,
                    (u * u - w * w) / r4,
                    2.0 * u * w / r4,
                )
            }
            Bin::Hypot => {
                let h = u.hypot(w);
                let h3 = h * h * h;
                Self::chain2(a, b, h, u / h, w / h, w * w / h3, -u * w / h3, u * u / h3)
            }
        }
    }
}

/// An opcode. `imm` of [`Inst`] holds the constant operand where there is one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Op {
    /// `imm`.
    Const,
    /// `f(a)`.
    Un(Un),
    /// `f(a, b)`.
    Bin(Bin),
    /// `a + imm`.
    AddC,
    /// `imm · a`.
    MulC,
    /// `imm − a`.
    RSubC,
    /// `imm / a`.
    RDivC,
    /// `a²`.
    Sq,
    /// `a^imm`, `imm` an integer.
    PowI,
    /// `a^imm`, `imm` not an integer.
    PowF,
}

/// One instruction: `r[dst] = op(r[a], r[b], imm)`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Inst {
    op: Op,
    dst: u16,
    a: u16,
    b: u16,
    imm: f64,
}

/// The compiled formula.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tape {
    insts: Vec<Inst>,
    /// Registers used (≥ 2: `x` and `y` are loaded into registers 0 and 1).
    regs: usize,
    out: u16,
}

/// An SSA value: `0` is `x`, `1` is `y`, `k + 2` the result of instruction `k`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Val {
    Id(u32),
    C(f64),
}

#[derive(Default)]
struct Builder {
    /// `(op, a, b, imm bits)` per instruction, operands as SSA ids.
    ssa: Vec<(Op, u32, u32, u64)>,
    seen: HashMap<(Op, u32, u32, u64), u32>,
}

/// Integer exponents up to this size become [`Op::PowI`].
const MAX_POWI: f64 = 64.0;

impl Builder {
    fn push(&mut self, op: Op, a: u32, b: u32, imm: f64) -> Val {
        // Commutative operations share one key whatever the operand order.
        let (a, b) = match op {
            Op::Bin(Bin::Add | Bin::Mul | Bin::Hypot) if b < a => (b, a),
            _ => (a, b),
        };
        let key = (op, a, b, imm.to_bits());
        if let Some(&id) = self.seen.get(&key) {
            return Val::Id(id);
        }
        let id = self.ssa.len() as u32 + 2;
        self.ssa.push(key);
        self.seen.insert(key, id);
        Val::Id(id)
    }

    fn reg(&mut self, v: Val) -> u32 {
        match v {
            Val::Id(i) => i,
            Val::C(c) => match self.push(Op::Const, 0, 0, c) {
                Val::Id(i) => i,
                Val::C(_) => unreachable!(),
            },
        }
    }

    fn emit(&mut self, n: &Node) -> Val {
        match n {
            Node::Const(c) => Val::C(*c),
            Node::X => Val::Id(0),
            Node::Y => Val::Id(1),
            Node::Un(f, a) => match self.emit(a) {
                Val::C(c) => Val::C(f.apply(c)),
                Val::Id(a) => {
                    if *f == Un::Neg {
                        self.push(Op::MulC, a, 0, -1.0)
                    } else {
                        self.push(Op::Un(*f), a, 0, 0.0)
                    }
                }
            },
            Node::Bin(f, a, b) => {
                let (a, b) = (self.emit(a), self.emit(b));
                self.binary(*f, a, b)
            }
        }
    }

    fn binary(&mut self, f: Bin, a: Val, b: Val) -> Val {
        use Val::{C, Id};
        match (f, a, b) {
            (_, C(a), C(b)) => C(f.apply(a, b)),
            (Bin::Add, Id(a), C(c)) | (Bin::Add, C(c), Id(a)) => {
                if c == 0.0 {
                    Id(a)
                } else {
                    self.push(Op::AddC, a, 0, c)
                }
            }
            (Bin::Sub, Id(a), C(c)) => {
                if c == 0.0 {
                    Id(a)
                } else {
                    self.push(Op::AddC, a, 0, -c)
                }
            }
            (Bin::Sub, C(c), Id(a)) => self.push(Op::RSubC, a, 0, c),
            (Bin::Mul, Id(a), C(c)) | (Bin::Mul, C(c), Id(a)) => {
                if c == 1.0 {
                    Id(a)
                } else {
                    self.push(Op::MulC, a, 0, c)
                }
            }
            (Bin::Mul, Id(a), Id(b)) if a == b => self.push(Op::Sq, a, 0, 0.0),
            (Bin::Div, Id(a), C(c)) => {
                if c == 1.0 {
                    Id(a)
                } else {
                    self.push(Op::MulC, a, 0, 1.0 / c)
                }
            }
            (Bin::Div, C(c), Id(a)) => self.push(Op::RDivC, a, 0, c),
            (Bin::Pow, Id(a), C(c)) => {
                if c == 0.0 {
                    C(1.0)
                } else if c == 1.0 {
                    Id(a)
                } else if c == 2.0 {
                    self.push(Op::Sq, a, 0, 0.0)
                } else if c == 0.5 {
                    self.push(Op::Un(Un::Sqrt), a, 0, 0.0)
                } else if c == -1.0 {
                    self.push(Op::RDivC, a, 0, 1.0)
                } else if c.fract() == 0.0 && c.abs() <= MAX_POWI {
                    self.push(Op::PowI, a, 0, c)
                } else {
                    self.push(Op::PowF, a, 0, c)
                }
            }
            // cʷ = exp(w ln c) for c > 0.
            (Bin::Pow, C(c), Id(b)) if c > 0.0 => {
                let t = self.binary(Bin::Mul, C(c.ln()), Id(b));
                match t {
                    Id(t) => self.push(Op::Un(Un::Exp), t, 0, 0.0),
                    C(t) => C(t.exp()),
                }
            }
            (f, a, b) => {
                let (a, b) = (self.reg(a), self.reg(b));
                self.push(Op::Bin(f), a, b, 0.0)
            }
        }
    }
}

impl Tape {
    /// Compiles a folded tree (`None` if it needs more than `u16::MAX` values).
    pub(crate) fn compile(node: &Node) -> Option<Tape> {
        let mut b = Builder::default();
        let out = b.emit(node);
        let out = b.reg(out);
        if b.ssa.len() + 2 > usize::from(u16::MAX) {
            return None;
        }
        // Last use of every SSA id (the output lives to the end).
        let n = b.ssa.len() + 2;
        let mut last = vec![None::<usize>; n];
        for (k, &(op, a, bb, _)) in b.ssa.iter().enumerate() {
            match op {
                Op::Const => {}
                Op::Bin(_) => {
                    last[a as usize] = Some(k);
                    last[bb as usize] = Some(k);
                }
                _ => last[a as usize] = Some(k),
            }
        }
        last[out as usize] = Some(usize::MAX);
        // Linear-scan register allocation: registers 0, 1 hold x, y until their last use.
        let mut reg = vec![0u16; n];
        reg[1] = 1;
        let mut free: Vec<u16> = Vec::new();
        for id in [1usize, 0] {
            if last[id].is_none() {
                free.push(id as u16);
            }
        }
        let mut regs = 2usize;
        let mut insts = Vec::with_capacity(b.ssa.len());
        for (k, &(op, a, bb, imm)) in b.ssa.iter().enumerate() {
            let (ra, rb) = (reg[a as usize], reg[bb as usize]);
            let operands: &[u32] = match op {
                Op::Const => &[],
                Op::Bin(_) if a != bb => &[a, bb],
                _ => &[a],
            };
            for &o in operands {
                if last[o as usize] == Some(k) {
                    free.push(reg[o as usize]);
                }
            }
            let dst = free.pop().unwrap_or_else(|| {
                regs += 1;
                (regs - 1) as u16
            });
            reg[k + 2] = dst;
            insts.push(Inst {
                op,
                dst,
                a: ra,
                b: rb,
                imm: f64::from_bits(imm),
            });
        }
        Some(Tape {
            insts,
            regs,
            out: reg[out as usize],
        })
    }

    /// Number of instructions (for tests and docs).
    pub(crate) fn len(&self) -> usize {
        self.insts.len()
    }

    /// Number of registers the evaluation needs.
    pub(crate) fn registers(&self) -> usize {
        self.regs
    }

    /// `φ` and its exact first and second derivatives at `(x, y)`.
    #[inline]
    pub(crate) fn eval(&self, x: f64, y: f64) -> Hd {
        match self.regs {
            0..=4 => self.run::<4>(x, y),
            5..=8 => self.run::<8>(x, y),
            9..=16 => self.run::<16>(x, y),
            17..=64 => self.run::<64>(x, y),
            _ => self.run_heap(x, y),
        }
    }

    #[inline]
    fn run<const N: usize>(&self, x: f64, y: f64) -> Hd {
        let mut r = [Hd::ZERO; N];
        self.run_on(&mut r, x, y)
    }

    #[cold]
    fn run_heap(&self, x: f64, y: f64) -> Hd {
        let mut r = vec![Hd::ZERO; self.regs];
        self.run_on(&mut r, x, y)
    }

    #[inline]
    fn run_on(&self, r: &mut [Hd], x: f64, y: f64) -> Hd {
        r[0] = Hd {
            v: x,
            dx: 1.0,
            ..Hd::ZERO
        };
        r[1] = Hd {
            v: y,
            dy: 1.0,
            ..Hd::ZERO
        };
        for i in &self.insts {
            let a = r[usize::from(i.a)];
            let v = match i.op {
                Op::Const => Hd::constant(i.imm),
                Op::Un(f) => Hd::unary(a, f),
                Op::Bin(f) => Hd::binary(a, r[usize::from(i.b)], f),
                Op::AddC => Hd {
                    v: a.v + i.imm,
                    ..a
                },
                Op::MulC => Hd::scale(a, i.imm),
                Op::RSubC => Hd::sub(Hd::constant(i.imm), a),
                Op::RDivC => Hd::scale(Hd::recip(a), i.imm),
                Op::Sq => Hd::sq(a),
                Op::PowI => Hd::powi(a, i.imm as i32),
                Op::PowF => Hd::powf(a, i.imm),
            };
            r[usize::from(i.dst)] = v;
        }
        r[usize::from(self.out)]
    }
}
