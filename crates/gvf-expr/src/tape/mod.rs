//! The compiled formula: a flat tape of instructions on registers of second-order hyper-dual
//! numbers, and its evaluator.
//!
//! Compilation: the folded tree is emitted in SSA form with common sub-expressions shared
//! (structurally equal instructions get one id), operations with a constant operand get their
//! own opcode (`a + c`, `c·a`, `c / a`, `aⁿ` for integer `n`, `a²`), then registers are
//! allocated by last use so that a formula needs only a handful of them.
//! Evaluation is one `match` per instruction over a fixed-size stack array: no recursion, no
//! allocation.

// The evaluation loop must inline the hyper-dual arithmetic.
#![allow(clippy::inline_always)]

mod compile;
mod hyperdual;

pub(crate) use hyperdual::Hd;

use crate::parse::{Bin, Un};

/// An opcode; `k` of [`Inst`] holds its constants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Op {
    /// `k₀`.
    Const,
    /// `k₀ a + k₁ b + k₂`: every linear part of a formula, fused.
    Lin2,
    /// `k₀ a + k₂`.
    Aff,
    /// `f(k₀ a + k₁)`: a function of an affine argument (`sin(k x + ϕ)`, `(x − x₀)²`).
    Un(Un),
    /// `(k₀ a + k₁)²`.
    Sq,
    /// `(k₀ a + k₁)^k₂`, `k₂` an integer.
    PowI,
    /// `(k₀ a + k₁)^k₂`, `k₂` not an integer.
    PowF,
    /// `1 / (k₀ a + k₁)`.
    Recip,
    /// `f(a, b)`.
    Bin(Bin),
}

/// Where an operand comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Src {
    /// The previous instruction's result, still in CPU registers.
    Acc,
    /// `x` (`(x, 1, 0, 0, 0, 0)`, never stored).
    X,
    /// `y` (`(y, 0, 1, 0, 0, 0)`, never stored).
    Y,
    /// A stored register.
    Reg,
}

/// One instruction: `acc = op(a, b, k)`, where `a`, `b` come from `src_a`, `src_b`
/// (register index `a`, `b` when [`Src::Reg`]); the result is also stored in `r[dst]` when
/// `store` (that is, when a later instruction other than the next one needs it).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Inst {
    op: Op,
    src_a: Src,
    src_b: Src,
    store: bool,
    /// The affine argument `k₀ a + k₁` of a one-argument function is not `a`.
    affine: bool,
    dst: u16,
    a: u16,
    b: u16,
    k: [f64; 3],
}

/// Where the result is found after the last instruction.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Out {
    Acc,
    X,
    Y,
    Reg(u16),
}

/// The compiled formula.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tape {
    insts: Vec<Inst>,
    /// Stored registers used.
    regs: usize,
    out: Out,
}

impl Tape {
    /// Number of instructions (for tests and docs).
    pub(crate) fn len(&self) -> usize {
        self.insts.len()
    }

    /// Number of stored registers the evaluation needs.
    pub(crate) fn registers(&self) -> usize {
        self.regs
    }

    /// `φ` and its exact first and second derivatives at `(x, y)`.
    #[inline]
    pub(crate) fn eval(&self, x: f64, y: f64) -> Hd {
        match self.regs {
            0 => self.run_on(&mut [], 0, x, y),
            1..=4 => self.run::<4>(x, y),
            5..=32 => self.run::<32>(x, y),
            _ => self.run_heap(x, y),
        }
    }

    /// The tape on `N` registers (`N` a power of two ≥ `self.regs`).
    #[inline(always)]
    fn run<const N: usize>(&self, x: f64, y: f64) -> Hd {
        let mut r = [Hd::ZERO; N];
        self.run_on(&mut r, N - 1, x, y)
    }

    #[cold]
    fn run_heap(&self, x: f64, y: f64) -> Hd {
        let n = self.regs.next_power_of_two();
        let mut r = vec![Hd::ZERO; n];
        self.run_on(&mut r, n - 1, x, y)
    }

    /// `mask = r.len() − 1` with `r.len()` a power of two: indices are masked, which lets the
    /// compiler drop the bounds checks (the indices are in range anyway) without `unsafe`.
    #[inline(always)]
    fn run_on(&self, r: &mut [Hd], mask: usize, x: f64, y: f64) -> Hd {
        let hx = Hd {
            v: x,
            dx: 1.0,
            ..Hd::ZERO
        };
        let hy = Hd {
            v: y,
            dy: 1.0,
            ..Hd::ZERO
        };
        let mut acc = Hd::ZERO;
        for i in &self.insts {
            let fetch = |s: Src, k: u16| match s {
                Src::Acc => acc,
                Src::X => hx,
                Src::Y => hy,
                Src::Reg => r[usize::from(k) & mask],
            };
            let a = fetch(i.src_a, i.a);
            let [k0, k1, k2] = i.k;
            // The affine argument of the one-argument functions.
            let arg = || Hd {
                v: k0 * a.v + k1,
                ..Hd::scale(a, k0)
            };
            let v = match i.op {
                Op::Const => Hd::constant(k0),
                Op::Lin2 => {
                    let b = fetch(i.src_b, i.b);
                    Hd {
                        v: k0 * a.v + k1 * b.v + k2,
                        ..Hd::add(Hd::scale(a, k0), Hd::scale(b, k1))
                    }
                }
                Op::Aff => Hd {
                    v: k0 * a.v + k2,
                    ..Hd::scale(a, k0)
                },
                Op::Un(f) => Hd::unary(arg(), f),
                Op::Sq => Hd::sq(arg()),
                Op::PowI => Hd::powi(arg(), k2 as i32),
                Op::PowF => Hd::powf(arg(), k2),
                Op::Recip => Hd::recip(arg()),
                Op::Bin(f) => Hd::binary(a, fetch(i.src_b, i.b), f),
            };
            if i.store {
                r[usize::from(i.dst) & mask] = v;
            }
            acc = v;
        }
        match self.out {
            Out::Acc => acc,
            Out::X => hx,
            Out::Y => hy,
            Out::Reg(k) => r[usize::from(k) & mask],
        }
    }
}
